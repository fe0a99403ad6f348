fsg_bench(bench_store store/bench_store.cpp store/bench_store_backends.cpp)
target_link_libraries(bench_store PRIVATE fsg_storage SQLite::SQLite3 PostgreSQL::PostgreSQL)
target_include_directories(bench_store PRIVATE ${PROJECT_SOURCE_DIR})
if(FSG_BUILD_TESTS)
  # The benchmark's own gate: index answers equal the brute force (exit 0),
  # and a difference fails the run (--check-gate adds a false brute-force hit).
  add_test(NAME BenchStoreAnswersAgree COMMAND bench_store --max 1000 --points 2 --queries 20)
  add_test(NAME BenchStoreFailsWhenAnswersDiffer
           COMMAND sh -c "$<TARGET_FILE:bench_store> --max 1000 --points 2 --queries 20 --check-gate; test $? -eq 1")
  # A misspelt flag is refused (exit 2, naming it) instead of starting a run
  # of many minutes with the defaults.
  add_test(NAME BenchStoreRefusesAnUnknownArgument
           COMMAND sh -c "out=$($<TARGET_FILE:bench_store> --maxx 1000 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q \"unknown argument '--maxx'\"")
  set_tests_properties(BenchStoreRefusesAnUnknownArgument PROPERTIES TIMEOUT 30)
  # Each run starts children of its own (the two inserts): a bound on all.
  set_tests_properties(BenchStoreAnswersAgree BenchStoreFailsWhenAnswersDiffer PROPERTIES TIMEOUT 120)
endif()
if(FSG_BUILD_TESTS)
  # Both backends in one run on the test cluster (the fixture and state folder
  # of tests/store_backends.cmake); skipped without a server.
  add_test(NAME PgBenchStoreBothBackendsGiveTheSameAnswers
           COMMAND sh ${PROJECT_SOURCE_DIR}/tests/postgres/bench_store_on_server.sh ${CMAKE_BINARY_DIR}/pg-test-cluster
                   $<TARGET_FILE:bench_store>)
  set_tests_properties(PgBenchStoreBothBackendsGiveTheSameAnswers PROPERTIES
                       FIXTURES_REQUIRED pg_cluster LABELS postgres TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
