// Many writers and many readers on one server, with real processes; every
// child has a time limit.
#include "storage/store.h"
#include "tests/ingest/box_sequence.h"
#include "tests/ingest/stopped_ingest.h"
#include "tests/postgres/pg_graphs.h"
#include "tests/test_support.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>

using namespace fsg;
using fsg::test::TempDir;

namespace {

constexpr int kBatch = test::kWriterBatch;
constexpr int kReaders = 20;

// Reads the scene over and over until `dir`/stop exists: exit 0 when every
// read saw whole batches (nodes and whole-graph reads alike), 1 on a partial
// one, 2 when it could not read at all (reporting 'X' on `fd` first). Reports on `fd`, once each: 'R' after
// its first read, 'S' after a read begun once `dir`/mid existed (the writer
// stalled inside a batch), 'K' after one begun once `dir`/killed existed; so
// the parent knows every reader has looked at each moment instead of sleeping
// and hoping they did.
[[noreturn]] void reader_child(const std::string& db, SceneId scene, const std::string& dir, int fd) {
  try {
    Store s = Store::open(db, OpenOptions{OpenOptions::Mode::ReadOnly});
    const auto exists = [&](const char* name) { return access((dir + "/" + name).c_str(), F_OK) == 0; };
    const auto report = [&](char c, bool& done) {
      if (done) return;
      (void)!write(fd, &c, 1);
      done = true;
    };
    int reads = 0;
    bool first = false, mid = false, killed = false;
    while (!exists("stop")) {
      const bool after_mid = exists("mid"), after_kill = exists("killed");
      const std::size_t n = s.nodes(scene).size();
      const SceneGraph g = s.read_scene_graph(scene, false);
      if (n % kBatch != 0 || g.nodes.size() % kBatch != 0) {
        (void)!write(fd, "X", 1);
        _exit(1);
      }
      ++reads;
      report('R', first);
      if (after_mid) report('S', mid);
      if (after_kill) report('K', killed);
    }
    _exit(reads > 0 ? 0 : 2);
  } catch (...) {
    (void)!write(fd, "X", 1);
    _exit(2);
  }
}

// Reads reports from `fd` until `count` of them are `want`; how many came
// before a reader failed ('X'), the pipe closed or `timeout_seconds` passed.
int await_reports(int fd, char want, int count, int timeout_seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_seconds);
  int got = 0;
  pollfd ready{fd, POLLIN, 0};
  char c = 0;
  while (got < count) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 || ::poll(&ready, 1, static_cast<int>(left.count())) <= 0 || read(fd, &c, 1) != 1 || c == 'X')
      break;
    if (c == want) ++got;
  }
  return got;
}

}  // namespace

TEST(PgConcurrency, AKilledWriterLeavesItsLastBatchAndTwentyReadersSeeOnlyWholeBatches) {
  FSG_REQUIRE_PG();
  TempDir tmp;
  const std::string db = test::pg_database_with_roles();
  const std::string robot = test::pg_address_as(db, "fsg_robot"), planner = test::pg_address_as(db, "fsg_planner");
  const SceneId scene = Store::open(robot).add_scene(Scene{0, "s", {0, 0, 1}, std::nullopt, "", ""});
  int reports[2];
  ASSERT_EQ(pipe(reports), 0);
  std::vector<pid_t> readers;
  for (int r = 0; r < kReaders; ++r) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      close(reports[0]);
      reader_child(planner, scene, tmp.path(""), reports[1]);
    }
    readers.push_back(pid);
  }
  close(reports[1]);
  // Every reader reads before the writer starts, during its stall and after its death.
  EXPECT_EQ(await_reports(reports[0], 'R', kReaders, 90), kReaders) << "readers that never read";
  int pipefd[2];
  ASSERT_EQ(pipe(pipefd), 0);
  const pid_t writer = fork();
  ASSERT_GE(writer, 0);
  if (writer == 0) {
    close(pipefd[0]);
    close(reports[0]);
    test::run_stalling_writer(robot, scene, pipefd[1]);  // commits 3 batches, stalls inside the 4th
  }
  close(pipefd[1]);
  int commits = 0;
  char c = 0;
  pollfd ready{pipefd[0], POLLIN, 0};
  while (::poll(&ready, 1, 60000) > 0 && read(pipefd[0], &c, 1) == 1 && c == 'C') ++commits;
  close(pipefd[0]);
  // The readers look at the open, uncommitted batch (each reads once more from now on).
  test::write_text(tmp.path("mid"), "");
  EXPECT_EQ(await_reports(reports[0], 'S', kReaders, 60), kReaders) << "readers that did not read during the stall";
  kill(writer, SIGKILL);
  const int wstatus = test::wait_for_child(writer, 60, "the writer");
  EXPECT_TRUE(WIFSIGNALED(wstatus));
  EXPECT_EQ(c, 'M') << "the writer died before its mid-batch point";
  EXPECT_EQ(commits, 3);
  // And they look at the server after the kill.
  test::write_text(tmp.path("killed"), "");
  EXPECT_EQ(await_reports(reports[0], 'K', kReaders, 60), kReaders) << "readers that did not read after the kill";
  test::write_text(tmp.path("stop"), "");
  close(reports[0]);
  for (pid_t pid : readers) {
    const int status = test::wait_for_child(pid, 60, "a reader");
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << "a reader saw a partial batch (1) or could not read (2): " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  }
  // The killed writer's connection is gone; its open batch with it.
  Store s = Store::open(db);
  EXPECT_EQ(s.nodes(scene).size(), static_cast<std::size_t>(3 * kBatch));
  EXPECT_TRUE(s.find_node_by_external_id(scene, "e299"));
  EXPECT_FALSE(s.find_node_by_external_id(scene, "e300"));
  EXPECT_EQ(s.check_integrity(), "ok");
  // And the store takes writes again.
  Store w = Store::open(robot);
  EXPECT_GT(w.add_node(test::writer_node(scene, 9999)), 0);
}

TEST(PgConcurrency, FourIngestsAtOnceGiveTheGraphsOfLoneRuns) {
  FSG_REQUIRE_PG();
  TempDir tmp;
  const auto K = test::box_camera(160, 120);
  const int robots = 4;
  std::vector<std::string> lone(robots);
  for (int i = 0; i < robots; ++i) {
    const std::string seq = tmp.path("seq" + std::to_string(i));
    test::write_box_sequence(seq, "kitchen", test::small_kitchen(), K, 8 + 2 * i);
    const std::string db = test::new_pg_database();
    const auto r = test::run_fsg("ingest " + test::quoted(db) + " " + seq + " --quiet --batch 2 --scene robot" +
                                 std::to_string(i));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    lone[i] = test::ranked_graph_json(Store::open(db, OpenOptions{OpenOptions::Mode::ReadOnly}), 1);
  }
  EXPECT_NE(lone[0], lone[3]);  // different scenes
  {
    // The server stores what a file stores: the same ingest into an SQLite file.
    const auto r = test::run_fsg("ingest " + tmp.path("lone.fsg") + " " + tmp.path("seq0") +
                                 " --quiet --batch 2 --scene robot0");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(test::same_text(test::ranked_graph_json(Store::open(tmp.path("lone.fsg"), OpenOptions{OpenOptions::Mode::ReadOnly}), 1),
              lone[0]));
  }
  const std::string db = test::pg_database_with_roles();
  const std::string robot = test::pg_address_as(db, "fsg_robot");
  std::string script;
  for (int i = 0; i < robots; ++i)
    script += "( \"$FSG\" ingest " + test::quoted(robot) + " " + tmp.path("seq" + std::to_string(i)) +
              " --quiet --batch 2 --scene robot" + std::to_string(i) + "; echo \"rc" + std::to_string(i) +
              "=$?\" ) & ";
  const auto all = test::run_shell(script + "wait", "", 240);
  for (int i = 0; i < robots; ++i)
    EXPECT_NE(all.out.find("rc" + std::to_string(i) + "=0"), std::string::npos) << all.out << all.err;
  Store s = Store::open(db, OpenOptions{OpenOptions::Mode::ReadOnly});
  ASSERT_EQ(s.scenes().size(), static_cast<std::size_t>(robots));
  for (int i = 0; i < robots; ++i) {
    const Scene sc = s.get_scene("robot" + std::to_string(i));
    EXPECT_TRUE(test::same_text(test::ranked_graph_json(s, sc.id), lone[i])) << "robot" << i;
  }
  EXPECT_EQ(s.check_integrity(), "ok");
}

TEST(PgConcurrency, AnIngestKilledMidRunResumesToTheGraphOfALoneRun) {
  FSG_REQUIRE_PG();
  TempDir tmp;
  const auto K = test::box_camera(160, 120);
  const int frames = 24;
  const std::string seq = tmp.path("seq");
  test::write_box_sequence(seq, "kitchen", test::small_kitchen(), K, frames);
  const std::string full = test::new_pg_database();
  ASSERT_EQ(test::run_fsg("ingest " + test::quoted(full) + " " + seq + " --quiet --batch 2").exit_code, 0);
  const std::string db = test::new_pg_database();
  // Stopped after frame 6 (batches up to frame 5 committed, frame 6 in memory),
  // at a point the writer reports: no race with the ingest's end.
  const FrameIndex stop = 6;
  const pid_t pid = test::start_ingest_stopped_after(db, seq, 2, stop);
  ASSERT_GT(pid, 0);
  kill(pid, SIGKILL);
  const int status = test::wait_for_child(pid, 60, "the ingest");
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
  Store watch = Store::open(db, OpenOptions{OpenOptions::Mode::ReadOnly});
  const auto st = watch.ingest_state(1);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->last_committed_frame, stop - 1);
  EXPECT_FALSE(st->engine_state.empty());
  const auto r = test::run_fsg("ingest " + test::quoted(db) + " " + seq + " --quiet --batch 2 --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(std::to_string(frames - stop) + " frames (resumed)"), std::string::npos) << r.out;
  EXPECT_TRUE(test::same_text(test::ranked_graph_json(Store::open(db, OpenOptions{OpenOptions::Mode::ReadOnly}), 1),
            test::ranked_graph_json(Store::open(full, OpenOptions{OpenOptions::Mode::ReadOnly}), 1)));
}
