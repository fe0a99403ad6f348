# (nothing built here yet)
add_subdirectory(generator)
