// Shared test helpers: temporary folders, the real-data folder, running fsg.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace fsg::test {

// A fresh folder under the system temp dir, removed on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

// ../shared/data/<sub>, or "" when the shared folder is absent.
std::string shared_data(const std::string& sub);
std::string source_path(const std::string& rel);

// Skips the current test, visibly, when the real data is not there.
#define FSG_REQUIRE_SHARED(var, sub)                                                        \
  const std::string var = ::fsg::test::shared_data(sub);                                    \
  if (var.empty()) GTEST_SKIP() << "real data ../shared/data/" sub " is absent; skipping"

struct CommandResult {
  int exit_code{-1};
  std::string out;  // stdout
  std::string err;  // stderr
};
// Runs the built `fsg` with the given shell-quoted argument string.
CommandResult run_fsg(const std::string& args, const std::string& stdin_text = "");
// Runs `prefix 'fsg' args` through sh (prefix: e.g. "ulimit -f 64;" or a
// command that drops privileges, ending with a space).
CommandResult run_fsg_as(const std::string& prefix, const std::string& args, const std::string& stdin_text = "");
// `fsg ARGS`'s standard output; a nonzero exit fails the test (naming the
// command and its stderr) and returns "".
std::string fsg_out(const std::string& args);

std::string read_text(const std::string& path);
void write_text(const std::string& path, const std::string& text);

}  // namespace fsg::test
