# Query language: grammar hash, parser/errors, positions, engine, golden files, CLI.
fsg_test(test_query
  query/golden_runner.cpp
  query/test_grammar_hash.cpp
  query/test_positions.cpp
  query/test_query_api.cpp
  query/test_query_cli.cpp
  query/test_planner.cpp
  query/test_approach.cpp
)
target_link_libraries(test_query PRIVATE fsg_query_core)

# The planner example end to end: tests/embedding.cmake.

# Fuzz the parser + binder for a bounded time when clang++ with libFuzzer exists.
find_program(FSG_CLANGXX clang++)
if(FSG_CLANGXX)
  execute_process(COMMAND sh -c "echo 'extern \"C\" int LLVMFuzzerTestOneInput(const char*, unsigned long){return 0;}' | ${FSG_CLANGXX} -x c++ -fsanitize=fuzzer - -o /dev/null"
                  RESULT_VARIABLE FSG_LIBFUZZER_RC OUTPUT_QUIET ERROR_QUIET)
  if(FSG_LIBFUZZER_RC EQUAL 0)
    add_test(NAME QueryFuzz COMMAND ${PROJECT_SOURCE_DIR}/fuzz/run_fuzz.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/fuzz 30)
    set_tests_properties(QueryFuzz PROPERTIES TIMEOUT 900 ENVIRONMENT "FSG_FUZZ_CXX=${FSG_CLANGXX}"
                         FAIL_REGULAR_EXPRESSION "ERROR: (AddressSanitizer|libFuzzer)|SUMMARY: ")
  endif()
endif()
