#include "web/readers.h"

#include <sys/stat.h>

#include <stdexcept>

namespace fsg::web {
namespace {

std::string file_version(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "-";
  return std::to_string(st.st_mtim.tv_sec) + "." + std::to_string(st.st_mtim.tv_nsec) + ":" +
         std::to_string(st.st_size);
}

}  // namespace

std::string database_version(const std::string& db_path, const Store& store) {
  if (Store::is_server_address(db_path)) return "pg:" + std::to_string(store.data_version());
  return file_version(db_path) + "/" + file_version(db_path + "-wal");
}

ReaderPool::ReaderPool(std::string db_path) : path_(std::move(db_path)) { give_back(open_reader()); }

std::unique_ptr<Reader> ReaderPool::open_reader() const {
  OpenOptions o;
  o.mode = OpenOptions::Mode::ReadOnly;  // never migrates or writes: a viewer only looks
  Store store = [&] {
    try {
      return Store::open(path_, o);
    } catch (const StoreError& e) {
      if (e.kind() != StoreError::Kind::ReadOnly) throw;
      throw std::runtime_error(std::string(e.what()) +
                               "; the viewer never writes the database, so migrate it first with a writing "
                               "command (e.g. `fsg init DB`)");
    }
  }();
  const ql::Database db = ql::Database::open(path_);
  if (!db.ok()) throw std::runtime_error(db.error());
  // Before the query snapshot is taken: a commit in between shows as a newer
  // version at the next request, never as a snapshot older than its version.
  const std::string version = database_version(path_, store);
  return std::make_unique<Reader>(Reader{std::move(store), db.connect(), version});
}

ReaderPool::Lease ReaderPool::acquire() {
  std::unique_ptr<Reader> reader;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (!idle_.empty()) {
      reader = std::move(idle_.back());
      idle_.pop_back();
    }
  }
  if (!reader) reader = open_reader();
  const std::string now = database_version(path_, reader->store);
  if (now != reader->version) {
    reader->queries.refresh();
    reader->version = now;
  }
  return Lease(*this, std::move(reader));
}

void ReaderPool::give_back(std::unique_ptr<Reader> reader) {
  std::lock_guard<std::mutex> lock(mu_);
  idle_.push_back(std::move(reader));
}

ReaderPool::Lease::~Lease() {
  if (reader_) pool_.give_back(std::move(reader_));
}

}  // namespace fsg::web
