// Cross-scene queries (`in all scenes`, --all-scenes, QueryOptions::all_scenes)
// on the server: three scenes in one database give the rows the SQLite file gives.
#include "fsg/query.h"
#include "tests/ingest/box_sequence.h"
#include "tests/postgres/pg_graphs.h"
#include "tests/test_support.h"

#include <nlohmann/json.hpp>

using fsg::test::TempDir;

namespace {

// The same three scenes, in the same order, into `db`: an ingested box kitchen
// (geometry, candidates, observations), the bundled kitchen and the handmade graph.
void fill(const std::string& db, const std::string& seq) {
  const auto q = fsg::test::quoted;
  auto r = fsg::test::run_fsg("ingest " + q(db) + " " + q(seq) + " --quiet --scene boxes");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* json : {"examples/kitchen-graph.json", "tests/query/golden/handmade-graph.json"}) {
    r = fsg::test::run_fsg("import " + q(db) + " " + q(fsg::test::source_path(json)));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
}

std::vector<std::string> scenes_of(const nlohmann::json& rows) {
  std::vector<std::string> out;
  for (const auto& row : rows)
    if (out.empty() || out.back() != row["scene"]) out.push_back(row["scene"]);
  return out;
}

}  // namespace

TEST(PgQueries, AllScenesGiveTheRowsOfTheSqliteFile) {
  FSG_REQUIRE_PG();
  TempDir tmp;
  const std::string seq = tmp.path("seq");
  fsg::test::write_box_sequence(seq, "kitchen", fsg::test::small_kitchen(), fsg::test::box_camera(160, 120), 8);
  const std::string lite = tmp.path("lite.fsg");
  const std::string server = fsg::test::pg_database_with_roles();
  fill(lite, seq);
  fill(fsg::test::pg_address_as(server, "fsg_robot"), seq);                     // a writer maps
  const std::string planner = fsg::test::pg_address_as(server, "fsg_planner");  // a reader asks
  const auto q = fsg::test::quoted;
  // Spatial predicates (nodes_within / nearest on the server), chains, counts, order, explain, an empty answer.
  const std::vector<std::string> queries = {
      "'handle <- drawer in all scenes' --json",
      "'knob <- \"control panel\" order by right' --all-scenes --json",
      "'count knob in all scenes'",
      "'handle near drawer' --all-scenes --json",
      "'drawer nearest handle' --all-scenes --json",
      "'handle <- drawer[1 from top] <- cabinet' --all-scenes --format csv",
      "'explain handle <- drawer in all scenes'",
      "'handel in all scenes' --json",
      "'knob <- \"control panel\"' --all-scenes --limit 2 --json"};
  for (const std::string& query : queries) {
    SCOPED_TRACE(query);
    const auto a = fsg::test::run_fsg("query " + q(lite) + " " + query);
    const auto b = fsg::test::run_fsg("query " + q(planner) + " " + query);
    ASSERT_EQ(a.exit_code, 0) << a.err;
    EXPECT_EQ(b.exit_code, 0) << b.err;
    EXPECT_EQ(b.out, a.out);
    EXPECT_EQ(b.err, a.err);
  }
  // The answers are not trivially equal: rows from every scene that has the labels.
  const auto j = nlohmann::json::parse(fsg::test::fsg_out("query " + q(planner) + " 'handle <- drawer in all scenes' --json"));
  EXPECT_EQ(scenes_of(j["rows"]), (std::vector<std::string>{"boxes", "demo_kitchen", "handmade"}));
  EXPECT_EQ(fsg::test::fsg_out("query " + q(planner) + " 'count knob in all scenes'"), "19\n");

  // The library's option: the same rows, ids and confidences.
  fsg::ql::QueryOptions all;
  all.all_scenes = true;
  fsg::ql::Connection cl = fsg::ql::Database::open(lite).connect();
  fsg::ql::Connection cs = fsg::ql::Database::open(planner).connect();
  const fsg::ql::Result rl = cl.execute("handle near drawer", all), rs = cs.execute("handle near drawer", all);
  ASSERT_TRUE(rl.ok()) << rl.error();
  ASSERT_TRUE(rs.ok()) << rs.error();
  EXPECT_TRUE(rs.all_scenes());
  ASSERT_EQ(rs.rows().size(), rl.rows().size());
  EXPECT_GT(rl.rows().size(), 3u);
  for (std::size_t i = 0; i < rl.rows().size(); ++i) {
    EXPECT_EQ(rs.rows()[i].scene, rl.rows()[i].scene);
    EXPECT_EQ(rs.rows()[i].id, rl.rows()[i].id);
    EXPECT_EQ(rs.rows()[i].confidence, rl.rows()[i].confidence);
  }
}
