#include "cli/output_file.h"

#include "cli/common.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace fsg::cli {
namespace {

namespace fs = std::filesystem;

// Writes all of `text` to `fd`; false (errno set) on a short or failed write.
bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

CommandError write_error(const std::string& path, const std::string& cause) {
  return CommandError("cannot write '" + path + "': " + cause);
}

}  // namespace

std::string os_cause() { return std::strerror(errno); }

std::vector<std::string> database_files(const std::string& db) {
  return {db, db + "-wal", db + "-shm", db + "-journal"};
}

void refuse_output_over_input(const std::string& output, const std::vector<std::string>& inputs) {
  struct stat out {};
  if (::stat(output.c_str(), &out) != 0) return;  // not there yet: a new file
  for (const std::string& in : inputs) {
    struct stat st {};
    if (::stat(in.c_str(), &st) != 0) continue;
    if (st.st_dev == out.st_dev && st.st_ino == out.st_ino)
      throw CommandError("refusing to write '" + output + "': it is the same file as the input '" + in +
                         "', which writing would destroy; choose another output");
  }
}

OutputFile::OutputFile(const std::string& path) : path_(path), target_(path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);  // follows symlinks
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    in_place_ = true;  // a device, FIFO or terminal cannot be replaced
    write_path_ = path;
    return;
  }
  if (fs::is_symlink(fs::symlink_status(path, ec))) {
    const fs::path resolved = fs::weakly_canonical(path, ec);
    if (!ec) target_ = resolved.string();
  }
  static std::atomic<int> counter{0};
  const fs::path t(target_);
  write_path_ = (t.parent_path() / ("." + t.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                                    std::to_string(counter++)))
                    .string();
}

OutputFile::~OutputFile() {
  if (!in_place_ && !committed_) ::unlink(write_path_.c_str());
}

void OutputFile::commit() {
  if (in_place_) {
    committed_ = true;
    return;
  }
  const int fd = ::open(write_path_.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw write_error(path_, os_cause());
  // The old file's permissions carry over to its replacement.
  struct stat old {};
  if (::stat(target_.c_str(), &old) == 0) (void)::fchmod(fd, old.st_mode & 07777);
  const bool synced = ::fsync(fd) == 0;
  const std::string cause = synced ? "" : os_cause();
  if (::close(fd) != 0 && synced) throw write_error(path_, os_cause());
  if (!synced) throw write_error(path_, cause);
  if (::rename(write_path_.c_str(), target_.c_str()) != 0) throw write_error(path_, os_cause());
  committed_ = true;
  // The rename itself reaches the disk with the folder.
  const std::string dir = fs::path(target_).parent_path().empty() ? "." : fs::path(target_).parent_path().string();
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    (void)::fsync(dfd);
    ::close(dfd);
  }
}

void write_output_file(const std::string& path, const std::string& text) {
  OutputFile file(path);
  const int flags = file.in_place() ? O_WRONLY | O_TRUNC | O_CLOEXEC : O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC;
  const int fd = ::open(file.write_path().c_str(), flags, 0666);
  if (fd < 0) throw write_error(path, os_cause());
  if (!write_all(fd, text)) {
    const std::string cause = os_cause();
    ::close(fd);
    throw write_error(path, cause);
  }
  if (::close(fd) != 0) throw write_error(path, os_cause());
  file.commit();
}

}  // namespace fsg::cli
