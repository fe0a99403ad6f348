# libFuzzer targets (FSG_FUZZ=ON with clang++; scripts/sanitize-build.sh):
# each parses untrusted input and is built against the instrumented libraries.
set(FSG_FUZZ_TARGETS query graph_json scenefun3d detections manifest image npz mcp
    gate_asan gate_ubsan)  # the last two plant a bug: the gate's own test
foreach(t ${FSG_FUZZ_TARGETS})
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_query PRIVATE fsg_query_core fsg_grammar)
target_link_libraries(fuzz_graph_json PRIVATE fsg_storage)
target_link_libraries(fuzz_scenefun3d PRIVATE fsg_storage)
target_link_libraries(fuzz_detections PRIVATE fsg_ingest)
target_link_libraries(fuzz_manifest PRIVATE fsg_ingest)
target_link_libraries(fuzz_image PRIVATE fsg_ingest)
target_link_libraries(fuzz_npz PRIVATE fsg_io)
target_link_libraries(fuzz_mcp PRIVATE fsg_mcp fsg_storage nlohmann_json::nlohmann_json)
add_custom_target(fuzz_targets)
foreach(t ${FSG_FUZZ_TARGETS})
  add_dependencies(fuzz_targets fuzz_${t})
endforeach()
