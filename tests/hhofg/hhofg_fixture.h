// Test fixtures for the reference pipeline's outputs: a simulated kitchen
// (`fsg synth`) and the generator tests/hhofg/make_hhofg_fixture.py, run with
// Debian's /usr/bin/python3, which writes front-end runs and map folders from it.
#pragma once

#include "tests/test_support.h"

#include <string>

namespace fsg::test {

// A small simulated kitchen, made once per test program (shared by its tests).
const std::string& hhofg_kitchen();
// Runs the generator ("frontend SEQ RUN ..." / "map SEQ DIR ..."); fails the test on error.
void make_hhofg(const std::string& args);
// Single-quotes a path for the shell.
std::string sq(const std::string& s);

}  // namespace fsg::test
