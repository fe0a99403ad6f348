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
  editor.set_completions(session.completion_words());
  StatementReader reader;
  while (true) {
    std::string line;
    const LineEditor::Status status = editor.read(reader.pending() ? "...> " : "fsg> ", line);
    if (status == LineEditor::Status::Interrupted) {
      reader.reset();
      continue;
    }
    if (status == LineEditor::Status::End) break;
    editor.remember(line);
    for (const ReplItem& item : reader.feed(line)) {
      const ReplSession::Next next = session.handle(item);
      if (next == ReplSession::Next::Quit) return kExitOk;
      if (item.kind == ReplItem::Kind::Meta) editor.set_completions(session.completion_words());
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
