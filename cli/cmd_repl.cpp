// `fsg repl DB`: an interactive query shell (libedit: line editing, history,
// tab completion of keywords, labels and node ids). With a non-tty stdin it
// runs the input line by line, so `fsg repl DB < queries.txt` works in scripts.
#include "cli/command.h"
#include "fsg/query.h"
#include "query/format.h"

#include <editline/readline.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace fsg::cli {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;

// Ctrl-C: drop the line being typed (and any continued statement), keep the session.
void on_sigint(int) {
  g_interrupted = 1;
  const char nl = '\n';
  if (write(STDOUT_FILENO, &nl, 1) < 0) return;
  rl_on_new_line();
  rl_replace_line("", 0);
  rl_redisplay();
}

// Completion candidates for the current session.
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

// Does the statement continue on the next line? (open brackets or quotes, a
// trailing backslash, or a trailing arrow / and / or / not / of)
bool continues(const std::string& text) {
  int depth = 0;
  char quote = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      if (c == '\\') ++i;
      else if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') quote = c;
    if (c == '(' || c == '[' || c == '{') ++depth;
    if (c == ')' || c == ']' || c == '}') --depth;
  }
  if (quote || depth > 0) return true;
  std::size_t end = text.find_last_not_of(" \t\r");
  if (end == std::string::npos) return false;
  const std::string t = text.substr(0, end + 1);
  if (t.back() == '\\') return true;
  for (const char* tail : {"<-", "->", "\xE2\x86\x90", "\xE2\x86\x92", " and", " or", " not", " of"})
    if (t.size() >= std::strlen(tail) && t.compare(t.size() - std::strlen(tail), std::string::npos, tail) == 0)
      return true;
  return false;
}

struct Session {
  ql::Connection conn;
  bool json{false};
  bool timer{false};

  void refresh_words() {
    g_words = ql::language_keywords();
    for (const char* m : {".help", ".scenes", ".use", ".mode", ".timer", ".quit", ".exit", ".labels"})
      g_words.push_back(m);
    const std::vector<std::string> scenes = conn.scenes();
    g_words.insert(g_words.end(), scenes.begin(), scenes.end());
    std::string scene = conn.current_scene();
    if (scene.empty() && scenes.size() == 1) scene = scenes.front();
    if (scene.empty()) return;
    for (std::string l : conn.labels(scene)) {
      if (l.find(' ') != std::string::npos) l = "\"" + l + "\"";
      g_words.push_back(l);
    }
    const std::vector<std::string> refs = conn.node_refs(scene);
    g_words.insert(g_words.end(), refs.begin(), refs.end());
  }

  // Returns false to end the session.
  bool meta(const std::string& line) {
    std::string cmd = line, arg;
    const std::size_t sp = line.find_first_of(" \t");
    if (sp != std::string::npos) {
      cmd = line.substr(0, sp);
      arg = line.substr(line.find_first_not_of(" \t", sp) == std::string::npos ? line.size()
                                                                               : line.find_first_not_of(" \t", sp));
      while (!arg.empty() && std::isspace(static_cast<unsigned char>(arg.back()))) arg.pop_back();
    }
    if (cmd == ".quit" || cmd == ".exit") return false;
    if (cmd == ".help") {
      std::cout << "statements: find Q | count Q | explain Q | show NODE | path NODE   [in scene \"S\"]\n"
                   "  e.g. handle <- drawer[2] <- cabinet near kettle     (docs/query-language.md)\n"
                   "meta: .scenes  .use SCENE  .labels  .mode table|json  .timer on|off  .help  .quit\n"
                   "a statement continues on the next line after an arrow, and/or/not, an open bracket or '\\'.\n";
    } else if (cmd == ".scenes") {
      for (const std::string& s : conn.scenes()) std::cout << (s == conn.current_scene() ? "* " : "  ") << s << "\n";
    } else if (cmd == ".use") {
      if (arg.size() >= 2 && arg.front() == '"' && arg.back() == '"') arg = arg.substr(1, arg.size() - 2);
      if (conn.use_scene(arg)) {
        std::cout << "using scene '" << conn.current_scene() << "'\n";
        refresh_words();
      } else {
        std::cout << "error: no scene '" << arg << "' (see .scenes)\n";
      }
    } else if (cmd == ".labels") {
      std::string scene = conn.current_scene();
      if (scene.empty() && conn.scenes().size() == 1) scene = conn.scenes().front();
      for (const std::string& l : conn.labels(scene)) std::cout << l << "\n";
    } else if (cmd == ".mode") {
      if (arg == "json" || arg == "table") {
        json = arg == "json";
        std::cout << "mode " << arg << "\n";
      } else {
        std::cout << "error: .mode table|json\n";
      }
    } else if (cmd == ".timer") {
      if (arg == "on" || arg == "off") {
        timer = arg == "on";
        std::cout << "timer " << arg << "\n";
      } else {
        std::cout << "error: .timer on|off\n";
      }
    } else {
      std::cout << "error: unknown command '" << cmd << "' (try .help)\n";
    }
    return true;
  }

  void run(const std::string& statement) {
    const auto t0 = std::chrono::steady_clock::now();
    const ql::Result r = conn.execute(statement);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::cout << (json ? ql::format_json(r) : ql::format_table(r));
    if (timer) std::cout << "time: " << ms << " ms\n";
    std::cout.flush();
  }
};

std::string strip_continuation(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  if (!s.empty() && s.back() == '\\') s.pop_back();
  return s;
}

bool blank(const std::string& s) { return s.find_first_not_of(" \t\r") == std::string::npos; }

}  // namespace

Command repl_command() {
  CommandSpec spec{"repl", "DB",
                   "Interactive query shell (history, tab completion, .help). With stdin not a terminal,\n"
                   "runs the statements read from it, one per line (continued lines join).",
                   {}, 1, 1};
  return {spec, [](const Args& a) {
            const ql::Database db = ql::Database::open(a.positional(0));
            if (!db.ok()) {
              std::cerr << "fsg repl: " << db.error() << "\n";
              return kExitFailure;
            }
            Session session{db.connect()};
            const bool tty = isatty(STDIN_FILENO) != 0;
            std::string pending;
            auto feed = [&](const std::string& line) -> bool {
              if (pending.empty() && blank(line)) return true;
              if (pending.empty() && line.find_first_not_of(" \t") != std::string::npos &&
                  line[line.find_first_not_of(" \t")] == '.')
                return session.meta(line.substr(line.find_first_not_of(" \t")));
              if (pending.empty() && line.compare(line.find_first_not_of(" \t"), 2, "--") == 0) return true;  // comment
              pending += (pending.empty() ? "" : "\n") + strip_continuation(line);
              if (continues(line)) return true;
              session.run(pending);
              pending.clear();
              return true;
            };
            if (!tty) {
              std::string line;
              while (std::getline(std::cin, line))
                if (!feed(line)) return kExitOk;
              if (!pending.empty()) session.run(pending);
              return kExitOk;
            }
            std::cout << "fsg repl on " << db.path() << " (.help for help, .quit to leave)\n";
            session.refresh_words();
            rl_attempted_completion_function = complete;
            rl_basic_word_break_characters = " \t\n<>-[](){},;=";
            using_history();
            std::signal(SIGINT, on_sigint);
            while (true) {
              g_interrupted = 0;
              char* raw = readline(pending.empty() ? "fsg> " : "...> ");
              if (g_interrupted) {
                pending.clear();
                if (raw) std::free(raw);
                continue;
              }
              if (!raw) break;  // Ctrl-D
              const std::string line = raw;
              std::free(raw);
              if (!blank(line)) add_history(line.c_str());
              if (!feed(line)) break;
            }
            std::signal(SIGINT, SIG_DFL);
            return kExitOk;
          }};
}

}  // namespace fsg::cli
