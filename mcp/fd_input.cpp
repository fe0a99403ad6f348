#include "mcp/fd_input.h"

#include <unistd.h>

#include <cerrno>

namespace fsg::mcp {

FdInputBuffer::int_type FdInputBuffer::underflow() {
  if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
  for (;;) {
    const ssize_t n = ::read(fd_, buf_, sizeof buf_);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return traits_type::eof();  // the end, or an error reading: both end the session
    setg(buf_, buf_, buf_ + n);
    return traits_type::to_int_type(*gptr());
  }
}

}  // namespace fsg::mcp
