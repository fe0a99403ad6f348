#include "storage/postgres/pg_connection.h"

#include <libpq-fe.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace fsg::pg {
namespace {

std::string trimmed(const char* s) {
  std::string out = s ? s : "";
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

std::string real_text(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);  // 17 significant digits read back exactly
  return buf;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

bool Error::is_busy() const {
  return sqlstate_ == "40001" || sqlstate_ == "40P01" || sqlstate_ == "55P03" || sqlstate_ == "57014";
}

bool Error::is_read_only() const { return sqlstate_ == "25006" || sqlstate_ == "42501"; }

// ---- parameters -----------------------------------------------------------------

Params& Params::add(std::int64_t v) {
  values_.push_back(std::to_string(v));
  null_.push_back(0);
  formats_.push_back(0);
  return *this;
}

Params& Params::add(double v) {
  values_.push_back(real_text(v));
  null_.push_back(0);
  formats_.push_back(0);
  return *this;
}

Params& Params::add(std::string_view v) {
  values_.emplace_back(v);
  null_.push_back(0);
  formats_.push_back(0);
  return *this;
}

Params& Params::add_blob(const void* data, std::size_t bytes) {
  if (bytes == 0)
    values_.emplace_back();
  else
    values_.emplace_back(static_cast<const char*>(data), bytes);
  null_.push_back(0);
  formats_.push_back(1);
  return *this;
}

Params& Params::add_null() {
  values_.emplace_back();
  null_.push_back(1);
  formats_.push_back(0);
  return *this;
}

// ---- results ----------------------------------------------------------------------

Result::~Result() {
  if (r_) PQclear(r_);
}

Result& Result::operator=(Result&& o) noexcept {
  if (this != &o) {
    if (r_) PQclear(r_);
    r_ = o.r_;
    o.r_ = nullptr;
  }
  return *this;
}

int Result::rows() const { return PQntuples(r_); }
bool Result::is_null(int row, int col) const { return PQgetisnull(r_, row, col) != 0; }

const char* Result::raw(int row, int col) const {
  if (row >= PQntuples(r_) || col >= PQnfields(r_))
    throw std::runtime_error("the server's answer has no row " + std::to_string(row) + ", column " + std::to_string(col));
  return PQgetvalue(r_, row, col);
}

std::int64_t Result::int64(int row, int col) const {
  const char* s = raw(row, col);
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s, &end, 10);
  if (errno != 0 || end == s || *end != '\0')
    throw std::runtime_error(std::string("column ") + PQfname(r_, col) + " holds '" + s + "', not an integer");
  return v;
}

double Result::real(int row, int col) const {
  const char* s = raw(row, col);
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0')
    throw std::runtime_error(std::string("column ") + PQfname(r_, col) + " holds '" + s + "', not a number");
  return v;
}

std::string Result::text(int row, int col) const {
  const char* s = raw(row, col);
  return std::string(s, static_cast<std::size_t>(PQgetlength(r_, row, col)));
}

std::vector<std::uint8_t> Result::blob(int row, int col) const {
  const char* s = raw(row, col);
  const std::size_t n = static_cast<std::size_t>(PQgetlength(r_, row, col));
  if (n < 2 || s[0] != '\\' || s[1] != 'x' || n % 2 != 0)
    throw std::runtime_error(std::string("column ") + PQfname(r_, col) + " is not bytea in hex output");
  std::vector<std::uint8_t> out((n - 2) / 2);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const int hi = hex_value(s[2 + 2 * i]), lo = hex_value(s[3 + 2 * i]);
    if (hi < 0 || lo < 0) throw std::runtime_error(std::string("column ") + PQfname(r_, col) + " has a bad hex digit");
    out[i] = static_cast<std::uint8_t>(hi << 4 | lo);
  }
  return out;
}

std::string Result::command_status() const {
  const char* s = PQcmdStatus(r_);
  return s ? s : "";
}

std::int64_t Result::affected() const {
  const char* s = PQcmdTuples(r_);
  return s && *s ? std::strtoll(s, nullptr, 10) : 0;
}

// ---- connection -------------------------------------------------------------------

Connection::Connection(const std::string& uri, std::string display) : display_(std::move(display)) {
  // Our defaults first: the address's own parameters override them.
  const char* keys[] = {"connect_timeout", "application_name", "dbname", nullptr};
  const char* values[] = {"10", "fsg", uri.c_str(), nullptr};
  conn_ = PQconnectdbParams(keys, values, 1);
  if (!conn_) throw Error("", "cannot connect to PostgreSQL server '" + display_ + "': out of memory");
  if (PQstatus(conn_) != CONNECTION_OK) {
    const std::string why = trimmed(PQerrorMessage(conn_));
    PQfinish(conn_);
    conn_ = nullptr;
    throw Error("08001", "cannot connect to PostgreSQL server '" + display_ + "': " + why);
  }
  // Exact doubles in text (the default, but a server may be configured
  // otherwise), bytea in hex, and nothing printed on stderr by the server.
  exec("SET extra_float_digits = 1; SET bytea_output = 'hex'; SET client_min_messages = warning");
}

Connection::~Connection() {
  if (conn_) PQfinish(conn_);
}

std::string Connection::user() const { return PQuser(conn_) ? PQuser(conn_) : ""; }

void Connection::fail_result(pg_result* r, std::string_view context) const {
  std::string state, msg;
  if (r) {
    const char* s = PQresultErrorField(r, PG_DIAG_SQLSTATE);
    state = s ? s : "";
    const char* primary = PQresultErrorField(r, PG_DIAG_MESSAGE_PRIMARY);
    msg = primary ? primary : trimmed(PQresultErrorMessage(r));
    const char* detail = PQresultErrorField(r, PG_DIAG_MESSAGE_DETAIL);
    if (detail) msg += std::string(" (") + detail + ")";
    PQclear(r);
  }
  if (msg.empty()) msg = trimmed(PQerrorMessage(conn_));
  if (PQstatus(conn_) == CONNECTION_BAD) {
    state = "08006";
    msg = "lost the connection to the server: " + msg;
  }
  std::string what = "database '" + display_ + "': " + msg;
  if (!context.empty()) what += " (" + std::string(context) + ")";
  throw Error(state, what);
}

Result Connection::exec(std::string_view sql) {
  PGresult* r = PQexec(conn_, std::string(sql).c_str());
  const ExecStatusType st = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
  if (st != PGRES_COMMAND_OK && st != PGRES_TUPLES_OK) fail_result(r, "");
  return Result(r);
}

Result Connection::query(const std::string& sql, const Params& p) {
  auto it = prepared_.find(sql);
  if (it == prepared_.end()) {
    const std::string name = "fsg" + std::to_string(prepared_.size() + 1);
    PGresult* r = PQprepare(conn_, name.c_str(), sql.c_str(), static_cast<int>(p.size()), nullptr);
    if (!r || PQresultStatus(r) != PGRES_COMMAND_OK) fail_result(r, "preparing: " + sql.substr(0, 80));
    PQclear(r);
    it = prepared_.emplace(sql, name).first;
  }
  std::vector<const char*> values(p.size());
  std::vector<int> lengths(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    values[i] = p.null_[i] ? nullptr : p.values_[i].data();
    lengths[i] = static_cast<int>(p.values_[i].size());
  }
  PGresult* r = PQexecPrepared(conn_, it->second.c_str(), static_cast<int>(p.size()), values.data(), lengths.data(),
                               p.formats_.data(), 0);
  const ExecStatusType st = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
  if (st != PGRES_COMMAND_OK && st != PGRES_TUPLES_OK) fail_result(r, "");
  return Result(r);
}

void Connection::copy_in(const std::string& sql, const std::string& data) {
  PGresult* r = PQexec(conn_, sql.c_str());
  if (!r || PQresultStatus(r) != PGRES_COPY_IN) fail_result(r, "");
  PQclear(r);
  constexpr std::size_t kChunk = 1 << 20;
  for (std::size_t at = 0; at < data.size(); at += kChunk) {
    const std::size_t n = std::min(kChunk, data.size() - at);
    if (PQputCopyData(conn_, data.data() + at, static_cast<int>(n)) != 1) fail_result(nullptr, "sending COPY data");
  }
  if (PQputCopyEnd(conn_, nullptr) != 1) fail_result(nullptr, "ending COPY");
  PGresult* last = nullptr;
  bool failed = false;
  while (PGresult* res = PQgetResult(conn_)) {
    if (PQresultStatus(res) != PGRES_COMMAND_OK && !failed) {
      failed = true;
      if (last) PQclear(last);
      last = res;
      continue;
    }
    if (failed) {
      PQclear(res);
      continue;
    }
    if (last) PQclear(last);
    last = res;
  }
  if (failed) fail_result(last, "");
  if (last) PQclear(last);
}

bool Connection::in_transaction() const {
  const PGTransactionStatusType st = PQtransactionStatus(conn_);
  return st == PQTRANS_INTRANS || st == PQTRANS_INERROR || st == PQTRANS_ACTIVE;
}

// ---- helpers --------------------------------------------------------------------

std::string redact_address(const std::string& uri) {
  const std::size_t scheme = uri.find("://");
  if (scheme == std::string::npos) return uri;
  std::string out = uri;
  const std::size_t start = scheme + 3;
  const std::size_t end = std::min(out.find_first_of("/?", start), out.size());
  const std::size_t at = out.rfind('@', end == std::string::npos ? out.size() : end);
  if (at != std::string::npos && at >= start) {
    const std::size_t colon = out.find(':', start);
    if (colon != std::string::npos && colon < at) out.erase(colon, at - colon);
  }
  const std::size_t q = out.find('?');
  if (q == std::string::npos) return out;
  std::string kept;
  std::size_t pos = q + 1;
  while (pos <= out.size()) {
    std::size_t amp = out.find('&', pos);
    if (amp == std::string::npos) amp = out.size();
    const std::string param = out.substr(pos, amp - pos);
    if (param.rfind("password=", 0) != 0 && !param.empty()) kept += (kept.empty() ? "" : "&") + param;
    pos = amp + 1;
  }
  return out.substr(0, q) + (kept.empty() ? "" : "?" + kept);
}

void append_copy_text(std::string& out, std::string_view v) {
  for (char c : v) {
    switch (c) {
      case '\\': out += "\\\\"; break;
      case '\t': out += "\\t"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      default: out += c;
    }
  }
}

void append_copy_real(std::string& out, double v) { out += real_text(v); }

void append_copy_blob(std::string& out, const std::uint8_t* data, std::size_t n) {
  static const char* digits = "0123456789abcdef";
  out += "\\\\x";  // COPY's text format unescapes "\\" to the "\" of bytea's hex input
  for (std::size_t i = 0; i < n; ++i) {
    out += digits[data[i] >> 4];
    out += digits[data[i] & 15];
  }
}

}  // namespace fsg::pg
