// Opening a store: file checks before SQLite sees the file, pragmas, version
// checks and migrations.
#include "storage/internal/schema.h"
#include "storage/internal/store_impl.h"

#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

namespace fsg {
namespace {

namespace fs = std::filesystem;
using K = StoreError::Kind;

std::uint32_t be32(const unsigned char* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | std::uint32_t(p[3]);
}

// Reads the 100-byte SQLite header. SQLite itself would accept a truncated
// file and fail later, mid-query; we refuse it up front with a clear message.
void check_file_header_once(const std::string& path, bool read_only) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw StoreError(K::Io, "cannot read '" + path + "': " + ec.message());
  if (size == 0) {
    // An empty file becomes a new database only for a command that writes.
    if (read_only)
      throw StoreError(K::NotFsg, "'" + path + "' is an empty file, not an fsg database (create one with `fsg init " +
                                      path + "`)");
    return;
  }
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

// The header is read without SQLite's locks: another process checkpointing
// its write-ahead log into the file (a writer closing) writes page 1, with the
// new page count, before the pages after it, so for a moment the file looks
// truncated, and the writer may delete its -wal right after. So a "truncated"
// verdict is believed only once the file has stood still: the same size on
// two reads 25 ms apart with no -wal beside it. While it is still moving (or a
// -wal is there) it is read again, for up to 5 s: a loaded machine (a test
// suite on 2 cores) can stretch a checkpoint well past the old half second.
void check_file_header(const std::string& path, bool read_only) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  std::uintmax_t last_size = static_cast<std::uintmax_t>(-1);
  for (;;) {
    try {
      check_file_header_once(path, read_only);
      return;
    } catch (const StoreError& e) {
      if (e.kind() != K::Corrupt) throw;
      std::error_code ec;
      const std::uintmax_t size = fs::file_size(path, ec);
      const bool moving = fs::exists(path + "-wal", ec) || size != last_size;
      if (!moving || std::chrono::steady_clock::now() > deadline) throw;
      last_size = size;
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
  }
}

bool has_user_tables(sql::Database& db) {
  return db.query_int64("SELECT count(*) FROM sqlite_master") > 0;
}

// Did a read-only open fail because SQLite could not create or open the
// WAL index (-shm) in a folder this process may not write?
bool needs_immutable_fallback(const std::string& path, const StoreError& e) {
  if (e.kind() != K::ReadOnly && e.kind() != K::Io) return false;
  const fs::path dir = fs::absolute(path).parent_path();
  return access(dir.c_str(), W_OK) != 0;
}

// A writer needs to write the file and, for its -wal and -shm files, its
// folder. SQLite reports a read-only file system or file as "unable to open
// database file" or "attempt to write a readonly database"; say which it is.
void check_writable(const std::string& path, bool exists) {
  const fs::path dir = fs::absolute(path).parent_path();
  const auto refuse = [&](const std::string& what, int err) {
    if (err == EROFS) throw StoreError(K::ReadOnly, what + " on a read-only file system");
    if (err == EACCES || err == EPERM) throw StoreError(K::ReadOnly, what + " read-only to this process (no write permission)");
  };
  if (exists && access(path.c_str(), W_OK) != 0) refuse("database '" + path + "' is", errno);
  if (access(dir.c_str(), W_OK) != 0)
    refuse(exists ? "database '" + path + "' can be read but not written: a writer adds its -wal and -shm files "
                    "beside it, and its folder '" + dir.string() + "' is"
                  : "cannot create database '" + path + "': its folder '" + dir.string() + "' is",
           errno);
  // Anything else (a missing folder) is SQLite's to report.
}

}  // namespace

int Store::code_schema_version() { return schema::latest_version(); }

void Store::check_path(const std::string& path) {
  if (path.empty())
    throw StoreError(K::Invalid, "the database path is empty (SQLite would open a temporary database that keeps nothing); "
                                 "name a file");
  if (path == ":memory:")
    throw StoreError(K::Invalid, "':memory:' is SQLite's in-memory database, which keeps nothing; name a file (./:memory: "
                                 "for a file of that name)");
  if (path.find('\0') != std::string::npos)
    throw StoreError(K::Invalid, "the database path contains a NUL character");
}

std::unique_ptr<StoreBackend> SqliteBackend::open(const std::string& path, const OpenOptions& options) {
  using Mode = OpenOptions::Mode;
  std::error_code ec;
  const bool exists = fs::exists(path, ec);
  if (!exists && options.mode != Mode::Create)
    throw StoreError(K::NotFound, "no database at '" + path + "'");
  if (exists && fs::is_directory(path, ec))
    throw StoreError(K::Io, "'" + path + "' is a directory, not an fsg database");
  const bool read_only = options.mode == Mode::ReadOnly;
  if (exists) check_file_header(path, read_only);
  if (!read_only) check_writable(path, exists);

  if (read_only) {
    try {
      return open_checked(path, options, sql::Database::Mode::ReadOnly);
    } catch (const StoreError& e) {
      // A reader needs the -shm file beside a WAL database; in a folder it may
      // not write (and without one) SQLite cannot make it. Such a file cannot
      // change under us, so read it as immutable, unless a write-ahead log
      // still holds commits that are not in the database file.
      if (!needs_immutable_fallback(path, e)) throw;
      const std::string wal = path + "-wal";
      std::error_code ec;
      if (fs::exists(wal, ec) && fs::file_size(wal, ec) > 0)
        throw StoreError(K::ReadOnly, "database '" + path + "' lies in a folder fsg cannot write and its write-ahead log '" +
                                          wal + "' holds commits not yet in the file; open it once where it can be written");
      return open_checked(path, options, sql::Database::Mode::ReadOnlyImmutable);
    }
  }
  return open_checked(path, options,
                      options.mode == Mode::Create ? sql::Database::Mode::ReadWriteCreate : sql::Database::Mode::ReadWrite);
}

std::unique_ptr<StoreBackend> SqliteBackend::open_checked(const std::string& path, const OpenOptions& options,
                                                         sql::Database::Mode sql_mode) {
  std::unique_ptr<Store::Impl> impl;
  try {
    impl = std::make_unique<Store::Impl>(path, sql_mode);
  } catch (const sql::Error& e) {
    throw StoreError(e.is_readonly() ? K::ReadOnly : K::Io, e.what());
  }
  impl->read_only = options.mode == OpenOptions::Mode::ReadOnly;
  Store::Impl& s = *impl;
  guarded(s, [&] {
    s.db.set_busy_timeout(options.busy_timeout_ms);
    s.db.exec("PRAGMA foreign_keys = ON");
    // A 64 MiB page cache and memory-mapped reads: R*Tree inserts and look-ups
    // touch pages all over the file, and SQLite's 2 MiB default thrashes once a
    // store holds more than a few 10^4 nodes (10^6-node inserts ran 8x slower).
    s.db.exec("PRAGMA cache_size = -65536");
    s.db.exec("PRAGMA mmap_size = 268435456");
    // What the file holds; refused before anything is written to it.
    struct State {
      std::int64_t app_id;
      int version;
      bool fresh;
    };
    // The three reads are one snapshot: read one by one, another process's
    // creation could commit between them, and a file would look like tables
    // without fsg's application_id (`fsg import r.fsg & fsg import r.fsg`).
    const auto read_snapshot = [&](bool in_transaction) {
      if (!in_transaction) s.db.exec("BEGIN");
      try {
        State st{s.db.query_int64("PRAGMA application_id"), static_cast<int>(s.db.query_int64("PRAGMA user_version")),
                 false};
        st.fresh = st.app_id == 0 && st.version == 0 && !has_user_tables(s.db);
        if (!in_transaction) s.db.exec("COMMIT");
        return st;
      } catch (...) {
        if (!in_transaction) s.db.exec("ROLLBACK");
        throw;
      }
    };
    const auto read_state = [&](bool in_transaction) {
      const State st = read_snapshot(in_transaction);
      if (st.fresh && s.read_only)
        throw StoreError(K::NotFsg, "'" + path + "' is an empty SQLite database, not an fsg database (create one with `fsg init " +
                                        path + "`)");
      if (!st.fresh && st.app_id != schema::kApplicationId)
        throw StoreError(K::NotFsg, "'" + path + "' is an SQLite database but not an fsg database (application_id " +
                                        std::to_string(st.app_id) + ")");
      if (st.version > schema::latest_version())
        throw StoreError(K::TooNew, "database '" + path + "' has schema version " + std::to_string(st.version) +
                                        ", newer than this fsg supports (" +
                                        std::to_string(schema::latest_version()) + "); upgrade fsg to open it");
      return st;
    };
    int version = read_state(false).version;
    if (version < schema::latest_version() && s.read_only)
      throw StoreError(K::ReadOnly, "database '" + path + "' has schema version " + std::to_string(version) +
                                        ", older than this fsg's " + std::to_string(schema::latest_version()) +
                                        "; read commands never write: migrate it with `fsg init " + path + "`");
    // Checks that only read come first: a corrupted file is refused before
    // anything (the journal mode, a migration) is written to it.
    if (options.verify) {
      sql::Statement st = s.db.prepare("PRAGMA quick_check(5)");
      std::string problems;
      while (st.step()) {
        const std::string line = st.column_text(0);
        if (line != "ok") problems += (problems.empty() ? "" : "; ") + line;
      }
      if (!problems.empty())
        throw StoreError(K::Corrupt, "database '" + path + "' is corrupted: " + problems +
                                         " (nothing was written; restore it from a backup)");
    }
    if (!s.read_only) {
      s.db.exec("PRAGMA journal_mode = WAL");
      s.db.exec("PRAGMA synchronous = NORMAL");
    }
    if (version < schema::latest_version()) {
      // Under the write lock, and from the version read under it: another
      // process creating or migrating the same file (`fsg init r.fsg & fsg init
      // r.fsg`) has either finished, and there is nothing left to do, or waits.
      sql::Transaction tx(s.db);
      version = read_state(true).version;
      schema::migrate_in_transaction(s.db, version, schema::latest_version());
      tx.commit();
      version = schema::latest_version();
    }
    s.version = version;
  });
  return std::unique_ptr<StoreBackend>(new SqliteBackend(std::move(impl)));
}

std::string SqliteBackend::check_integrity() const {
  return guarded(*impl_, [&] {
    sql::Statement st = impl_->db.cached("PRAGMA integrity_check(20)");
    std::string out;
    while (st.step()) out += (out.empty() ? "" : "\n") + st.column_text(0);
    return out;
  });
}

// ---- transactions -------------------------------------------------------------

namespace {

class SqliteTransaction final : public BackendTransaction {
 public:
  explicit SqliteTransaction(Store::Impl& s) : store_(s), tx_(s.db) {}
  void commit() override {
    guarded(store_, [&] { tx_.commit(); });
  }

 private:
  Store::Impl& store_;
  sql::Transaction tx_;
};

}  // namespace

std::unique_ptr<BackendTransaction> SqliteBackend::begin() {
  return guarded(*impl_, [&] { return std::unique_ptr<BackendTransaction>(new SqliteTransaction(*impl_)); });
}

}  // namespace fsg
