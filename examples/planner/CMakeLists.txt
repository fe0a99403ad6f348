add_executable(fsg_planner_example main.cpp)
# Only the public, installable library: what an out-of-tree planner links.
target_link_libraries(fsg_planner_example PRIVATE fsg::query fsg_warnings)
