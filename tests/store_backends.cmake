# The PostgreSQL backend (docs/storage.md, "Running the tests on a server"):
# a throwaway cluster started by a ctest fixture, the storage suites and the
# query suite and the ingest suite's store tests run again on it (prefix pg.),
# and the server's own tests.
# Every entry is labelled `postgres`; without a server they skip, saying why.
set(FSG_PG_STATE ${CMAKE_BINARY_DIR}/pg-test-cluster)
add_test(NAME pg_cluster_start COMMAND ${PROJECT_SOURCE_DIR}/scripts/pg-test-cluster.sh start ${FSG_PG_STATE})
add_test(NAME pg_cluster_stop COMMAND ${PROJECT_SOURCE_DIR}/scripts/pg-test-cluster.sh stop ${FSG_PG_STATE})
set_tests_properties(pg_cluster_start PROPERTIES FIXTURES_SETUP pg_cluster TIMEOUT 120 LABELS postgres)
set_tests_properties(pg_cluster_stop PROPERTIES FIXTURES_CLEANUP pg_cluster TIMEOUT 300 LABELS postgres)

set(FSG_PG_TEST_PROPERTIES FIXTURES_REQUIRED pg_cluster LABELS postgres TIMEOUT 300)
# The same suites, on the server.
# (StoreSchema is about the SQLite file: its header, pragmas, migrations of old files.)
gtest_discover_tests(test_store TEST_PREFIX "pg." TEST_FILTER "-StoreSchema.*" DISCOVERY_TIMEOUT 120
  PROPERTIES ENVIRONMENT FSG_TEST_BACKEND=postgres ${FSG_PG_TEST_PROPERTIES})
gtest_discover_tests(test_spatial TEST_PREFIX "pg." DISCOVERY_TIMEOUT 120
  PROPERTIES ENVIRONMENT FSG_TEST_BACKEND=postgres ${FSG_PG_TEST_PROPERTIES})
# The query suite whole (its stores: the golden files' databases, the bundled
# kitchen of test::import_kitchen, the tests' own graphs), but for what never
# opens a store: the grammar hash, the golden files' own format.
gtest_discover_tests(test_query TEST_PREFIX "pg." TEST_FILTER "-QueryGrammar.*:GoldenFormat.*" DISCOVERY_TIMEOUT 120
  PROPERTIES ENVIRONMENT FSG_TEST_BACKEND=postgres ${FSG_PG_TEST_PROPERTIES})
# The ingest suite's tests of what ingest asks of the store: batches committed
# as transactions, readers between frames, --resume (also after SIGKILL, with
# merges in flight), merge provenance, remote-edge evidence across a resume,
# the bundled example end to end. Left out, for CI time: the FramePrefetcher
# tests (no store), PrefetchedFrames (five ingests of one sequence comparing
# the engine's threading; its store writes are those of the tests above),
# CleanSimulation (the engine's accuracy on a simulated scene) and
# IngestRedKitchen (needs ../shared, ~1 min; the same store paths as Ingest.*).
gtest_discover_tests(test_ingest TEST_PREFIX "pg."
  TEST_FILTER "Ingest.*:RemoteEdges.*:BundledExample.*-Ingest.PrefetchedFramesGiveTheSameGraphAsReadingOnTheIngestThread"
  DISCOVERY_TIMEOUT 120 PROPERTIES ENVIRONMENT FSG_TEST_BACKEND=postgres ${FSG_PG_TEST_PROPERTIES})

# What only a server has: roles, many writers and readers, push and pull.
add_executable(test_postgres postgres/test_pg_store.cpp postgres/test_pg_roles.cpp postgres/test_pg_concurrency.cpp
  postgres/test_pg_push_pull.cpp postgres/test_pg_queries.cpp postgres/pg_graphs.cpp ingest/box_sequence.cpp ingest/stopped_ingest.cpp
  engine/box_scene.cpp)
target_link_libraries(test_postgres PRIVATE fsg_test_support fsg_pipeline fsg_query_core GTest::gtest GTest::gtest_main fsg_warnings)
gtest_discover_tests(test_postgres DISCOVERY_TIMEOUT 120 PROPERTIES ${FSG_PG_TEST_PROPERTIES})
