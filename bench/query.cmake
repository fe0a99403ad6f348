fsg_bench(bench_query query/bench_query.cpp query/synthetic_kitchens.cpp)
target_link_libraries(bench_query PRIVATE fsg_query_core fsg_storage)
