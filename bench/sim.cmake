# Simulator: ray casting with the BVH vs brute force, threads, and the whole
# fsg synth pipeline in frames per second.
fsg_bench(bench_synth sim/bench_synth.cpp)
target_link_libraries(bench_synth PRIVATE fsg_sim fsg_ingest)
if(FSG_BUILD_TESTS)
  # Brute force and BVH render the same views (the run fails otherwise).
  add_test(NAME BenchSynthComparesTheSameViews
           COMMAND sh -c "set -e; out=$($<TARGET_FILE:bench_synth> --quick); echo \"$out\"; echo \"$out\" | grep -q 'views rendered: brute 3, bvh 3, bvh x2 3'")
endif()
