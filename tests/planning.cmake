# Answers a robot acts on: undecided nodes and where to look (planning/).
fsg_test(test_planning planning/test_look.cpp planning/test_view_policy.cpp)
target_link_libraries(test_planning PRIVATE fsg_planning)

# The ambiguous suite's closed loop (bench/ambiguous/ambiguous_suite.py) on one
# of its cases: synth, ingest, look, render the view, ingest again, ask again,
# and the random baseline; fails unless the loop runs through. The whole suite
# and its rates: docs/planning.md, "The ambiguous suite".
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME AmbiguousSuite.OneCaseLoop
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/ambiguous/ambiguous_suite.py $<TARGET_FILE:fsg>
            ${CMAKE_CURRENT_BINARY_DIR}/ambiguous-suite --case handles-between-doors --check)
  set_tests_properties(AmbiguousSuite.OneCaseLoop PROPERTIES TIMEOUT 600 LABELS planning)
endif()
