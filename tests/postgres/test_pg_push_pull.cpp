// `fsg push` and `fsg pull`: exact copies between a file and a server.
#include "storage/interchange/graph_json.h"
#include "storage/store.h"
#include "tests/ingest/box_sequence.h"
#include "tests/test_support.h"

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
