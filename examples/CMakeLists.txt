# Example programs and data generators.
add_subdirectory(generator)
# examples/planner: a grasp-target program on the public query library.
add_subdirectory(planner)
