// `fsg repl DB`: the query shell. On a terminal: line editing, history kept in
// a file, Tab completion, Ctrl-C (line_editor.h). With stdin not a terminal it
// runs the input as a script, like sqlite3: errors on stderr with their line,
// exit code 1 when any statement failed (`.bail on` stops at the first).
#include "cli/command.h"
#include "cli/common.h"
#include "cli/line_editor.h"
#include "cli/repl_session.h"
#include "engine/labels/label_similarity.h"

#include <unistd.h>

#include <iostream>

namespace fsg::cli {
namespace {

int run_terminal(ReplSession& session, const std::string& db_path) {
  std::cout << "fsg repl on " << db_path << " (.help for help, .quit to leave)\n";
  const LabelSimilarity& labels = LabelSimilarity::shared();  // warns now, not at the first query
  if (!labels.has_wordnet()) std::cout << "note: labels match with " << labels.name() << ", not WordNet\n";
  LineEditor editor(history_file_path(), &session.connection());
  StatementReader reader;
  // Tab completes what may come at the cursor, reading the statement typed so far.
  editor.set_completer([&](const std::string& before) {
    const std::string statement = reader.pending() ? reader.pending_text() + "\n" + before : before;
    const Completion c = session.completions(statement);
    return LineEditor::Completions{c.words, c.files};
  });
  session.set_interrupt_check(&LineEditor::interrupted);
  std::vector<std::string> typed;  // the lines of the statement being typed: one history entry
  while (true) {
    std::string input;
    const LineEditor::Status status = editor.read(reader.pending() ? "...> " : "fsg> ", input);
    if (status == LineEditor::Status::Interrupted) {
      reader.reset();
      typed.clear();
      continue;
    }
    if (status == LineEditor::Status::End) break;
    // A recalled entry may hold a line break (inside a quote): its lines, in turn.
    std::vector<std::string> lines;
    for (std::size_t from = 0;;) {
      const std::size_t nl = input.find('\n', from);
      lines.push_back(input.substr(from, nl == std::string::npos ? std::string::npos : nl - from));
      if (nl == std::string::npos) break;
      from = nl + 1;
    }
    for (const std::string& line : lines) {
      typed.push_back(line);
      const std::vector<ReplItem> items = reader.feed(line);
      if (!reader.pending()) {
        editor.remember(history_entry(typed));
        typed.clear();
      }
      for (const ReplItem& item : items) {
        const ReplSession::Next next = session.handle(item);
        if (next == ReplSession::Next::Quit) return kExitOk;
        if (item.kind == ReplItem::Kind::Meta) session.refresh_completions();
      }
    }
  }
  std::cout << "\n";
  return kExitOk;
}

}  // namespace

Command repl_command() {
  CommandSpec spec{"repl", "DB",
                   "Interactive query shell (history in ~/.fsg_history, Tab completion, .help).\n"
                   "With stdin not a terminal, runs it as a script: errors go to stderr with their\n"
                   "line number and the exit code is 1 when any statement failed.",
                   {}, 1, 1};
  return {spec, [](const Args& a) {
            const std::string& path = a.positional(0);
            require_database_file(path);
            const ql::Database db = ql::Database::open(path);
            if (!db.ok()) throw CommandError(db.error());
            const bool tty = isatty(STDIN_FILENO) != 0;
            ReplSession session(path, db.connect(), tty);
            if (tty) return run_terminal(session, path);
            const ReplSession::Next next = session.run_lines(std::cin, "");
            return next == ReplSession::Next::Stop || session.errors() > 0 ? kExitFailure : kExitOk;
          }};
}

}  // namespace fsg::cli
