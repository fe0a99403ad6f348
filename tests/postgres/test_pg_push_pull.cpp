// `fsg push` and `fsg pull`: exact copies between a file and a server.
#include "storage/interchange/graph_json.h"
#include "storage/store.h"
#include "tests/ingest/box_sequence.h"
#include "tests/ingest/stopped_ingest.h"
#include "tests/postgres/pg_graphs.h"
#include "tests/test_support.h"

#include <signal.h>
#include <sys/wait.h>

using namespace fsg;
using fsg::test::TempDir;

namespace {

std::string exported(const std::string& db, const std::string& scene) {
  return test::fsg_out("export " + test::quoted(db) + " --scene " + scene + " --geometry");
}

}  // namespace

TEST(PgPushPull, AnIngestedSceneGoesToTheServerAndBackExactly) {
  FSG_REQUIRE_PG();
  TempDir tmp;
  const std::string file = tmp.path("robot.fsg");
  test::write_box_sequence(tmp.path("seq"), "kitchen", test::small_kitchen(), test::box_camera(160, 120), 10);
  ASSERT_EQ(test::run_fsg("ingest " + file + " " + tmp.path("seq") + " --quiet").exit_code, 0);
  ASSERT_EQ(test::run_fsg("import " + file + " " + test::source_path("examples/kitchen-graph.json")).exit_code, 0);
  const std::string server = test::new_pg_database();
  const auto push = test::run_fsg("push " + file + " " + test::quoted(server) + " --scene kitchen");
  ASSERT_EQ(push.exit_code, 0) << push.err;
  EXPECT_NE(push.out.find("pushed scene 'kitchen': "), std::string::npos) << push.out;
  const std::string before = exported(file, "kitchen");
  EXPECT_GT(before.size(), 1000u);
  EXPECT_EQ(exported(server, "kitchen"), before);
  {
    Store s = Store::open(server, OpenOptions{OpenOptions::Mode::ReadOnly});
    EXPECT_EQ(s.scenes().size(), 1u);  // only the scene named
    ASSERT_TRUE(s.ingest_state(1));    // the ingest record went along
    EXPECT_EQ(s.ingest_state(1)->engine_state, Store::open(file).ingest_state(1)->engine_state);
  }
  // Again: refused without --replace, nothing changed.
  const auto twice = test::run_fsg("push " + file + " " + test::quoted(server) + " --scene kitchen");
  EXPECT_EQ(twice.exit_code, 1);
  EXPECT_NE(twice.err.find("scene 'kitchen' already exists in '" + server + "' (use --replace to overwrite it)"),
            std::string::npos)
      << twice.err;
  // Everything else, then all of it back into a new file.
  ASSERT_EQ(test::run_fsg("push " + file + " " + test::quoted(server) + " --scene demo_kitchen").exit_code, 0);
  const std::string back = tmp.path("back.fsg");
  const auto pull = test::run_fsg("pull " + test::quoted(server) + " " + back);
  ASSERT_EQ(pull.exit_code, 0) << pull.err;
  EXPECT_EQ(exported(back, "kitchen"), before);
  EXPECT_EQ(exported(back, "demo_kitchen"), exported(file, "demo_kitchen"));
  // The wrong way round is a usage error.
  EXPECT_EQ(test::run_fsg("push " + test::quoted(server) + " " + back).exit_code, 2);
  EXPECT_EQ(test::run_fsg("pull " + back + " " + test::quoted(server)).exit_code, 2);
}

// An interrupted ingest pushed to a server: where its node ids are free, the
// ingest record goes along and `--resume` continues there to the graph of a
// lone run; where the server's other scenes hold them, the nodes are
// renumbered and the record, whose snapshot names the old ids, stays behind
// (a warning): `--resume` there is refused instead of writing onto the other
// scene's nodes.
TEST(PgPushPull, AnInterruptedIngestResumesOnTheServerOnlyWhereItsNodesKeptTheirIds) {
  FSG_REQUIRE_PG();
  TempDir tmp;
  const std::string seq = tmp.path("seq");
  const int frames = 12;
  test::write_box_sequence(seq, "kitchen", test::small_kitchen(), test::box_camera(160, 120), frames);
  const std::string lone = tmp.path("lone.fsg");
  ASSERT_EQ(test::run_fsg("ingest " + lone + " " + seq + " --quiet --batch 2").exit_code, 0);
  const std::string file = tmp.path("robot.fsg");
  const FrameIndex stop = 6;
  const pid_t pid = test::start_ingest_stopped_after(file, seq, 2, stop);
  ASSERT_GT(pid, 0);
  kill(pid, SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(test::wait_for_child(pid, 60, "the ingest")));
  const OpenOptions ro{OpenOptions::Mode::ReadOnly};

  const std::string server = test::new_pg_database();
  const auto push = test::run_fsg("push " + file + " " + test::quoted(server));
  ASSERT_EQ(push.exit_code, 0) << push.err;
  EXPECT_EQ(push.err, "");
  const auto resumed = test::run_fsg("ingest " + test::quoted(server) + " " + seq + " --quiet --batch 2 --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find(std::to_string(frames - stop) + " frames (resumed)"), std::string::npos) << resumed.out;
  EXPECT_TRUE(test::same_text(test::ranked_graph_json(Store::open(server, ro), 1), test::ranked_graph_json(Store::open(lone, ro), 1)));

  const std::string taken = test::new_pg_database();  // the example's node ids start at 1, as the robot's do
  ASSERT_EQ(test::run_fsg("import " + test::quoted(taken) + " " +
                          test::quoted(test::source_path("examples/kitchen-graph.json")))
                .exit_code,
            0);
  const std::string other = exported(taken, "demo_kitchen");
  const auto renumbered = test::run_fsg("push " + file + " " + test::quoted(taken));
  ASSERT_EQ(renumbered.exit_code, 0) << renumbered.err;
  EXPECT_NE(renumbered.err.find("warning: scene 'kitchen': its node ids are taken in '" + taken +
                                "', so they were renumbered and its unfinished ingest cannot go on there"),
            std::string::npos)
      << renumbered.err;
  const auto refused = test::run_fsg("ingest " + test::quoted(taken) + " " + seq + " --quiet --batch 2 --resume");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("cannot resume scene 'kitchen': it has no interrupted ingest"), std::string::npos)
      << refused.err;
  EXPECT_EQ(exported(taken, "demo_kitchen"), other);
  // The copy itself is whole: the same graph as the robot's, ids aside.
  EXPECT_TRUE(test::same_text(test::ranked_graph_json(Store::open(taken, ro), Store::open(taken, ro).get_scene("kitchen").id),
            test::ranked_graph_json(Store::open(file, ro), 1)));
}
