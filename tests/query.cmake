# Query language: grammar hash, parser/errors, positions, engine, golden files, CLI.
fsg_test(test_query
  query/golden_runner.cpp
  query/test_grammar_hash.cpp
  query/test_positions.cpp
  query/test_query_api.cpp
  query/test_query_cli.cpp
  query/test_planner.cpp
  query/test_approach.cpp
  query/test_result_format.cpp
  query/test_answer_probability.cpp
)
target_link_libraries(test_query PRIVATE fsg_query_core)

# The planner example end to end: tests/embedding.cmake; the fuzz targets: tests/fuzz.cmake.

# Calibration of answer probabilities (query/eval): samples and reliability by hand.
fsg_test(test_answer_calibration query/test_answer_calibration.cpp)
target_link_libraries(test_answer_calibration PRIVATE fsg_answer_eval fsg_labels)
