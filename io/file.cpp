#include "io/file.h"

#include "io/json_reader.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

namespace fsg::io {

std::string read_file(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  const std::string name = (what.empty() ? "" : what + " ") + "'" + path + "'";
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(name + " does not exist");
  if (fs::is_directory(st)) throw InputError(name + " is a directory, not a file");
  if (!fs::is_regular_file(st)) throw InputError(name + " is not a regular file");
  // fopen, not ifstream: its errors carry errno, and a read error is told
  // apart from the end of the file.
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError(name + " cannot be read: " + std::strerror(errno));
  std::string out;
  char buf[1 << 16];
  for (;;) {
    const std::size_t n = std::fread(buf, 1, sizeof buf, f.get());
    out.append(buf, n);
    if (out.size() > kMaxInputBytes) throw InputError(name + " is larger than 1 GiB");
    if (n < sizeof buf) break;
  }
  if (std::ferror(f.get())) throw InputError(name + " cannot be read: " + std::strerror(errno));
  return out;
}

}  // namespace fsg::io
