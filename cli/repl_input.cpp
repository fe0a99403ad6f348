#include "cli/repl_input.h"

#include <cctype>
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

std::vector<ReplItem> StatementReader::feed(const std::string& raw) {
  ++line_;
  std::vector<ReplItem> out;
  const std::string line = trimmed(raw);
  if (pending_.empty()) {
    if (line.empty() || line.rfind("--", 0) == 0) return out;  // blank or a comment
    if (line.front() == '.') return {{ReplItem::Kind::Meta, line, line_}};
    start_line_ = line_;
  }
  std::string text = line;
  const bool backslash = !text.empty() && text.back() == '\\';  // explicit continuation
  if (backslash) text.pop_back();
  pending_ += (pending_.empty() ? "" : "\n") + text;
  // Every `;` ends a statement; the text after the last one is still open.
  std::size_t from = 0;
  for (std::size_t end : scan(pending_).terminators) {
    const std::string st = trimmed(pending_.substr(from, end - from));
    if (!st.empty()) out.push_back({ReplItem::Kind::Statement, st, start_line_});
    from = end + 1;
    start_line_ = line_;
  }
  pending_ = blank(pending_.substr(from)) ? "" : pending_.substr(from);
  if (!pending_.empty() && !backslash && !statement_continues(pending_)) {
    out.push_back({ReplItem::Kind::Statement, trimmed(pending_), start_line_});
    pending_.clear();
  }
  return out;
}

std::vector<ReplItem> StatementReader::finish() {
  std::vector<ReplItem> out;
  if (!blank(pending_)) out.push_back({ReplItem::Kind::Statement, trimmed(pending_), start_line_});
  pending_.clear();
  return out;
}

}  // namespace fsg::cli
