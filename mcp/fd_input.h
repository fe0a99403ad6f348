// An input stream buffer over a file descriptor (read(2) in 64 KiB blocks):
// std::cin, tied to C stdio, hands LineReader one character per locked
// getc(), which makes skipping a 64 MiB hostile line take seconds.
#pragma once

#include <streambuf>

namespace fsg::mcp {

class FdInputBuffer : public std::streambuf {
 public:
  explicit FdInputBuffer(int fd) : fd_(fd) { setg(buf_, buf_, buf_); }

 protected:
  int_type underflow() override;

 private:
  int fd_;
  char buf_[1 << 16];
};

}  // namespace fsg::mcp
