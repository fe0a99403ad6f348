#include "cli/line_editor.h"

#include <editline/readline.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace fsg::cli {
namespace {

constexpr int kHistoryLines = 2000;

volatile std::sig_atomic_t g_interrupted = 0;
std::atomic<ql::Connection*> g_connection{nullptr};
static_assert(std::atomic<ql::Connection*>::is_always_lock_free, "read from a signal handler");
struct sigaction g_previous {};

// Async-signal-safe: a flag and an atomic store in Connection::interrupt().
void on_sigint(int) {
  g_interrupted = 1;
  if (ql::Connection* c = g_connection.load()) c->interrupt();
}

// While reading a line: no SA_RESTART, so libedit's read() returns EINTR.
// While a statement runs: SA_RESTART, so its output is not cut by EINTR.
void install_handler(bool restart) {
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = restart ? SA_RESTART : 0;
  sigaction(SIGINT, &sa, nullptr);
}

std::vector<std::string> g_words;
char* complete_word(const char* text, int state) {
  static std::size_t next = 0;
  static std::size_t len = 0;
  if (state == 0) next = 0, len = std::strlen(text);
  while (next < g_words.size()) {
    const std::string& w = g_words[next++];
    if (w.compare(0, len, text) == 0) return strdup(w.c_str());
  }
  return nullptr;
}
char** complete(const char* text, int, int) {
  rl_attempted_completion_over = 1;
  return rl_completion_matches(text, complete_word);
}

}  // namespace

std::string history_file_path() {
  if (const char* h = std::getenv("FSG_HISTORY")) return h;
  const char* home = std::getenv("HOME");
  return home && *home ? std::string(home) + "/.fsg_history" : "";
}

LineEditor::LineEditor(std::string history_path, ql::Connection* conn) : history_path_(std::move(history_path)) {
  rl_catch_signals = 0;  // libedit installs no signal handlers of its own
  rl_attempted_completion_function = complete;
  rl_basic_word_break_characters = const_cast<char*>(" \t\n<>-[](){},;=");
  using_history();
  stifle_history(kHistoryLines);
  std::error_code ec;
  if (!history_path_.empty() && std::filesystem::exists(history_path_, ec)) read_history(history_path_.c_str());
  g_connection.store(conn);
  sigaction(SIGINT, nullptr, &g_previous);
  install_handler(true);
}

LineEditor::~LineEditor() {
  sigaction(SIGINT, &g_previous, nullptr);
  g_connection.store(nullptr);
}

LineEditor::Status LineEditor::read(const std::string& prompt, std::string& line) {
  g_interrupted = 0;
  std::cout.flush();  // libedit writes the prompt through stdio, after what std::cout holds
  install_handler(false);
  char* raw = readline(prompt.c_str());
  install_handler(true);
  if (g_interrupted) {
    std::free(raw);
    g_interrupted = 0;
    std::cout << "\n";  // the terminal echoed ^C on the prompt's line
    return Status::Interrupted;
  }
  if (!raw) return Status::End;
  line = raw;
  std::free(raw);
  return Status::Line;
}

void LineEditor::remember(const std::string& line) {
  if (line.find_first_not_of(" \t") == std::string::npos) return;
  add_history(line.c_str());
  if (history_path_.empty()) return;
  // Saved after every line, so a session that is killed keeps its history.
  if (write_history(history_path_.c_str()) != 0 && !warned_) {
    warned_ = true;
    std::cerr << "warning: cannot save the history in '" << history_path_ << "' (set FSG_HISTORY to another file)\n";
  }
}

void LineEditor::set_completions(std::vector<std::string> words) { g_words = std::move(words); }

}  // namespace fsg::cli
