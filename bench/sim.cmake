# Simulator: ray casting with the BVH vs brute force, threads, and the whole
# fsg synth pipeline in frames per second.
fsg_bench(bench_synth sim/bench_synth.cpp)
target_link_libraries(bench_synth PRIVATE fsg_sim fsg_ingest)
