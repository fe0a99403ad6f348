# Embedding the query library: the planner example in the tree (exit status and
# exact output, not a pass regex), and out of tree against a fresh install
# (CMake package with version file, pkg-config, exported symbols).
add_test(NAME QueryPlannerExample
  COMMAND sh -c "rm -f planner_example.fsg && $<TARGET_FILE:fsg> import planner_example.fsg ${PROJECT_SOURCE_DIR}/examples/kitchen-graph.json >/dev/null && ${CMAKE_CURRENT_SOURCE_DIR}/embedding/expect_output.sh ${CMAKE_CURRENT_SOURCE_DIR}/embedding/planner_expected.txt -- $<TARGET_FILE:fsg_planner_example> planner_example.fsg"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME EmbeddingOutOfTree
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/embedding/check_install.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/embedding-out-of-tree)
set_tests_properties(EmbeddingOutOfTree PROPERTIES TIMEOUT 600)
