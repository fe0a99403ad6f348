#include "storage/internal/sqlite.h"

#include <sqlite3.h>

#include <cctype>
#include <cstring>
#include <limits>

namespace fsg::sql {

bool Error::is_corruption() const {
  const int primary = code_ & 0xff;
  return primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB;
}

bool Error::is_busy() const {
  const int primary = code_ & 0xff;
  return primary == SQLITE_BUSY || primary == SQLITE_LOCKED;
}

// ---- Database ---------------------------------------------------------------

bool Error::is_readonly() const { return (code_ & 0xff) == SQLITE_READONLY; }

namespace {

// file: URI of a path (RFC 3986 percent-encoding of everything but unreserved characters and '/').
std::string file_uri(const std::string& path, const char* query) {
  static const char* hex = "0123456789ABCDEF";
  std::string out = "file:";
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      out.push_back(static_cast<char>(c));
    } else {
      out.push_back('%');
      out.push_back(hex[c >> 4]);
      out.push_back(hex[c & 15]);
    }
  }
  return out + "?" + query;
}

}  // namespace

Database::Database(const std::string& path, Mode mode) : path_(path) {
  int flags = SQLITE_OPEN_NOMUTEX;
  // A plain path, never a URI: this SQLite may be built to read "file:..." as
  // one (SQLITE_USE_URI) even without SQLITE_OPEN_URI, so such a relative name
  // gets a "./" that keeps it a file name. (Store::open refuses "" and ":memory:".)
  std::string name = path.rfind("file:", 0) == 0 ? "./" + path : path;
  switch (mode) {
    case Mode::ReadOnly: flags |= SQLITE_OPEN_READONLY; break;
    case Mode::ReadWrite: flags |= SQLITE_OPEN_READWRITE; break;
    case Mode::ReadWriteCreate: flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE; break;
    case Mode::ReadOnlyImmutable:
      flags |= SQLITE_OPEN_READONLY | SQLITE_OPEN_URI;
      name = file_uri(path, "immutable=1");
      break;
  }
  const int rc = sqlite3_open_v2(name.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close_v2(db_);
    db_ = nullptr;
    throw Error(rc, "cannot open database '" + path + "': " + msg);
  }
  sqlite3_extended_result_codes(db_, 1);
}

Database::~Database() {
  for (auto& [sql, entry] : cache_) sqlite3_finalize(entry.stmt);
  sqlite3_close_v2(db_);
}

Statement Database::cached(const std::string& sql) {
  auto it = cache_.find(sql);
  if (it == cache_.end()) {
    Statement fresh(*this, sql);
    CacheEntry entry;
    std::swap(entry.stmt, fresh.stmt_);
    it = cache_.emplace(sql, entry).first;
  }
  if (it->second.in_use) return Statement(*this, sql);
  it->second.in_use = true;
  return Statement(*this, it->second.stmt, &it->second.in_use);
}

namespace {

// What a statement does, in the project's words ("reading the nodes table"),
// for messages: the SQL text itself means nothing to a user of fsg.
std::string what_statement_does(const std::string& sql) {
  std::string upper(sql);
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  auto table_after = [&](const char* keyword) -> std::string {
    const std::size_t at = upper.find(keyword);
    if (at == std::string::npos) return "";
    std::size_t b = at + std::strlen(keyword);
    while (b < sql.size() && (sql[b] == ' ' || sql[b] == '\n')) ++b;
    std::size_t e = b;
    while (e < sql.size() && (std::isalnum(static_cast<unsigned char>(sql[e])) || sql[e] == '_')) ++e;
    return sql.substr(b, e - b);
  };
  const std::size_t start = upper.find_first_not_of(" \n");
  const std::string verb = start == std::string::npos ? "" : upper.substr(start, 6);
  std::string table, action;
  if (verb == "SELECT" || verb.rfind("WITH", 0) == 0) action = "reading", table = table_after(" FROM ");
  else if (verb == "INSERT" || verb.rfind("REPLAC", 0) == 0) action = "writing", table = table_after(" INTO ");
  else if (verb == "UPDATE") action = "updating", table = table_after("UPDATE ");
  else if (verb == "DELETE") action = "deleting from", table = table_after(" FROM ");
  if (table.empty()) return "running a statement";
  return action + " the " + table + " table";
}

}  // namespace

void Database::fail(int rc, std::string_view context) const {
  std::string msg = "database '" + path_ + "': ";
  msg += context;
  msg += ": ";
  msg += db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
  throw Error(rc, msg);
}

void Database::exec(std::string_view sql) {
  char* err = nullptr;
  const std::string text(sql);
  const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errstr(rc);
    sqlite3_free(err);
    throw Error(rc, "database '" + path_ + "': " + msg);
  }
}

std::int64_t Database::query_int64(std::string_view sql) {
  Statement st = cached(std::string(sql));
  if (!st.step()) return 0;
  return st.column_int64(0);
}

std::int64_t Database::last_insert_rowid() const { return sqlite3_last_insert_rowid(db_); }
int Database::changes() const { return sqlite3_changes(db_); }
void Database::set_busy_timeout(int ms) { sqlite3_busy_timeout(db_, ms); }

// ---- Statement --------------------------------------------------------------

Statement::Statement(Database& db, std::string_view sql) : db_(&db) {
  if (sql.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) db.fail(SQLITE_TOOBIG, "prepare");
  const int rc = sqlite3_prepare_v3(db.handle(), sql.data(), static_cast<int>(sql.size()),
                                    SQLITE_PREPARE_PERSISTENT, &stmt_, nullptr);
  if (rc != SQLITE_OK) db.fail(rc, what_statement_does(std::string(sql)) + " (preparing it)");
}

Statement::Statement(Database& db, sqlite3_stmt* borrowed, bool* in_use)
    : db_(&db), stmt_(borrowed), in_use_(in_use) {}

void Statement::release() {
  if (!stmt_) return;
  if (in_use_) {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
    *in_use_ = false;
  } else {
    sqlite3_finalize(stmt_);
  }
  stmt_ = nullptr;
  in_use_ = nullptr;
}

Statement::~Statement() { release(); }

Statement::Statement(Statement&& o) noexcept : db_(o.db_), stmt_(o.stmt_), in_use_(o.in_use_) {
  o.stmt_ = nullptr;
  o.in_use_ = nullptr;
}

Statement& Statement::operator=(Statement&& o) noexcept {
  if (this != &o) {
    release();
    db_ = o.db_;
    stmt_ = o.stmt_;
    in_use_ = o.in_use_;
    o.stmt_ = nullptr;
    o.in_use_ = nullptr;
  }
  return *this;
}

#define FSG_BIND_CHECK(call)                     \
  do {                                           \
    const int rc_ = (call);                      \
    if (rc_ != SQLITE_OK) db_->fail(rc_, "bind"); \
  } while (0)

Statement& Statement::bind(int index, std::int64_t v) {
  FSG_BIND_CHECK(sqlite3_bind_int64(stmt_, index, v));
  return *this;
}
Statement& Statement::bind(int index, double v) {
  FSG_BIND_CHECK(sqlite3_bind_double(stmt_, index, v));
  return *this;
}
Statement& Statement::bind(int index, std::string_view v) {
  FSG_BIND_CHECK(sqlite3_bind_text64(stmt_, index, v.data(), v.size(), SQLITE_TRANSIENT, SQLITE_UTF8));
  return *this;
}
Statement& Statement::bind_blob(int index, const void* data, std::size_t bytes) {
  FSG_BIND_CHECK(sqlite3_bind_blob64(stmt_, index, bytes ? data : "", bytes, SQLITE_TRANSIENT));
  return *this;
}
Statement& Statement::bind_null(int index) {
  FSG_BIND_CHECK(sqlite3_bind_null(stmt_, index));
  return *this;
}
#undef FSG_BIND_CHECK

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  const std::string sql = sqlite3_sql(stmt_) ? sqlite3_sql(stmt_) : "";
  sqlite3_reset(stmt_);
  db_->fail(rc, what_statement_does(sql));
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::int64_t Statement::column_int64(int i) const { return sqlite3_column_int64(stmt_, i); }
double Statement::column_double(int i) const { return sqlite3_column_double(stmt_, i); }
std::string Statement::column_text(int i) const {
  const auto* p = sqlite3_column_text(stmt_, i);
  const int n = sqlite3_column_bytes(stmt_, i);
  return p ? std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(n)) : std::string();
}
std::vector<std::uint8_t> Statement::column_blob(int i) const {
  const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt_, i));
  const int n = sqlite3_column_bytes(stmt_, i);
  return p ? std::vector<std::uint8_t>(p, p + n) : std::vector<std::uint8_t>();
}
bool Statement::column_is_null(int i) const { return sqlite3_column_type(stmt_, i) == SQLITE_NULL; }

// ---- Transaction ------------------------------------------------------------

Transaction::Transaction(Database& db) : db_(db) { db_.exec("BEGIN IMMEDIATE"); }

Transaction::~Transaction() {
  if (!active_) return;
  try {
    db_.exec("ROLLBACK");
  } catch (...) {
    // Destructors must not throw; SQLite has already rolled back on most errors.
  }
}

void Transaction::commit() {
  db_.exec("COMMIT");
  active_ = false;
}

}  // namespace fsg::sql
