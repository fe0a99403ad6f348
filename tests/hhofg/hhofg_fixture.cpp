#include "tests/hhofg/hhofg_fixture.h"

#include <filesystem>

namespace fsg::test {

std::string sq(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

const std::string& hhofg_kitchen() {
  static TempDir* dir = new TempDir;  // lives until the program ends
  static const std::string seq = [] {
    const std::string p = dir->path("kitchen");
    const CommandResult r = run_fsg("synth " + sq(p) +
                                    " --scene kitchen --seed 3 --frames 12 --width 160 --height 120 --noise clean");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return p;
  }();
  return seq;
}

void make_hhofg(const std::string& args) {
  const CommandResult r =
      run_shell("timeout 120 /usr/bin/python3 " + sq(source_path("tests/hhofg/make_hhofg_fixture.py")) + " " + args);
  ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.err;
}

}  // namespace fsg::test
