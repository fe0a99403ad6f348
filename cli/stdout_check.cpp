#include "cli/stdout_check.h"

#include "cli/args.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace fsg::cli {
namespace {

class StdoutBuffer : public std::streambuf {
 public:
  StdoutBuffer() { setp(buf_, buf_ + sizeof buf_); }
  int error() const { return error_; }

 protected:
  int overflow(int c) override {
    if (!drain()) return traits_type::eof();
    if (c != traits_type::eof()) {
      *pptr() = static_cast<char>(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  // Writes the buffer out; after the first error the rest is dropped.
  bool drain() {
    const char* p = pbase();
    while (p < pptr() && !error_) {
      const ssize_t n = ::write(STDOUT_FILENO, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) error_ = n < 0 ? errno : EIO;
      else p += n;
    }
    setp(buf_, buf_ + sizeof buf_);
    return !error_;
  }
  char buf_[1 << 16];
  int error_{0};
};

StdoutBuffer* g_buffer = nullptr;

}  // namespace

void install_stdout_buffer() {
  static StdoutBuffer buffer;
  g_buffer = &buffer;
  std::cout.rdbuf(&buffer);
  // On a terminal every output shows at once, in order with what goes to stderr.
  if (isatty(STDOUT_FILENO)) std::cout.setf(std::ios::unitbuf);
}

int check_stdout(const std::string& name, int code) {
  std::cout.flush();
  const int stdio_failed = std::fflush(stdout) != 0 ? errno : std::ferror(stdout) ? EIO : 0;
  const int err = g_buffer && g_buffer->error() ? g_buffer->error() : stdio_failed;
  if (!err && std::cout.good()) return code;
  std::cerr << name << ": cannot write standard output: " << std::strerror(err ? err : EIO) << "\n";
  return kExitFailure;
}

}  // namespace fsg::cli
