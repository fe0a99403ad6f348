fsg_bench(bench_store store/bench_store.cpp store/bench_store_backends.cpp)
target_link_libraries(bench_store PRIVATE fsg_storage SQLite::SQLite3 PostgreSQL::PostgreSQL)
target_include_directories(bench_store PRIVATE ${PROJECT_SOURCE_DIR})
if(FSG_BUILD_TESTS)
  # The benchmark's own gate: index answers equal the brute force (exit 0),
  # and a difference fails the run (--check-gate adds a false brute-force hit).
  add_test(NAME BenchStoreAnswersAgree COMMAND bench_store --max 1000 --points 2 --queries 20)
  add_test(NAME BenchStoreFailsWhenAnswersDiffer
           COMMAND sh -c "$<TARGET_FILE:bench_store> --max 1000 --points 2 --queries 20 --check-gate; test $? -eq 1")
endif()
