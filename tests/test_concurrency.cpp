// Crash safety and WAL concurrency, with real processes.
#include "storage/store.h"
#include "tests/test_support.h"

#include <signal.h>
#include <sys/wait.h>
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

using namespace fsg;
using fsg::test::TempDir;

namespace {

constexpr int kBatch = test::kWriterBatch;

SceneId make_scene(const std::string& path) {
  OpenOptions o;
  o.mode = OpenOptions::Mode::Create;
  Store s = Store::open(path, o);
  return s.add_scene(Scene{0, "s", {0, 0, 1}, std::nullopt, "", ""});
}

}  // namespace

TEST(Concurrency, WriterKilledMidTransactionLeavesLastCommitIntact) {
  TempDir tmp;
  const std::string path = tmp.path("crash.fsg");
  const SceneId scene = make_scene(path);
  int pipefd[2];
  ASSERT_EQ(pipe(pipefd), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    close(pipefd[0]);
    test::run_stalling_writer(path, scene, pipefd[1]);  // commits 3 batches, stalls inside the 4th
  }
  close(pipefd[1]);
  int commits = 0;
  char c = 0;
  // A writer that stops reporting for 60 s is killed below: the test never hangs.
  pollfd ready{pipefd[0], POLLIN, 0};
  while (::poll(&ready, 1, 60000) > 0 && read(pipefd[0], &c, 1) == 1 && c == 'C') ++commits;
  ASSERT_EQ(c, 'M') << "writer died before reaching the mid-transaction point";
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  close(pipefd[0]);
  EXPECT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(commits, 3);

  Store s = Store::open(path);
  EXPECT_EQ(s.check_integrity(), "ok");
  const auto nodes = s.nodes(scene);
  ASSERT_EQ(nodes.size(), static_cast<std::size_t>(commits * kBatch));
  for (int i = 0; i < commits * kBatch; ++i) EXPECT_EQ(nodes[static_cast<std::size_t>(i)].label, "node " + std::to_string(i));
  // The R*Tree agrees with the table (the trigger ran in the same transactions).
  EXPECT_EQ(s.nodes_overlapping(scene, {{-1, -1, -1}, {100, 1, 1}}).size(), nodes.size());
  // And the store is writable again.
  s.add_node(test::writer_node(scene, 9999));
  EXPECT_EQ(s.nodes(scene).size(), nodes.size() + 1);
}

TEST(Concurrency, OneWriterAndOneReaderProcessBothSucceedUnderWal) {
  TempDir tmp;
  const std::string path = tmp.path("wal.fsg");
  const SceneId scene = make_scene(path);
  constexpr int kBatches = 30;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    try {
      Store s = Store::open(path);
      for (int b = 0; b < kBatches; ++b) {
        Store::Transaction tx(s);
        for (int i = 0; i < kBatch; ++i) s.add_node(test::writer_node(scene, b * kBatch + i));
        tx.commit();
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
      _exit(0);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "writer: %s\n", e.what());
      _exit(1);
    }
  }
  OpenOptions ro;
  ro.mode = OpenOptions::Mode::ReadOnly;
  Store reader = Store::open(path, ro);
  std::size_t last = 0;
  int reads = 0, done = 0;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (true) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      FAIL() << "the writer process was still running after 120 s";
    }
    const std::size_t n = reader.nodes(scene).size();  // a consistent snapshot each time
    EXPECT_EQ(n % kBatch, 0u) << "reader saw a partial transaction";
    EXPECT_GE(n, last);
    last = n;
    ++reads;
    if (done) break;
    if (waitpid(pid, &status, WNOHANG) == pid) done = 1;  // one more read after the writer ends
  }
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(last, static_cast<std::size_t>(kBatches * kBatch));
  EXPECT_GT(reads, 1);
}
