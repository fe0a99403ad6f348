# Query language: grammar hash, parser/errors, positions, engine, golden files, CLI.
fsg_test(test_query
  query/golden_runner.cpp
  query/test_grammar_hash.cpp
  query/test_positions.cpp
  query/test_query_api.cpp
  query/test_query_cli.cpp
  query/test_planner.cpp
)
target_link_libraries(test_query PRIVATE fsg_query_core)

# The planner example end to end on the bundled kitchen graph.
add_test(NAME QueryPlannerExample
  COMMAND sh -c "rm -f planner_example.fsg && $<TARGET_FILE:fsg> import planner_example.fsg ${PROJECT_SOURCE_DIR}/examples/kitchen-graph.json >/dev/null && $<TARGET_FILE:fsg_planner_example> planner_example.fsg"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(QueryPlannerExample PROPERTIES
  PASS_REGULAR_EXPRESSION "grasp handle #5 \\(cab-1-h01\\)  confidence 0.722\n  centroid 0.300 1.365 0.470\n  box min  0.220 1.350 0.460\n  box max  0.380 1.380 0.480\n  front    0.000 -1.000 0.000\n  approach 0.000 1.000 0.000\n  \\(front of the cabinet, from part children\\)")
