#include "query/errors.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace fsg::ql {

QueryError::QueryError(Kind kind, std::string message, ast::Span span, const std::string& query, std::string hint)
    : std::runtime_error(caret_message(message, span, query, hint)),
      kind_(kind),
      message_(std::move(message)),
      hint_(std::move(hint)),
      span_(span),
      has_position_(true) {}

QueryError::QueryError(Kind kind, std::string message)
    : std::runtime_error(message), kind_(kind), message_(std::move(message)) {}

std::size_t utf8_length(std::string_view s) {
  std::size_t n = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++n;
  return n;
}

std::string caret_message(const std::string& message, const ast::Span& span, const std::string& query,
                          const std::string& hint) {
  std::ostringstream out;
  out << "line " << span.line << ", column " << span.column << ": " << message;
  if (!hint.empty()) out << " (" << hint << ")";
  // The offending line, then spaces (one per code point, tabs kept) and carets.
  std::istringstream lines(query);
  std::string line;
  for (int i = 0; i < span.line && std::getline(lines, line);) {
    if (++i == span.line) break;
    line.clear();
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  out << "\n  " << line << "\n  ";
  int col = 1;
  for (std::size_t i = 0; i < line.size() && col < span.column; ++i) {
    const unsigned char c = static_cast<unsigned char>(line[i]);
    if ((c & 0xC0) == 0x80) continue;
    out << (c == '\t' ? '\t' : ' ');
    ++col;
  }
  for (; col < span.column; ++col) out << ' ';
  out << std::string(static_cast<std::size_t>(std::max(1, span.length)), '^');
  return out.str();
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                                       std::tolower(static_cast<unsigned char>(b[j - 1]))
                                   ? 0
                                   : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::vector<std::string> closest_words(std::string_view word, const std::vector<std::string>& candidates,
                                       std::size_t max) {
  if (word.size() > 64 || max == 0) return {};  // long garbage: no hint, and bounded work
  const std::size_t limit = word.size() <= 3 ? 1 : (word.size() <= 6 ? 2 : 3);
  auto len_diff = [&](const std::string& x) { return x.size() > word.size() ? x.size() - word.size() : word.size() - x.size(); };
  struct Near {
    std::size_t d, len;
    const std::string* word;
  };
  std::vector<Near> near;
  for (const std::string& c : candidates) {
    if (c.size() > 128) continue;
    const std::size_t d = edit_distance(word, c);
    if (d > limit || d >= std::max(word.size(), c.size())) continue;
    near.push_back({d, len_diff(c), &c});
  }
  // Ties go to the candidate of the closest length ("tpo" -> "top", not "to").
  std::stable_sort(near.begin(), near.end(), [](const Near& a, const Near& b) {
    return a.d != b.d ? a.d < b.d : a.len < b.len;
  });
  std::vector<std::string> out;
  for (const Near& n : near) {
    if (out.size() == max) break;
    if (std::find(out.begin(), out.end(), *n.word) == out.end()) out.push_back(*n.word);
  }
  return out;
}

std::string closest_word(std::string_view word, const std::vector<std::string>& candidates) {
  const std::vector<std::string> near = closest_words(word, candidates, 1);
  return near.empty() ? "" : near.front();
}

}  // namespace fsg::ql
