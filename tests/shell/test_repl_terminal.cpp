// `fsg repl` on a real terminal (a pseudo-terminal from forkpty): Ctrl-C drops
// the input and the next statement runs, Ctrl-C stops a running statement,
// and the history survives a restart.
#include "tests/test_support.h"

#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <thread>

using fsg::test::run_fsg;
const auto q = fsg::test::quoted;  // 'text' for a shell command line
using fsg::test::TempDir;

#include <optional>

namespace {

// A program on the slave side of a pseudo-terminal; we type on the master side.
class Terminal {
 public:
  Terminal(const std::vector<std::string>& args, const std::vector<std::pair<std::string, std::optional<std::string>>>& env) {
    struct winsize ws {};
    ws.ws_row = 24, ws.ws_col = 100;
    pid_ = forkpty(&fd_, nullptr, nullptr, &ws);
    if (pid_ == 0) {
      for (const auto& [k, v] : env) v ? setenv(k.c_str(), v->c_str(), 1) : unsetenv(k.c_str());  // nullopt: unset
      std::vector<char*> argv;
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  ~Terminal() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (fd_ >= 0) close(fd_);
  }
  bool started() const { return pid_ > 0; }

  void type(const std::string& keys) {
    std::size_t done = 0;
    while (done < keys.size()) {
      const ssize_t n = write(fd_, keys.data() + done, keys.size() - done);
      if (n <= 0) return;
      done += static_cast<std::size_t>(n);
    }
  }

  // Waits until `text` appears in the output after what was already matched;
  // then the match moves past it.
  bool expect(const std::string& text, double seconds = 20) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (true) {
      const std::size_t at = out_.find(text, mark_);
      if (at != std::string::npos) {
        mark_ = at + text.size();
        return true;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
      if (left.count() <= 0 || !read_some(static_cast<int>(left.count()))) return false;
    }
  }
  // The output since the last match, after waiting `seconds` for more.
  std::string settle(double seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (true) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
      if (left.count() <= 0 || !read_some(static_cast<int>(left.count()))) break;
    }
    return out_.substr(mark_);
  }
  const std::string& transcript() const { return out_; }

  // The exit code, or -1 when the program does not end within `seconds`.
  int wait_exit(double seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      read_some(50);
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
    }
    return -1;
  }

 private:
  bool read_some(int timeout_ms) {
    struct pollfd p {fd_, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) <= 0) return false;
    char buf[4096];
    const ssize_t n = read(fd_, buf, sizeof buf);
    if (n <= 0) return false;
    out_.append(buf, static_cast<std::size_t>(n));
    return true;
  }

  pid_t pid_{-1};
  int fd_{-1};
  bool exited_{false};
  std::string out_;
  std::size_t mark_{0};
};

class ReplTerminal : public ::testing::Test {
 protected:
  void SetUp() override {
    db_ = fsg::test::import_kitchen(tmp_);
  }
  std::unique_ptr<Terminal> repl(const std::string& db, std::vector<std::pair<std::string, std::optional<std::string>>> env = {}) {
    env.push_back({"TERM", "xterm"});
    bool has_history = false;
    for (const auto& e : env) has_history |= e.first == "FSG_HISTORY";
    if (!has_history) env.push_back({"FSG_HISTORY", tmp_.path("history")});
    auto t = std::make_unique<Terminal>(std::vector<std::string>{FSG_BINARY, "repl", db}, env);
    EXPECT_TRUE(t->started());
    EXPECT_TRUE(t->expect("fsg> ")) << t->transcript();
    return t;
  }
  TempDir tmp_;
  std::string db_;
};

}  // namespace

TEST_F(ReplTerminal, CtrlCDropsTheInputAndTheNextStatementRuns) {
  auto t = repl(db_);
  t->type("count knob\r");
  ASSERT_TRUE(t->expect("\r\n6\r\n")) << t->transcript();  // 6 knobs: a door handle is no knob
  ASSERT_TRUE(t->expect("fsg> ")) << t->transcript();
  // Half a statement, then Ctrl-C: a fresh prompt, not the continuation prompt.
  t->type("handle <-");
  ASSERT_TRUE(t->expect("handle <-")) << t->transcript();
  t->type("\x03");
  ASSERT_TRUE(t->expect("fsg> ")) << t->transcript();
  // The next statement is what runs (the bug: libedit left in history search re-ran `count knob`).
  t->type("count lid\r");
  ASSERT_TRUE(t->expect("count lid")) << t->transcript();
  const std::string after = t->settle(1.5);
  EXPECT_NE(after.find("\r\n1\r\n"), std::string::npos) << t->transcript();
  EXPECT_EQ(after.find("8"), std::string::npos) << t->transcript();
  // A continued statement dropped by Ctrl-C, twice in a row; then .quit still quits.
  t->type("knob <-\r");
  ASSERT_TRUE(t->expect("...> ")) << t->transcript();
  t->type("\x03");
  ASSERT_TRUE(t->expect("fsg> ")) << t->transcript();
  t->type("\x03");
  ASSERT_TRUE(t->expect("fsg> ")) << t->transcript();
  t->type(".quit\r");
  EXPECT_EQ(t->wait_exit(10), 0) << t->transcript();
  EXPECT_EQ(t->transcript().find("fsg> fsg> "), std::string::npos) << t->transcript();
  EXPECT_EQ(t->transcript().find("bck:"), std::string::npos) << t->transcript();
}

TEST_F(ReplTerminal, CtrlCStopsARunningStatement) {
  // 12 000 boxes: `farthest from (box farthest from box)` tests 2.9e8 box pairs, seconds of work.
  std::string nodes;
  for (int i = 0; i < 12000; ++i) {
    const double x = i * 0.01;
    nodes += std::string(i ? "," : "") + "{\"id\":" + std::to_string(i + 1) +
             ",\"role\":\"object\",\"label\":\"box\",\"box_min\":[" + std::to_string(x) + ",0,0],\"box_max\":[" +
             std::to_string(x + 0.005) + ",0.005,0.005]}";
  }
  const std::string g = tmp_.path("boxes.json"), db = tmp_.path("boxes.fsg");
  fsg::test::write_text(g, R"({"format":"fsg-graph","version":1,"scenes":[{"name":"boxes","nodes":[)" + nodes + "]}]}");
  ASSERT_EQ(run_fsg("import " + q(db) + " " + q(g)).exit_code, 0);

  auto t = repl(db);
  t->type("count box\r");
  ASSERT_TRUE(t->expect("\r\n12000\r\n")) << t->transcript();  // the scene is loaded before the timing starts
  ASSERT_TRUE(t->expect("fsg> ")) << t->transcript();
  t->type("count box farthest from (box farthest from box)\r");
  ASSERT_TRUE(t->expect("from box)\r\n")) << t->transcript();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto sent = std::chrono::steady_clock::now();
  t->type("\x03");
  ASSERT_TRUE(t->expect("error: interrupted\r\n", 10)) << t->transcript();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  EXPECT_LT(seconds, 5.0) << "the statement took " << seconds << " s to stop";  // generous: a loaded CI machine
  EXPECT_EQ(t->transcript().find("too expensive"), std::string::npos) << t->transcript();
  ASSERT_TRUE(t->expect("fsg> ")) << t->transcript();
  // The session goes on.
  t->type("count box\r");
  ASSERT_TRUE(t->expect("\r\n12000\r\n")) << t->transcript();
  t->type(".quit\r");
  EXPECT_EQ(t->wait_exit(10), 0) << t->transcript();
}

TEST_F(ReplTerminal, HistorySurvivesARestart) {
  const std::string history = tmp_.path("history");
  {
    auto t = repl(db_, {{"FSG_HISTORY", history}});
    t->type("count lid\r");
    ASSERT_TRUE(t->expect("\r\n1\r\n")) << t->transcript();
    t->type(".quit\r");
    ASSERT_EQ(t->wait_exit(10), 0) << t->transcript();
  }
  EXPECT_NE(fsg::test::read_text(history).find("count"), std::string::npos) << fsg::test::read_text(history);
  auto t = repl(db_, {{"FSG_HISTORY", history}});
  t->type("\x1b[A\x1b[A");  // the up arrow, twice (past `.quit`), brings back the last session's statement
  ASSERT_TRUE(t->expect("count lid")) << t->transcript();
  t->type("\r");
  ASSERT_TRUE(t->expect("\r\n1\r\n")) << t->transcript();
  t->type(".quit\r");
  EXPECT_EQ(t->wait_exit(10), 0) << t->transcript();
}

TEST_F(ReplTerminal, HistoryDefaultsToTheHomeFolder) {
  const std::string home = tmp_.path("home");
  std::filesystem::create_directories(home);
  auto t = repl(db_, {{"HOME", home}, {"FSG_HISTORY", ""}});
  t->type("count cap\r");
  ASSERT_TRUE(t->expect("\r\n2\r\n")) << t->transcript();
  t->type(".quit\r");
  ASSERT_EQ(t->wait_exit(10), 0) << t->transcript();
  // FSG_HISTORY set but empty: no history file at all; unset: ~/.fsg_history.
  EXPECT_FALSE(std::filesystem::exists(home + "/.fsg_history"));
  auto u = repl(db_, {{"HOME", home}, {"FSG_HISTORY", std::nullopt}});
  u->type("count cap\r");
  ASSERT_TRUE(u->expect("\r\n2\r\n")) << u->transcript();
  u->type(".quit\r");
  ASSERT_EQ(u->wait_exit(10), 0) << u->transcript();
  EXPECT_NE(fsg::test::read_text(home + "/.fsg_history").find("count"), std::string::npos);
}

TEST_F(ReplTerminal, MissingWordNetIsSaidBeforeTheFirstStatement) {
  auto t = std::make_unique<Terminal>(std::vector<std::string>{FSG_BINARY, "repl", db_},
                                      std::vector<std::pair<std::string, std::optional<std::string>>>{
                                          {"TERM", "xterm"}, {"FSG_HISTORY", ""}, {"FSG_WORDNET_DIR", tmp_.path("nowhere")}});
  ASSERT_TRUE(t->expect("fsg: warning: WordNet not loaded (cannot read " + tmp_.path("nowhere") + "/index.noun)"))
      << t->transcript();
  ASSERT_TRUE(t->expect("note: labels match with lexical fallback")) << t->transcript();
  ASSERT_TRUE(t->expect("fsg> ")) << t->transcript();
  t->type(".quit\r");
  EXPECT_EQ(t->wait_exit(10), 0) << t->transcript();
}

// A statement typed over several lines is one history entry (issue 24), in the
// session and after a restart: recalled whole, Enter runs it.
TEST_F(ReplTerminal, AMultiLineStatementIsOneHistoryEntry) {
  const std::string history = tmp_.path("history");
  {
    auto t = repl(db_, {{"FSG_HISTORY", history}});
    t->type("count knob <-\r");
    ASSERT_TRUE(t->expect("...> ")) << t->transcript();
    t->type("  \"control panel\"\r");
    ASSERT_TRUE(t->expect("\r\n5\r\n")) << t->transcript();
    ASSERT_TRUE(t->expect("fsg> ")) << t->transcript();
    t->type("\x1b[A");  // the up arrow: the whole statement, on one line
    ASSERT_TRUE(t->expect("count knob <- \"control panel\"")) << t->transcript();
    t->type("\r");
    ASSERT_TRUE(t->expect("\r\n5\r\n")) << t->transcript();
    t->type(".quit\r");
    ASSERT_EQ(t->wait_exit(10), 0) << t->transcript();
  }
  // The file holds the statement (twice: typed, then recalled and run) and .quit: no "count knob <-" alone.
  const std::string saved = fsg::test::read_text(history);
  EXPECT_EQ(std::count(saved.begin(), saved.end(), '\n'), 4) << saved;  // libedit's header line and 3 entries
  EXPECT_EQ(saved.find("<-\n"), std::string::npos) << saved;
  auto t = repl(db_, {{"FSG_HISTORY", history}});
  t->type("\x1b[A\x1b[A");  // past .quit
  ASSERT_TRUE(t->expect("count knob <- \"control panel\"")) << t->transcript();
  t->type("\r");
  ASSERT_TRUE(t->expect("\r\n5\r\n")) << t->transcript();
  t->type(".quit\r");
  EXPECT_EQ(t->wait_exit(10), 0) << t->transcript();
}

// Tab offers what can come at the cursor (issue 24): after a term the arrows
// and predicates, after an arrow the scene's labels; not every word known.
TEST_F(ReplTerminal, TabCompletesWhatCanFollowTheCursor) {
  auto t = repl(db_);
  t->type("knob <- drawer \t\t");  // Tab twice: the list of possibilities
  ASSERT_TRUE(t->expect("farthest from")) << t->transcript();
  std::string listed = t->settle(1.0);
  listed = t->transcript().substr(t->transcript().find("knob <- drawer "));
  for (const char* word : {"<<-", "->", "near", "above", "left of", "not"})
    EXPECT_NE(listed.find(word), std::string::npos) << word << " missing in:\n" << listed;
  for (const char* word : {"oven-1-k0", "#16", ".help", "markdown", "kettle", "count"})
    EXPECT_EQ(listed.find(word), std::string::npos) << word << " offered in:\n" << listed;
  ASSERT_TRUE(t->expect("fsg> knob <- drawer ")) << t->transcript();  // the line, shown again below the list
  t->type("\x03");
  ASSERT_TRUE(t->expect("fsg> ")) << t->transcript();
  // After an arrow: labels of the scene; one match is inserted.
  t->type("count knob <- \"con\t");
  ASSERT_TRUE(t->expect("trol panel\"")) << t->transcript();
  t->type("\r");
  ASSERT_TRUE(t->expect("\r\n5\r\n")) << t->transcript();
  t->type("count lid <- ket\t");
  ASSERT_TRUE(t->expect("tle")) << t->transcript();
  t->type("\r");
  ASSERT_TRUE(t->expect("\r\n1\r\n")) << t->transcript();
  // A meta command's argument.
  t->type(".mode mark\t");
  ASSERT_TRUE(t->expect("down")) << t->transcript();
  t->type("\r");
  ASSERT_TRUE(t->expect("mode markdown")) << t->transcript();
  t->type(".quit\r");
  EXPECT_EQ(t->wait_exit(10), 0) << t->transcript();
}

// Ctrl-C during a long .read stops it and says where (issue 24): in the middle
// of a statement, and between statements.
TEST_F(ReplTerminal, CtrlCStopsAReadAndSaysWhere) {
  std::string nodes;
  for (int i = 0; i < 12000; ++i) {
    const double x = i * 0.01;
    nodes += std::string(i ? "," : "") + "{\"id\":" + std::to_string(i + 1) +
             ",\"role\":\"object\",\"label\":\"box\",\"box_min\":[" + std::to_string(x) + ",0,0],\"box_max\":[" +
             std::to_string(x + 0.005) + ",0.005,0.005]}";
  }
  const std::string g = tmp_.path("boxes.json"), db = tmp_.path("boxes.fsg");
  fsg::test::write_text(g, R"({"format":"fsg-graph","version":1,"scenes":[{"name":"boxes","nodes":[)" + nodes + "]}]}");
  ASSERT_EQ(run_fsg("import " + q(db) + " " + q(g)).exit_code, 0);
  const std::string slow = tmp_.path("slow.fsgq");
  fsg::test::write_text(slow, "count box\ncount box farthest from (box farthest from box)\ncount box\n");
  auto t = repl(db);
  t->type(".read " + slow + "\r");
  ASSERT_TRUE(t->expect("\r\n12000\r\n")) << t->transcript();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  t->type("\x03");
  ASSERT_TRUE(t->expect("interrupted at line 2 of " + slow + "\r\n", 10)) << t->transcript();
  ASSERT_TRUE(t->expect("fsg> ")) << t->transcript();
  EXPECT_EQ(t->transcript().find("error"), std::string::npos) << t->transcript();
  EXPECT_EQ(t->transcript().find("12000", t->transcript().find("interrupted at")), std::string::npos) << t->transcript();
  t->type(".quit\r");
  EXPECT_EQ(t->wait_exit(10), 0) << t->transcript();

  // Many quick statements: the lines before N ran, N and after did not.
  const std::string many = tmp_.path("many.fsgq"), out = tmp_.path("out.txt");
  std::string text = ".output " + out + "\n";
  for (int i = 0; i < 400000; ++i) text += "count lid\n";
  fsg::test::write_text(many, text);
  auto u = repl(db_);
  u->type(".read " + many + "\r");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  u->type("\x03");
  ASSERT_TRUE(u->expect("interrupted at line ", 10)) << u->transcript();
  ASSERT_TRUE(u->expect(" of " + many + "\r\n")) << u->transcript();
  const std::string& tr = u->transcript();
  const std::size_t at = tr.find("interrupted at line ") + 20;
  const long line = std::stol(tr.substr(at));
  EXPECT_GT(line, 2);
  EXPECT_LT(line, 400002);
  u->type(".output\r");
  ASSERT_TRUE(u->expect("output to standard output")) << u->transcript();
  const std::string written = fsg::test::read_text(out);
  EXPECT_EQ(static_cast<long>(std::count(written.begin(), written.end(), '\n')), line - 2);  // lines 2 .. N-1
  u->type(".quit\r");
  EXPECT_EQ(u->wait_exit(10), 0) << u->transcript();
}

// PNG is binary: on a terminal `fsg export --format png` without -o refuses (issue 24).
TEST_F(ReplTerminal, PngExportRefusesATerminal) {
  Terminal t({FSG_BINARY, "export", db_, "--format", "png"}, {{"TERM", "xterm"}});
  ASSERT_TRUE(t.started());
  ASSERT_TRUE(t.expect("fsg export: --format png writes binary data; give -o FILE (or pipe it, e.g. | display)\r\n"))
      << t.transcript();
  EXPECT_EQ(t.wait_exit(10), 2) << t.transcript();
  EXPECT_EQ(t.transcript().find("PNG"), std::string::npos) << t.transcript();  // no image bytes
  // Into a pipe it writes the image.
  const auto piped = fsg::test::run_shell("\"$FSG\" export " + q(db_) + " --format png | head -c 4 | od -c | head -1");
  EXPECT_NE(piped.out.find("P   N   G"), std::string::npos) << piped.out << piped.err;
}
