// RAII wrappers over the SQLite C API: connection, prepared statement,
// transaction. Internal to storage/: public headers never include this file,
// so sqlite3.h stays out of every consumer's include path.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace fsg::sql {

// An SQLite failure, carrying the primary result code and a message that
// names the database file.
class Error : public std::runtime_error {
 public:
  Error(int code, const std::string& what) : std::runtime_error(what), code_(code) {}
  int code() const { return code_; }
  bool is_corruption() const;
  bool is_busy() const;
  bool is_readonly() const;

 private:
  int code_;
};

class Database;

class Statement {
 public:
  Statement() = default;
  Statement(Database& db, std::string_view sql);
  // A statement borrowed from the database's cache: destruction resets it
  // (ending its read) and hands it back instead of finalizing it.
  Statement(Database& db, sqlite3_stmt* borrowed, bool* in_use);
  ~Statement();
  Statement(Statement&& o) noexcept;
  Statement& operator=(Statement&& o) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Binding is 1-based, as in SQLite. Returns *this for chaining.
  Statement& bind(int index, std::int64_t v);
  Statement& bind(int index, int v) { return bind(index, static_cast<std::int64_t>(v)); }
  Statement& bind(int index, double v);
  Statement& bind(int index, std::string_view v);
  Statement& bind(int index, const char* v) { return bind(index, std::string_view(v)); }
  Statement& bind(int index, const std::string& v) { return bind(index, std::string_view(v)); }
  Statement& bind_blob(int index, const void* data, std::size_t bytes);
  Statement& bind_null(int index);

  // Runs one step; true when a row is available.
  bool step();
  // Runs to completion, expecting no rows.
  void run();
  void reset();

  std::int64_t column_int64(int i) const;
  double column_double(int i) const;
  std::string column_text(int i) const;
  std::vector<std::uint8_t> column_blob(int i) const;
  bool column_is_null(int i) const;

 private:
  friend class Database;
  void release();
  Database* db_{nullptr};
  sqlite3_stmt* stmt_{nullptr};
  bool* in_use_{nullptr};  // non-null: borrowed from the cache
};

class Database {
 public:
  // ReadOnlyImmutable: read-only with `immutable=1` (no locks, no -shm): only
  // for a file nothing can change, such as one in a folder we cannot write.
  enum class Mode { ReadOnly, ReadWrite, ReadWriteCreate, ReadOnlyImmutable };
  Database(const std::string& path, Mode mode);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void exec(std::string_view sql);
  Statement prepare(std::string_view sql) { return Statement(*this, sql); }
  // Like prepare(), but reuses one compiled statement per SQL text (compiling
  // costs more than running most of our queries). If the cached one is
  // already in use (nested use of the same SQL), a fresh one is prepared.
  Statement cached(const std::string& sql);
  std::int64_t query_int64(std::string_view sql);
  std::int64_t last_insert_rowid() const;
  int changes() const;
  void set_busy_timeout(int ms);
  const std::string& path() const { return path_; }
  sqlite3* handle() { return db_; }

  // Throws an Error for result code rc, with context and SQLite's message.
  [[noreturn]] void fail(int rc, std::string_view context) const;

 private:
  struct CacheEntry {
    sqlite3_stmt* stmt{nullptr};
    bool in_use{false};
  };
  std::string path_;
  sqlite3* db_{nullptr};
  std::map<std::string, CacheEntry, std::less<>> cache_;
};

// BEGIN IMMEDIATE on construction; ROLLBACK on destruction unless commit()ed.
// IMMEDIATE takes the write lock up front so two writers wait (busy timeout)
// instead of deadlocking on lock upgrade.
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();
  bool active() const { return active_; }

 private:
  Database& db_;
  bool active_{true};
};

}  // namespace fsg::sql
