# The planner example: a program on the installed query library only.
# Inside the fsg tree it links the in-tree fsg::query. On its own, against an
# install (`cmake --install build --prefix P`), it finds the installed one:
#   cmake -S examples/planner -B build-planner -DCMAKE_PREFIX_PATH=P
# (tests/embedding builds it that way).
cmake_minimum_required(VERSION 3.18)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(fsg_planner_example LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(fsgQuery 0.1 REQUIRED)
endif()

add_executable(fsg_planner_example main.cpp)
target_link_libraries(fsg_planner_example PRIVATE fsg::query)
target_compile_options(fsg_planner_example PRIVATE -Wall -Wextra -Wpedantic)
