# (nothing built here yet)
add_subdirectory(generator)
# examples/planner: a grasp-target program on the public query library.
add_subdirectory(planner)
