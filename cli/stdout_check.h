// Standard output is written through a buffer: a write error (a full disk,
// `> /dev/full`) may only show when it is flushed, long after the command's
// last `<<`. fsg's std::cout writes through StdoutBuffer, which keeps the
// first error's errno, and every command ends through check_stdout, so such
// an error is reported with its reason and exits 1.
#pragma once

#include <streambuf>
#include <string>

namespace fsg::cli {

// Puts std::cout on a buffer over file descriptor 1 that remembers the first
// write error. Code that writes to stdout's FILE* as well (libedit's prompt)
// must flush std::cout first.
void install_stdout_buffer();

// Flushes std::cout. After a write error prints "NAME: cannot write standard
// output: REASON" to stderr and returns 1 (kExitFailure); else `code`.
int check_stdout(const std::string& name, int code);

}  // namespace fsg::cli
