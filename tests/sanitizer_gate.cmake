# The sanitizer build's own gate (item 28 of issue 20): a sanitizer report in a
# child process fails the test by its exit status (tests/test_sanitizer_gate.cpp).
if(FSG_SANITIZE)
  add_executable(sanitizer_gate_child sanitizer_gate_child.cpp)
  target_link_libraries(sanitizer_gate_child PRIVATE fsg_sanitizer_defaults)
  list(APPEND FSG_SANITIZED_TESTS test_sanitizer_gate)
  fsg_test(test_sanitizer_gate test_sanitizer_gate.cpp)
  target_compile_definitions(test_sanitizer_gate PRIVATE FSG_GATE_CHILD="$<TARGET_FILE:sanitizer_gate_child>")
  add_dependencies(test_sanitizer_gate sanitizer_gate_child)
endif()
