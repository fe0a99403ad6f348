// Query errors: one message, the position (line, column), the query line with a
// caret under the offending token, and a hint where an obvious one exists.
#pragma once

#include "query/ast.h"

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fsg::ql {

class QueryError : public std::runtime_error {
 public:
  // Interrupted: the caller's stop flag; Limit: a QueryLimits ceiling was reached.
  enum class Kind { Lexical, Syntax, Semantic, Scene, Store, Interrupted, Limit };
  // `message` without position; what() is the full caret message.
  QueryError(Kind kind, std::string message, ast::Span span, const std::string& query, std::string hint = "");
  // An error with no position in the query (e.g. the database could not be read).
  QueryError(Kind kind, std::string message);

  Kind kind() const { return kind_; }
  const std::string& message() const { return message_; }
  const std::string& hint() const { return hint_; }
  const ast::Span& span() const { return span_; }
  bool has_position() const { return has_position_; }

 private:
  Kind kind_;
  std::string message_, hint_;
  ast::Span span_;
  bool has_position_{false};
};

// "line L, column C: MESSAGE (HINT)\n  QUERY LINE\n  ^^^^" for a span of `query`.
std::string caret_message(const std::string& message, const ast::Span& span, const std::string& query,
                          const std::string& hint);

// Edit distance (Damerau-style adjacent swaps count 1), for "did you mean" hints.
std::size_t edit_distance(std::string_view a, std::string_view b);
// The candidate closest to `word` (case-insensitive) within a distance that
// scales with its length; "" when none is close enough.
std::string closest_word(std::string_view word, const std::vector<std::string>& candidates);
// Up to `max` candidates within that distance, closest first (ties: the
// closest length, then the candidates' order); closest_word is the first.
std::vector<std::string> closest_words(std::string_view word, const std::vector<std::string>& candidates,
                                       std::size_t max);

// Number of code points in a UTF-8 string (columns count code points).
std::size_t utf8_length(std::string_view s);

}  // namespace fsg::ql
