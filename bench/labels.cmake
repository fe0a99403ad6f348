# Label semantics: WordNet load time, cached vs uncached similarity calls.
fsg_bench(bench_labels labels/bench_labels.cpp)
target_link_libraries(bench_labels PRIVATE fsg_labels)
