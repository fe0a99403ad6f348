fsg_bench(bench_store store/bench_store.cpp)
target_link_libraries(bench_store PRIVATE fsg_storage SQLite::SQLite3)
