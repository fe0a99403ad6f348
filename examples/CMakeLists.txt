# (nothing built here yet)
# examples/planner: a grasp-target program on the public query library.
add_subdirectory(planner)
