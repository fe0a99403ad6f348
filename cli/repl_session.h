// The REPL's state and its meta commands, independent of the terminal: the
// same object runs a terminal session, a script on stdin and `.read FILE`.
// Results go to the current output (standard output, `.output FILE`, or the
// `.once FILE` of the next statement); errors go to standard error.
#pragma once

#include "cli/repl_completion.h"
#include "cli/repl_input.h"
#include "fsg/query.h"
#include "query/text_table.h"
#include "storage/store.h"

#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fsg::cli {

class ReplSession {
 public:
  // interactive: a person at a terminal (confirmations are printed, errors
  // carry no line numbers, `.bail` does not end the session).
  ReplSession(std::string db_path, ql::Connection conn, bool interactive);

  // Stop: `.bail on` and an error; Interrupted: Ctrl-C stopped a `.read`.
  enum class Next { Continue, Quit, Stop, Interrupted };
  // One item from a StatementReader, `source` naming its input for messages
  // ("" for standard input or the terminal).
  Next handle(const ReplItem& item, const std::string& source = "");
  // Feeds a whole input (a script, a `.read` file) line by line.
  Next run_lines(std::istream& in, const std::string& source);

  // The terminal's Ctrl-C flag: a `.read` checks it before each item and
  // stops, saying where ("interrupted at line N of FILE").
  void set_interrupt_check(std::function<bool()> interrupted) { interrupted_ = std::move(interrupted); }
  // Statements and meta commands that failed so far (script mode exits 1 when any did).
  std::size_t errors() const { return errors_; }
  ql::Connection& connection() { return conn_; }
  // Tab: what may come after `before` (cli/repl_completion.h), from the
  // current scene's labels and node refs, the scenes and the meta commands.
  Completion completions(const std::string& before);
  // After a meta command (.use): the vocabulary is read again on the next Tab.
  void refresh_completions() { vocabulary_.reset(); }

 private:
  Next meta(const std::string& line);
  void run(const std::string& statement);
  void error(const std::string& message, const std::string& source, const ReplItem& item);
  void confirm(const std::string& message);
  std::ostream& out();
  std::string scene_for_introspection(const std::string& arg);
  const Store& store();
  // .output/.once FILE; throws CommandError (an input, or the OS cause).
  void set_output(const std::string& path, bool once);

  std::string db_path_;
  ql::Connection conn_;
  bool interactive_;
  ql::OutputMode mode_{ql::OutputMode::Table};
  bool headers_{true};
  bool timer_{false};
  bool bail_{false};
  double min_p_{0.5};  // .min-p: QueryOptions::min_p of every statement
  std::size_t errors_{0};
  int read_depth_{0};
  std::vector<std::string> reading_;  // the .read files being run, outermost first
  std::unique_ptr<std::ofstream> output_;  // .output FILE
  std::string output_path_;
  std::unique_ptr<std::ofstream> once_;  // .once FILE: the next statement only
  std::string once_path_;
  std::optional<Store> store_;  // opened on first introspection
  std::function<bool()> interrupted_;
  std::optional<CompletionVocabulary> vocabulary_;
  bool interrupt_reported_{false};  // by the innermost .read; reset for the next top-level item
};

}  // namespace fsg::cli
