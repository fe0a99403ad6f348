// Opening a store: file checks before SQLite sees the file, pragmas, version
// checks and migrations.
#include "storage/internal/schema.h"
#include "storage/internal/store_impl.h"

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace fsg {
namespace {

namespace fs = std::filesystem;
using K = StoreError::Kind;

std::uint32_t be32(const unsigned char* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | std::uint32_t(p[3]);
}

// Reads the 100-byte SQLite header. SQLite itself would accept a truncated
// file and fail later, mid-query; we refuse it up front with a clear message.
void check_file_header(const std::string& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw StoreError(K::Io, "cannot read '" + path + "': " + ec.message());
  if (size == 0) return;  // an empty file is a new database
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 100> h{};
  in.read(reinterpret_cast<char*>(h.data()), h.size());
  if (in.gcount() < 16 || std::memcmp(h.data(), "SQLite format 3", 16) != 0)
    throw StoreError(K::NotFsg, "'" + path + "' is not an fsg database (not an SQLite file)");
  if (in.gcount() < 100)
    throw StoreError(K::Corrupt, "'" + path + "' is truncated: its SQLite header is incomplete (" +
                                     std::to_string(in.gcount()) + " of 100 bytes)");
  std::uint64_t page_size = (std::uint32_t(h[16]) << 8) | h[17];
  if (page_size == 1) page_size = 65536;
  const std::uint32_t pages = be32(&h[28]);
  const bool pages_valid = be32(&h[24]) == be32(&h[92]) && pages > 0;
  if (pages_valid && size < page_size * pages)
    throw StoreError(K::Corrupt, "'" + path + "' is truncated or corrupted: its header says " +
                                     std::to_string(pages) + " pages of " + std::to_string(page_size) +
                                     " bytes (" + std::to_string(page_size * pages) + " bytes) but the file has " +
                                     std::to_string(size) + " bytes");
}

bool has_user_tables(sql::Database& db) {
  return db.query_int64("SELECT count(*) FROM sqlite_master") > 0;
}

}  // namespace

int Store::code_schema_version() { return schema::latest_version(); }

Store::Store(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Store::Store(Store&&) noexcept = default;
Store& Store::operator=(Store&&) noexcept = default;
Store::~Store() = default;

const std::string& Store::path() const { return impl_->db.path(); }
int Store::schema_version() const { return impl_->version; }

Store Store::open(const std::string& path, const OpenOptions& options) {
  using Mode = OpenOptions::Mode;
  std::error_code ec;
  const bool exists = fs::exists(path, ec);
  if (!exists && options.mode != Mode::Create)
    throw StoreError(K::NotFound, "no database at '" + path + "'");
  if (exists && fs::is_directory(path, ec))
    throw StoreError(K::Io, "'" + path + "' is a directory, not an fsg database");
  if (exists) check_file_header(path);

  const auto sql_mode = options.mode == Mode::ReadOnly ? sql::Database::Mode::ReadOnly
                        : options.mode == Mode::Create ? sql::Database::Mode::ReadWriteCreate
                                                       : sql::Database::Mode::ReadWrite;
  std::unique_ptr<Impl> impl;
  try {
    impl = std::make_unique<Impl>(path, sql_mode);
  } catch (const sql::Error& e) {
    throw StoreError(K::Io, e.what());
  }
  impl->read_only = options.mode == Mode::ReadOnly;
  Impl& s = *impl;
  guarded(s, [&] {
    s.db.set_busy_timeout(options.busy_timeout_ms);
    s.db.exec("PRAGMA foreign_keys = ON");
    // A 64 MiB page cache and memory-mapped reads: R*Tree inserts and look-ups
    // touch pages all over the file, and SQLite's 2 MiB default thrashes once a
    // store holds more than a few 10^4 nodes (10^6-node inserts ran 8x slower).
    s.db.exec("PRAGMA cache_size = -65536");
    s.db.exec("PRAGMA mmap_size = 268435456");
    const std::int64_t app_id = s.db.query_int64("PRAGMA application_id");
    int version = static_cast<int>(s.db.query_int64("PRAGMA user_version"));
    const bool fresh = app_id == 0 && version == 0 && !has_user_tables(s.db);
    if (!fresh && app_id != schema::kApplicationId)
      throw StoreError(K::NotFsg, "'" + path + "' is an SQLite database but not an fsg database (application_id " +
                                      std::to_string(app_id) + ")");
    if (version > schema::latest_version())
      throw StoreError(K::TooNew, "database '" + path + "' has schema version " + std::to_string(version) +
                                      ", newer than this fsg supports (" +
                                      std::to_string(schema::latest_version()) + "); upgrade fsg to open it");
    if (!s.read_only) {
      s.db.exec("PRAGMA journal_mode = WAL");
      s.db.exec("PRAGMA synchronous = NORMAL");
    }
    if (version < schema::latest_version()) {
      if (s.read_only)
        throw StoreError(K::ReadOnly, "database '" + path + "' has schema version " + std::to_string(version) +
                                          " and needs migrating to " + std::to_string(schema::latest_version()) +
                                          "; open it read-write once");
      schema::migrate(s.db, version, schema::latest_version());
      version = schema::latest_version();
    }
    s.version = version;
    if (options.verify) {
      sql::Statement st = s.db.prepare("PRAGMA quick_check(5)");
      std::string problems;
      while (st.step()) {
        const std::string line = st.column_text(0);
        if (line != "ok") problems += (problems.empty() ? "" : "; ") + line;
      }
      if (!problems.empty()) throw StoreError(K::Corrupt, "database '" + path + "' is corrupted: " + problems);
    }
  });
  return Store(std::move(impl));
}

std::string Store::check_integrity() const {
  return guarded(*impl_, [&] {
    sql::Statement st = impl_->db.cached("PRAGMA integrity_check(20)");
    std::string out;
    while (st.step()) out += (out.empty() ? "" : "\n") + st.column_text(0);
    return out;
  });
}

// ---- transactions -------------------------------------------------------------

struct Store::Transaction::Impl {
  Store::Impl& store;
  sql::Transaction tx;
  explicit Impl(Store::Impl& s) : store(s), tx(s.db) {}
};

Store::Transaction::Transaction(Store& store)
    : impl_(guarded(*store.impl_, [&] { return std::make_unique<Impl>(*store.impl_); })) {}

Store::Transaction::~Transaction() = default;

void Store::Transaction::commit() {
  guarded(impl_->store, [&] { impl_->tx.commit(); });
}

}  // namespace fsg
