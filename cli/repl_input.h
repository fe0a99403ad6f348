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

#include <string>
#include <vector>

namespace fsg::cli {

struct ReplItem {
  enum class Kind { Statement, Meta } kind{Kind::Statement};
  std::string text;  // a statement without its ';', or a meta command line (trimmed)
  int line{0};       // the input line it started on (1-based)
};

class StatementReader {
 public:
  // The items completed by this line (there may be none, or several).
  std::vector<ReplItem> feed(const std::string& line);
  // The statement the input ended in the middle of (end of input completes it).
  std::vector<ReplItem> finish();
  // Drops a pending, unfinished statement (Ctrl-C).
  void reset() { pending_.clear(); }
  bool pending() const { return !pending_.empty(); }
  int line() const { return line_; }

 private:
  std::string pending_;
  int start_line_{0};
  int line_{0};
};

// Does this statement text continue on the next line?
bool statement_continues(const std::string& text);

}  // namespace fsg::cli
