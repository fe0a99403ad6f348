# Method quality: full method vs the paper's three ablations on a noisy suite.
fsg_bench(bench_quality quality/bench_quality.cpp quality/noisy_suite.cpp quality/evaluate.cpp
          ${PROJECT_SOURCE_DIR}/tests/engine/box_scene.cpp)
target_link_libraries(bench_quality PRIVATE fsg_engine)
