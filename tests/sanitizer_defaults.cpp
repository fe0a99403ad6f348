// Linked into every executable of the sanitizer build (fsg and the test
// executables; FSG_SANITIZE in CMakeLists.txt): a sanitizer report exits with
// its own status, FSG_SANITIZER_EXIT_CODE, instead of 1, the status of an
// ordinary fsg failure, so a report in a child `fsg` that a test expected to
// fail is told apart by exit status (tests/test_support.cpp's run_shell fails
// on it), not by matching stderr. The environment's ASAN_OPTIONS /
// UBSAN_OPTIONS, parsed after these, can still override them. ASan and UBSan
// share one runtime and one exitcode flag, hence one code for both.
#define FSG_STR2(x) #x
#define FSG_STR(x) FSG_STR2(x)

extern "C" const char* __asan_default_options() {
  return "exitcode=" FSG_STR(FSG_SANITIZER_EXIT_CODE) "";
}
extern "C" const char* __ubsan_default_options() {
  return "exitcode=" FSG_STR(FSG_SANITIZER_EXIT_CODE) ":print_stacktrace=1:halt_on_error=1";
}
