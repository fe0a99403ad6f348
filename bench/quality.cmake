# Method quality: full method vs the paper's three ablations on the simulator's
# benchmark suite, scored with fsg_eval.
if(TARGET fsg_pipeline AND TARGET fsg_eval)
  fsg_bench(bench_quality quality/bench_quality.cpp)
  target_link_libraries(bench_quality PRIVATE fsg_pipeline fsg_eval fsg_answer_eval fsg_labels fsg_storage)
  if(FSG_BUILD_TESTS)
    # The per-sequence min/median columns agree with single-sequence runs.
    add_test(NAME BenchQualityPrintsPerSequenceSpread
             COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/quality/check_spread.py $<TARGET_FILE:fsg>
                     $<TARGET_FILE:bench_quality> ${CMAKE_CURRENT_BINARY_DIR}/quality-spread)
    set_tests_properties(BenchQualityPrintsPerSequenceSpread PROPERTIES TIMEOUT 300)
  endif()
endif()
