// Standard output is written through buffers: a write error (a full disk,
// `> /dev/full`) may only show when they are flushed at exit. Every command
// ends through check_stdout, so such an error is reported and exits 1.
#pragma once

#include <string>

namespace fsg::cli {

// Flushes std::cout and stdout. On a write error prints "NAME: cannot write
// standard output: REASON" to stderr and returns 1 (kExitFailure); else `code`.
int check_stdout(const std::string& name, int code);

}  // namespace fsg::cli
