// The terminal side of `fsg repl`: libedit line editing with Tab completion, a
// history file kept across sessions, and Ctrl-C.
//
// Ctrl-C: the SIGINT handler only sets a flag, writes one byte to a self-pipe
// and asks the connection to stop its statement (an atomic store). It calls
// nothing of libedit. libedit reads keys through our getc function, which
// waits on the terminal and the self-pipe together and answers EOF once the
// flag is set, so readline() returns whatever libedit was doing when the key
// came (a bare EINTR is lost between two read()s, and libedit retries one),
// and the next readline() starts from a fresh, empty line.
#pragma once

#include "fsg/query.h"

#include <functional>
#include <string>
#include <vector>

namespace fsg::cli {

// $FSG_HISTORY when set (empty: no history file), else ~/.fsg_history ("" without $HOME).
std::string history_file_path();

class LineEditor {
 public:
  // Loads the history file (when there is one) and installs the SIGINT handler;
  // Ctrl-C during a statement calls conn->interrupt().
  LineEditor(std::string history_path, ql::Connection* conn);
  ~LineEditor();  // restores the previous SIGINT handling
  LineEditor(const LineEditor&) = delete;
  LineEditor& operator=(const LineEditor&) = delete;

  enum class Status { Line, Interrupted, End };
  Status read(const std::string& prompt, std::string& line);
  // Adds an entry (a whole statement: history_entry()) to the history and saves the history file.
  void remember(const std::string& entry);
  // Tab: the completer gets the text before the word being completed and
  // returns the words that may come there; `files` asks for file names instead.
  struct Completions {
    std::vector<std::string> words;
    bool files{false};
  };
  void set_completer(std::function<Completions(const std::string& before)> completer);
  // Ctrl-C came since the last read() (a running `.read` checks this).
  static bool interrupted();

 private:
  std::string history_path_;
  bool warned_{false};
};

}  // namespace fsg::cli
