#include "cli/line_editor.h"

#include <editline/readline.h>
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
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

int g_wake[2] = {-1, -1};  // self-pipe: the handler writes, read_key() wakes up

// Async-signal-safe: a flag, one write() and an atomic store in Connection::interrupt().
void on_sigint(int) {
  const int saved = errno;
  g_interrupted = 1;
  if (g_wake[1] >= 0) {
    const char byte = 1;
    [[maybe_unused]] const ssize_t n = write(g_wake[1], &byte, 1);
  }
  if (ql::Connection* c = g_connection.load()) c->interrupt();
  errno = saved;
}

void install_handler() {
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // a running statement's output is not cut by EINTR
  sigaction(SIGINT, &sa, nullptr);
}

// libedit reads every key through this. Ctrl-C must end readline() whatever
// libedit is doing when it comes (between two read()s a bare EINTR would be
// lost, and libedit retries a read() that EINTR ended): so wait on the
// terminal and the self-pipe together, and answer EOF once the flag is set.
int read_key(FILE* in) {
  const int fd = fileno(in);
  while (!g_interrupted) {
    struct pollfd p[2] = {{fd, POLLIN, 0}, {g_wake[0], POLLIN, 0}};
    if (poll(p, 2, -1) < 0) {
      if (errno == EINTR) continue;
      return EOF;
    }
    if (p[1].revents) {
      char drain[64];
      while (read(g_wake[0], drain, sizeof drain) > 0) {
      }
      continue;
    }
    unsigned char c = 0;
    const ssize_t n = read(fd, &c, 1);
    if (n == 1) return c;
    if (n < 0 && errno == EINTR) continue;
    return EOF;
  }
  return EOF;
}

std::vector<std::string> g_words;
std::function<LineEditor::Completions(const std::string&)> g_completer;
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
char** complete(const char* text, int start, int) {
  LineEditor::Completions c;
  if (g_completer) c = g_completer(std::string(rl_line_buffer, static_cast<std::size_t>(std::max(0, start))));
  if (c.files) {
    rl_attempted_completion_over = 0;  // libedit's file name completion
    return nullptr;
  }
  rl_attempted_completion_over = 1;
  g_words = std::move(c.words);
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
  if (g_wake[0] < 0 && pipe2(g_wake, O_CLOEXEC | O_NONBLOCK) != 0) g_wake[0] = g_wake[1] = -1;
  rl_getc_function = read_key;  // before using_history(), which initialises libedit
  rl_attempted_completion_function = complete;
  rl_basic_word_break_characters = const_cast<char*>(" \t\n<>-[](){},;=");
  using_history();
  stifle_history(kHistoryLines);
  std::error_code ec;
  if (!history_path_.empty() && std::filesystem::exists(history_path_, ec)) read_history(history_path_.c_str());
  g_connection.store(conn);
  sigaction(SIGINT, nullptr, &g_previous);
  install_handler();
}

LineEditor::~LineEditor() {
  sigaction(SIGINT, &g_previous, nullptr);
  g_completer = nullptr;
  g_connection.store(nullptr);
}

LineEditor::Status LineEditor::read(const std::string& prompt, std::string& line) {
  g_interrupted = 0;
  std::cout.flush();  // libedit writes the prompt through stdio, after what std::cout holds
  char* raw = readline(prompt.c_str());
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

void LineEditor::remember(const std::string& entry) {
  if (entry.find_first_not_of(" \t\n") == std::string::npos) return;
  add_history(entry.c_str());
  if (history_path_.empty()) return;
  // Saved after every line, so a session that is killed keeps its history.
  if (write_history(history_path_.c_str()) != 0 && !warned_) {
    warned_ = true;
    std::cerr << "warning: cannot save the history in '" << history_path_ << "' (set FSG_HISTORY to another file)\n";
  }
}

void LineEditor::set_completer(std::function<Completions(const std::string&)> completer) {
  g_completer = std::move(completer);
}

bool LineEditor::interrupted() { return g_interrupted != 0; }

}  // namespace fsg::cli
