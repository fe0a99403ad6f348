# Method quality: full method vs the paper's three ablations on the simulator's
# benchmark suite, scored with fsg_eval.
if(TARGET fsg_pipeline AND TARGET fsg_eval)
  fsg_bench(bench_quality quality/bench_quality.cpp)
  target_link_libraries(bench_quality PRIVATE fsg_pipeline fsg_eval fsg_labels fsg_storage)
endif()
