// The sanitized runs fail on a sanitizer report by exit status: a report in a
// child process exits FSG_SANITIZER_EXIT_CODE (tests/sanitizer_defaults.cpp),
// and run_shell (tests/test_support.cpp) fails the test that started it, even a
// test that expected the child to fail. Built only in the sanitizer build.
#include "tests/test_support.h"

#include <gtest/gtest-spi.h>

namespace fsg::test {
namespace {

CommandResult g_result;  // EXPECT_NONFATAL_FAILURE's statement may not use locals

void run_planted(const char* kind) { g_result = run_shell(std::string("'") + FSG_GATE_CHILD + "' " + kind); }

TEST(SanitizerGate, HeapOverflowInAChildFailsTheTestByExitStatus) {
  EXPECT_NONFATAL_FAILURE(run_planted("asan"), "a sanitizer report in a child process (exit status 86)");
  EXPECT_EQ(g_result.exit_code, FSG_SANITIZER_EXIT_CODE);
  EXPECT_NE(g_result.err.find("AddressSanitizer: heap-buffer-overflow"), std::string::npos) << g_result.err;
}

TEST(SanitizerGate, SignedOverflowInAChildFailsTheTestByExitStatus) {
  EXPECT_NONFATAL_FAILURE(run_planted("ubsan"), "a sanitizer report in a child process (exit status 86)");
  EXPECT_EQ(g_result.exit_code, FSG_SANITIZER_EXIT_CODE);
  EXPECT_NE(g_result.err.find("runtime error: signed integer overflow"), std::string::npos) << g_result.err;
}

TEST(SanitizerGate, AnOrdinaryFailureIsNotTakenForAReport) {
  const CommandResult r = run_fsg("query /nonexistent/none.fsg 'knob'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
}

}  // namespace
}  // namespace fsg::test
