# The AddressSanitizer + UBSan build and the libFuzzer runs, from this build's
# ctest: SanitizerBuild (a fixture) builds ${CMAKE_BINARY_DIR}/asan with
# clang++ (scripts/sanitize-build.sh); SanitizedSuite runs its `sanitized`
# tests; Fuzz.TARGET runs each fuzz target for FSG_FUZZ_SECONDS over its seed
# corpus (fuzz/run_fuzz.sh: the verdict is the fuzzer's exit status). Without
# clang++ and libFuzzer each shows up as a skipped test saying why.
# All of them carry the label `slow`: scripts/test.sh leaves them out
# (ctest -LE slow) and scripts/test.sh --full, which CI runs, runs them. Every
# test that requires the `asan` fixture must be `slow` too, or ctest pulls
# SanitizerBuild back into the fast mode (FastModeLeavesOutSlowTests checks).
set(FSG_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under ctest")
set(FSG_ASAN_DIR ${CMAKE_BINARY_DIR}/asan)
set(FSG_FUZZ_NAMES query graph_json scenefun3d detections manifest image npz mcp)
# The sanitized suite; no test at all is a failure, not a pass (an empty label
# selection would otherwise exit 0).
set(FSG_SANITIZED_SUITE_ARGS -L sanitized --no-tests=error --output-on-failure -j2)

if(FSG_SANITIZE)
  return()  # the sanitizer build itself does not nest another one
endif()

# The sanitized suite's command fails when it selects no test: run on a build
# folder with no tests it must exit non-zero, saying so.
add_test(NAME SanitizedSuiteFailsWithNoTests
         COMMAND sh -c "mkdir -p empty-suite; \"$0\" --test-dir empty-suite \"$@\" > empty-suite.log 2>&1; rc=$?; cat empty-suite.log; test $rc -ne 0 && grep -q 'No tests were found' empty-suite.log"
                 ${CMAKE_CTEST_COMMAND} ${FSG_SANITIZED_SUITE_ARGS}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(SanitizedSuiteFailsWithNoTests PROPERTIES TIMEOUT 60)
# scripts/test.sh's fast mode (ctest -LE slow) runs none of the slow tests,
# not even as a fixture another test pulls in; -L slow selects all of them.
add_test(NAME FastModeLeavesOutSlowTests
         COMMAND ${PROJECT_SOURCE_DIR}/tests/fast_mode_check.sh ${CMAKE_CTEST_COMMAND} ${CMAKE_BINARY_DIR})
set_tests_properties(FastModeLeavesOutSlowTests PROPERTIES TIMEOUT 60)

# Without clang++ these tests must show up as skipped, with the reason.
add_test(NAME FuzzAbsenceIsASkippedTest
         COMMAND ${PROJECT_SOURCE_DIR}/tests/fuzz_skip_check.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/fuzz-skip-check)

find_program(FSG_CLANGXX NAMES clang++ clang++-14)
find_program(FSG_CLANG NAMES clang clang-14)
set(FSG_FUZZ_MISSING "")
if(NOT FSG_CLANGXX OR NOT FSG_CLANG)
  set(FSG_FUZZ_MISSING "clang++ is not installed (scripts/install-deps.sh installs clang)")
else()
  execute_process(COMMAND sh -c "echo 'extern \"C\" int LLVMFuzzerTestOneInput(const char*, unsigned long){return 0;}' | ${FSG_CLANGXX} -x c++ -fsanitize=fuzzer,address,undefined - -o /dev/null"
                  RESULT_VARIABLE FSG_LIBFUZZER_RC OUTPUT_QUIET ERROR_QUIET)
  if(NOT FSG_LIBFUZZER_RC EQUAL 0)
    set(FSG_FUZZ_MISSING "${FSG_CLANGXX} cannot link -fsanitize=fuzzer,address,undefined (install libclang-rt-14-dev)")
  endif()
endif()

if(FSG_FUZZ_MISSING)
  foreach(t SanitizerBuild SanitizedSuite)
    add_test(NAME ${t} COMMAND sh -c "echo 'SKIPPED: ${FSG_FUZZ_MISSING}'; exit 77")
    set_tests_properties(${t} PROPERTIES SKIP_RETURN_CODE 77 LABELS slow)
  endforeach()
  foreach(t ${FSG_FUZZ_NAMES})
    add_test(NAME Fuzz.${t} COMMAND sh -c "echo 'SKIPPED: ${FSG_FUZZ_MISSING}'; exit 77")
    set_tests_properties(Fuzz.${t} PROPERTIES SKIP_RETURN_CODE 77 LABELS slow)
  endforeach()
  return()
endif()

add_test(NAME SanitizerBuild COMMAND ${PROJECT_SOURCE_DIR}/scripts/sanitize-build.sh ${FSG_ASAN_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(SanitizerBuild PROPERTIES FIXTURES_SETUP asan TIMEOUT 3000 RUN_SERIAL TRUE LABELS slow
                     ENVIRONMENT "FSG_CLANGXX=${FSG_CLANGXX};FSG_CLANG=${FSG_CLANG}")
add_test(NAME SanitizedSuite COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${FSG_ASAN_DIR} ${FSG_SANITIZED_SUITE_ARGS})
set_tests_properties(SanitizedSuite PROPERTIES FIXTURES_REQUIRED asan TIMEOUT 2400 RUN_SERIAL TRUE LABELS slow)
foreach(t ${FSG_FUZZ_NAMES})
  add_test(NAME Fuzz.${t} COMMAND ${PROJECT_SOURCE_DIR}/fuzz/run_fuzz.sh ${FSG_ASAN_DIR} ${t} ${FSG_FUZZ_SECONDS})
  set_tests_properties(Fuzz.${t} PROPERTIES FIXTURES_REQUIRED asan TIMEOUT 600 LABELS slow)
endforeach()
# The gate itself: a planted heap overflow and a planted signed overflow must
# each fail run_fuzz.sh (exit 1 with its message), whatever the log's tail says.
foreach(kind asan ubsan)
  add_test(NAME FuzzGate.FailsOn_${kind}
           COMMAND sh -c "${PROJECT_SOURCE_DIR}/fuzz/run_fuzz.sh ${FSG_ASAN_DIR} gate_${kind} 30 > gate_${kind}.log 2>&1; rc=$?; cat gate_${kind}.log; test $rc -eq 1 && grep -q 'FUZZ FAILED: fuzz_gate_${kind} exited with status' gate_${kind}.log"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(FuzzGate.FailsOn_${kind} PROPERTIES FIXTURES_REQUIRED asan TIMEOUT 300 LABELS slow)
endforeach()
