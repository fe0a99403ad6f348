#include "engine/labels/label_files.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace fsg {
namespace {

// A file mapped read-only (private), unmapped when the last holder lets go.
// Each fsg process that compares labels loads WordNet once; reading
// data.noun (15 MB) and index.noun (5 MB) into strings cost about 0.13 s of
// CPU per start, nearly all of it the kernel filling fresh pages
// (docs/benchmarks.md, "Process start"). Mapped, only the pages a lookup
// touches are read, straight from the page cache: all of index.noun (its line
// starts are indexed) and the few synsets of data.noun the labels reach. The
// Debian package replaces the files by renaming new ones in, so a running
// process keeps the old, intact mapping.
class MappedFile {
 public:
  MappedFile() = default;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  // False when the path is not a readable regular file.
  bool open(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return false;
    struct stat st {};
    bool ok = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
    if (ok && st.st_size > 0) {
      void* p = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
      if (p == MAP_FAILED) {
        ok = false;
      } else {
        addr_ = p;
        size_ = static_cast<std::size_t>(st.st_size);
      }
    }
    ::close(fd);
    return ok;
  }
  ~MappedFile() {
    if (addr_) ::munmap(addr_, size_);
  }
  std::string_view text() const { return addr_ ? std::string_view(static_cast<const char*>(addr_), size_) : std::string_view(); }

 private:
  void* addr_{nullptr};
  std::size_t size_{0};
};

// The three WordNet files, held for as long as the WordNetNouns made from them lives.
struct MappedWordNet {
  MappedFile index, data, exc;
};

}  // namespace

std::string default_wordnet_dir() {
  const char* env = std::getenv("FSG_WORDNET_DIR");
  return env && *env ? std::string(env) : std::string("/usr/share/wordnet");
}

std::shared_ptr<const WordNetNouns> load_wordnet(const std::string& dir) {
  auto files = std::make_shared<MappedWordNet>();
  if (!files->index.open(dir + "/index.noun")) throw std::runtime_error("cannot read " + dir + "/index.noun");
  if (!files->data.open(dir + "/data.noun")) throw std::runtime_error("cannot read " + dir + "/data.noun");
  files->exc.open(dir + "/noun.exc");  // optional: without it morphy uses its rules only
  try {
    const std::string_view index = files->index.text(), data = files->data.text(), exc = files->exc.text();
    return std::make_shared<const WordNetNouns>(index, data, exc, std::move(files));
  } catch (const std::exception& e) {
    throw std::runtime_error(dir + "/" + e.what());
  }
}

std::shared_ptr<const LabelEmbeddings> load_label_embeddings(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read embeddings file " + path);
  return std::make_shared<const LabelEmbeddings>(LabelEmbeddings::parse(f, path));
}

}  // namespace fsg
