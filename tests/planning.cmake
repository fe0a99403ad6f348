# Answers a robot acts on: undecided nodes and where to look (planning/).
fsg_test(test_planning planning/test_look.cpp)
target_link_libraries(test_planning PRIVATE fsg_planning)
