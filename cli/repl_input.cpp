#include "cli/repl_input.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>

namespace fsg::cli {
namespace {

bool blank(const std::string& s) { return s.find_first_not_of(" \t\r") == std::string::npos; }

std::string trimmed(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// One pass over statement text: the `;` that end statements (outside quotes
// and brackets), and whether a quote or bracket is still open at the end.
struct Scan {
  std::vector<std::size_t> terminators;
  bool open{false};
  bool in_quote{false};
};
Scan scan(const std::string& text) {
  Scan out;
  int depth = 0;
  char quote = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      if (c == '\\') ++i;
      else if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') quote = c;
    else if (c == '(' || c == '[' || c == '{') ++depth;
    else if (c == ')' || c == ']' || c == '}') --depth;
    else if (c == ';' && depth <= 0) out.terminators.push_back(i);
  }
  out.open = quote || depth > 0;
  out.in_quote = quote != 0;
  return out;
}

}  // namespace

bool statement_continues(const std::string& text) {
  if (scan(text).open) return true;
  const std::string t = trimmed(text);
  if (t.empty()) return false;
  if (t.back() == '\\') return true;
  for (const char* tail : {"<-", "->", "\xE2\x86\x90", "\xE2\x86\x92", " and", " or", " not", " of"}) {
    const std::size_t n = std::strlen(tail);
    if (t.size() >= n && t.compare(t.size() - n, n, tail) == 0) return true;
  }
  return false;
}

int StatementReader::column_of(std::size_t at) const {
  std::size_t line_start = 0;
  std::size_t k = 0;
  for (std::size_t i = 0; i < at; ++i)
    if (pending_[i] == '\n') line_start = i + 1, ++k;
  int col = columns_.at(k);
  for (std::size_t i = line_start; i < at; ++i)
    if ((static_cast<unsigned char>(pending_[i]) & 0xC0) != 0x80) ++col;  // code points, as query errors count
  return col;
}

ReplItem StatementReader::statement(std::size_t from, std::size_t end) const {
  ReplItem item{ReplItem::Kind::Statement, trimmed(pending_.substr(from, end - from)), start_line_, {}};
  const std::size_t first = pending_.find_first_not_of(" \t\r", from);
  if (item.text.empty() || first == std::string::npos) return item;
  const std::size_t k = static_cast<std::size_t>(std::count(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(first), '\n'));
  item.line = start_line_ + static_cast<int>(k);
  item.columns.push_back(column_of(first));
  const std::size_t more = static_cast<std::size_t>(std::count(item.text.begin(), item.text.end(), '\n'));
  for (std::size_t i = 1; i <= more && k + i < columns_.size(); ++i) item.columns.push_back(columns_[k + i]);
  return item;
}

std::vector<ReplItem> StatementReader::feed(const std::string& raw) {
  ++line_;
  std::vector<ReplItem> out;
  const std::string line = trimmed(raw);
  if (pending_.empty()) {
    if (line.empty() || line.rfind("--", 0) == 0) return out;  // blank or a comment
    if (line.front() == '.') return {{ReplItem::Kind::Meta, line, line_, {}}};
    start_line_ = line_;
    columns_.clear();
  }
  std::string text = line;
  const bool backslash = !text.empty() && text.back() == '\\';  // explicit continuation
  if (backslash) text.pop_back();
  const std::size_t indent = line.empty() ? 0 : raw.find_first_not_of(" \t\r");  // ASCII: bytes are columns
  pending_ += (pending_.empty() ? "" : "\n") + text;
  columns_.push_back(static_cast<int>(indent) + 1);
  // Every `;` ends a statement; the text after the last one is still open.
  // (They all lie on this last line: earlier ones ended statements when their line came.)
  std::size_t from = 0;
  for (std::size_t end : scan(pending_).terminators) {
    ReplItem st = statement(from, end);
    if (!st.text.empty()) out.push_back(std::move(st));
    from = end + 1;
  }
  if (from > 0) {
    const int column = column_of(from);
    pending_ = pending_.substr(from);
    columns_ = {column};
    start_line_ = line_;
  }
  if (blank(pending_)) pending_.clear(), columns_.clear();
  if (!pending_.empty() && !backslash && !statement_continues(pending_)) {
    out.push_back(statement(0, pending_.size()));
    pending_.clear();
    columns_.clear();
  }
  return out;
}

std::vector<ReplItem> StatementReader::finish() {
  std::vector<ReplItem> out;
  if (!blank(pending_)) out.push_back(statement(0, pending_.size()));
  pending_.clear();
  columns_.clear();
  return out;
}

std::string history_entry(const std::vector<std::string>& lines) {
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string l = trimmed(lines[i]);
    const bool last = i + 1 == lines.size();
    if (!last && !l.empty() && l.back() == '\\') l.pop_back();
    if (i > 0) out += scan(out).in_quote ? "\n" : out.empty() || out.back() == ' ' ? "" : " ";
    out += l;
  }
  return out;
}

std::optional<InputPosition> position_in_input(const ReplItem& st, const std::string& error) {
  int l = 0, c = 0, used = 0;
  if (std::sscanf(error.c_str(), "line %d, column %d: %n", &l, &c, &used) != 2 || used == 0) return std::nullopt;
  if (l < 1 || c < 1 || static_cast<std::size_t>(l) > st.columns.size()) return std::nullopt;
  return InputPosition{st.line + l - 1, st.columns[static_cast<std::size_t>(l - 1)] + c - 1, error.substr(static_cast<std::size_t>(used))};
}

}  // namespace fsg::cli
