// RAII wrapper over libpq: one connection, prepared statements cached per SQL
// text, results read as text (PostgreSQL prints float8 with the shortest
// digits that read back to the same double, so values round-trip exactly).
// Internal to storage/: libpq-fe.h stays out of every public header.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

struct pg_conn;
struct pg_result;

namespace fsg::pg {

// A server failure: SQLSTATE (five characters; "" when the connection itself
// failed) and a message naming the server.
class Error : public std::runtime_error {
 public:
  Error(std::string sqlstate, const std::string& what) : std::runtime_error(what), sqlstate_(std::move(sqlstate)) {}
  const std::string& sqlstate() const { return sqlstate_; }
  // Serialization failure, deadlock, lock or statement timeout: try again later.
  bool is_busy() const;
  // A read-only transaction or a role without the privilege.
  bool is_read_only() const;
  bool is_constraint() const { return sqlstate_.rfind("23", 0) == 0; }
  bool is_connection() const { return sqlstate_.empty() || sqlstate_.rfind("08", 0) == 0; }

 private:
  std::string sqlstate_;
};

// Parameters, sent as text (numbers printed exactly) or, for blobs, as bytes.
class Params {
 public:
  Params& add(std::int64_t v);
  Params& add(int v) { return add(static_cast<std::int64_t>(v)); }
  Params& add(double v);
  Params& add(std::string_view v);
  Params& add(const char* v) { return add(std::string_view(v)); }
  Params& add(const std::string& v) { return add(std::string_view(v)); }
  Params& add_blob(const void* data, std::size_t bytes);
  Params& add_null();
  std::size_t size() const { return values_.size(); }

 private:
  friend class Connection;
  std::vector<std::string> values_;
  std::vector<char> null_;
  std::vector<int> formats_;
};

class Result {
 public:
  explicit Result(pg_result* r) : r_(r) {}
  ~Result();
  Result(Result&& o) noexcept : r_(o.r_) { o.r_ = nullptr; }
  Result& operator=(Result&& o) noexcept;
  Result(const Result&) = delete;
  Result& operator=(const Result&) = delete;

  int rows() const;
  bool is_null(int row, int col) const;
  std::int64_t int64(int row, int col) const;
  double real(int row, int col) const;
  std::string text(int row, int col) const;
  std::vector<std::uint8_t> blob(int row, int col) const;  // bytea, hex output
  std::int64_t affected() const;                            // rows an INSERT/UPDATE/DELETE touched
  std::string command_status() const;                       // "COMMIT", "ROLLBACK", "INSERT 0 1", ...

 private:
  const char* raw(int row, int col) const;
  pg_result* r_;
};

class Connection {
 public:
  // `uri` is passed to libpq as is; `display` (the address without its
  // password) is what messages name.
  Connection(const std::string& uri, std::string display);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  const std::string& display() const { return display_; }
  std::string user() const;
  // One or more statements without parameters.
  Result exec(std::string_view sql);
  // One statement with parameters ($1, $2, ...), prepared once per SQL text.
  Result query(const std::string& sql, const Params& params = {});
  // COPY ... FROM STDIN with rows already in COPY's text format.
  void copy_in(const std::string& sql, const std::string& data);
  bool in_transaction() const;  // inside BEGIN ... COMMIT (also after an error in it)

  [[noreturn]] void fail_result(pg_result* r, std::string_view context) const;

 private:
  pg_conn* conn_{nullptr};
  std::string display_;
  std::map<std::string, std::string, std::less<>> prepared_;  // SQL text -> statement name
};

// The address as messages may print it: no password in the user part or in
// the parameters.
std::string redact_address(const std::string& uri);

// Text for COPY's text format: backslash, tab, newline and carriage return escaped.
void append_copy_text(std::string& out, std::string_view v);
void append_copy_real(std::string& out, double v);
void append_copy_blob(std::string& out, const std::uint8_t* data, std::size_t n);

}  // namespace fsg::pg
