# Example programs (data is made by scripts beside them).
# examples/planner: a grasp-target program on the public query library.
add_subdirectory(planner)
