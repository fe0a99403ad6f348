#include "cli/stdout_check.h"

#include "cli/args.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace fsg::cli {

int check_stdout(const std::string& name, int code) {
  errno = 0;
  std::cout.flush();
  const bool failed = std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout.good();
  if (!failed) return code;
  const int err = errno;
  std::cerr << name << ": cannot write standard output: " << (err ? std::strerror(err) : "write error") << "\n";
  return kExitFailure;
}

}  // namespace fsg::cli
