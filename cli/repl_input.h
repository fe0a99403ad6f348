// How the REPL cuts its input into statements and meta commands, the same for
// a terminal, a script on stdin and `.read FILE`:
// - a line whose first non-blank character is '.' is one meta command (when no
//   statement is pending);
// - a line starting with "--" is a comment;
// - `;` outside quotes and brackets ends a statement, so one line may hold several;
// - a statement continues on the next line while a bracket or quote is open, or
//   after a trailing arrow, and / or / not / of, or '\'; otherwise the end of
//   the line ends it.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace fsg::cli {

struct ReplItem {
  enum class Kind { Statement, Meta } kind{Kind::Statement};
  std::string text;  // a statement without its ';', or a meta command line (trimmed)
  int line{0};       // the input line it started on (1-based)
  // A statement's place in its input: the column (1-based, in code points)
  // where each of its text's lines starts, line k of the text being input line
  // `line + k` (continuation lines lose their indentation, and a statement
  // after a ';' starts mid-line), so an error at line L, column C of the
  // statement is at input line `line + L - 1`, column `columns[L-1] + C - 1`.
  std::vector<int> columns;
};

// An error message of the query library, "line L, column C: ...", placed in
// the input: {input line, input column, the rest of the message}; nothing
// when the message has no position or it lies outside the statement.
struct InputPosition {
  int line{0};
  int column{0};
  std::string message;  // what followed "line L, column C: "
};
std::optional<InputPosition> position_in_input(const ReplItem& statement, const std::string& error);

class StatementReader {
 public:
  // The items completed by this line (there may be none, or several).
  std::vector<ReplItem> feed(const std::string& line);
  // The statement the input ended in the middle of (end of input completes it).
  std::vector<ReplItem> finish();
  // Drops a pending, unfinished statement (Ctrl-C).
  void reset() {
    pending_.clear();
    columns_.clear();
  }
  bool pending() const { return !pending_.empty(); }
  // The unfinished statement so far (its lines trimmed, joined by '\n').
  const std::string& pending_text() const { return pending_; }
  int line() const { return line_; }

 private:
  // The trimmed statement in pending_[from, end) with its input position.
  ReplItem statement(std::size_t from, std::size_t end) const;
  // The input column of pending_[at].
  int column_of(std::size_t at) const;

  std::string pending_;
  std::vector<int> columns_;  // the input column where each line of pending_ starts
  int start_line_{0};
  int line_{0};
};

// Does this statement text continue on the next line?
bool statement_continues(const std::string& text);

// The history entry of the lines typed for one statement (or several on one
// line): one line, the lines joined by a space (a trailing '\' dropped), so
// recalling it brings the whole statement back and Enter runs it as typed.
// A line break inside an open quote stays a line break.
std::string history_entry(const std::vector<std::string>& lines);

}  // namespace fsg::cli
