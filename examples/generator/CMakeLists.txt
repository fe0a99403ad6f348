# The generator of the bundled example sequence (examples/kitchen-sequence).
add_executable(make_kitchen_sequence make_kitchen_sequence.cpp
  ${PROJECT_SOURCE_DIR}/bench/quality/noisy_suite.cpp
  ${PROJECT_SOURCE_DIR}/tests/engine/box_scene.cpp)
target_include_directories(make_kitchen_sequence PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(make_kitchen_sequence PRIVATE fsg_ingest fsg_engine fsg_warnings)
