// `fsg query` and `fsg repl` end to end: table, JSON, exit codes, scripts on stdin.
#include "tests/test_support.h"

#include <nlohmann/json.hpp>

using fsg::test::run_fsg;

namespace {
const auto q = fsg::test::quoted;  // 'text' for a shell command line
}  // namespace

TEST(QueryCli, TableOutput) {
  fsg::test::TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const auto r = run_fsg("query " + q(db) + " 'knob[2 from right] <- \"control panel\"'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "id  external_id  label  role  centroid           conf   path\n"
            "19  oven-1-k3    knob   unit  1.800,1.365,0.830  0.800  knob #19 <-0.80 \"rotate to adjust the setting\" control panel #15\n"
            "(1 row)\n");
}

TEST(QueryCli, JsonOutputHasTheRowFields) {
  fsg::test::TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  auto r = run_fsg("query " + q(db) + " 'switch <- \"ceiling light\"' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 1u);
  const auto& row = j["rows"][0];
  EXPECT_EQ(row["external_id"], "switch-1");
  EXPECT_EQ(row["label"], "light switch");
  EXPECT_EQ(row["role"], "unit");
  EXPECT_EQ(row["centroid"], nlohmann::json({-0.025, 0.25, 1.25}));
  EXPECT_EQ(row["box_min"], nlohmann::json({-0.05, 0.2, 1.2}));
  EXPECT_EQ(row["box_max"], nlohmann::json({0.0, 0.3, 1.3}));
  EXPECT_EQ(row["path"][0]["edge"]["kind"], "remote");
  EXPECT_EQ(row["path"][1]["external_id"], "light-1");
  EXPECT_TRUE(j["note"].is_null());
  EXPECT_TRUE(row.contains("confidence") && row.contains("id"));
  EXPECT_TRUE(row["existence"].is_null());  // an imported graph has none
  EXPECT_EQ(row["tentative"], false);

  EXPECT_EQ(row["path"][0]["edge"]["relation"], "control, turn on or turn off");
  EXPECT_EQ(j["frame"], "scene");

  // What a planner needs: per step the relation and posterior, the approach frame and its source.
  r = run_fsg("query " + q(db) + " 'handle <- drawer[top left] <- =cabinet' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto h = nlohmann::json::parse(r.out)["rows"].at(0);
  EXPECT_EQ(h["external_id"], "cab-1-h00");
  EXPECT_EQ(h["path"][0]["edge"]["relation"], "pull to open or close");
  EXPECT_DOUBLE_EQ(h["path"][0]["edge"]["posterior"].get<double>(), 0.85);
  EXPECT_EQ(h["path"][1]["edge"]["relation"], "pull to open or close a drawer");
  EXPECT_DOUBLE_EQ(h["path"][1]["edge"]["posterior"].get<double>(), 0.9);
  EXPECT_FALSE(h["path"][2].contains("edge"));
  // The handle says nothing about its facing; it sits on its drawer's front face.
  EXPECT_EQ(h["approach"]["source"], "face of its parent drawer #2");
  EXPECT_EQ(h["approach"]["front"], nlohmann::json({0.0, -1.0, 0.0}));
  EXPECT_EQ(h["approach"]["up"], nlohmann::json({0.0, 0.0, 1.0}));

  r = run_fsg("query " + q(db) + " unicorn --json");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(r.out)["note"], "term 'unicorn' matched no node in scene 'demo_kitchen'");
  r = run_fsg("query " + q(db) + " 'knob <- \"control panel\"' --json --limit 2");
  EXPECT_EQ(nlohmann::json::parse(r.out)["rows"].size(), 2u);
}

TEST(QueryCli, MalformedQueryExitsOneWithCaret) {
  fsg::test::TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const auto r = run_fsg("query " + q(db) + " 'handle <- drawer[0]'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "fsg query: line 1, column 18: positions are 1-based: [0] selects nothing (use [1] for the first)\n"
            "  handle <- drawer[0]\n"
            "                   ^\n");
  EXPECT_EQ(run_fsg("query " + q(db)).exit_code, 2);
  EXPECT_EQ(run_fsg("query " + q(tmp.path("none.fsg")) + " knob").exit_code, 1);
}

TEST(QueryCli, ReplRunsScriptsFromStdin) {
  fsg::test::TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const std::string script =
      "-- a comment\n"
      ".scenes\n"
      ".use demo_kitchen\n"
      "count knob <-\n"
      "  \"control panel\"\n"
      "knob[top\n"
      "  ] <- lid\n"
      "knob nera lamp\n"
      ".mode json\n"
      "count cap\n"
      ".mode csv\n"
      ".frobnicate\n"
      ".quit\n"
      "count knob\n";
  const auto r = run_fsg("repl " + q(db), script);
  // sqlite3's rule for scripts: errors on stderr with their line, exit code 1.
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out,
            "  demo_kitchen\n"
            "5\n"
            "id  external_id     label  role  centroid           conf   path\n"
            "32  kettle-1-lid-k  knob   unit  0.300,0.900,0.985  0.750  knob #32 <-0.75 \"lift to open\" lid #31\n"
            "(1 row)\n"
            "{\n  \"all_scenes\": false,\n  \"count\": 2,\n  \"frame\": \"scene\",\n  \"kind\": \"count\",\n  \"near_misses\": [],\n  \"note\": null,\n"
            "  \"rows\": [],\n  \"scene\": \"demo_kitchen\",\n  \"suggestions\": []\n}\n");
  EXPECT_EQ(r.err,
            "error at line 8, column 6: unknown predicate 'nera' (did you mean 'near'?)\n"
            "  knob nera lamp\n"
            "       ^^^^\n"
            "error near line 12: unknown command '.frobnicate' (try .help)\n");
}

TEST(QueryCli, TentativeFlagAndExistenceColumn) {
  // An ingested node with its P(exists), one tentative: the table shows the
  // column, the default answer leaves the tentative node out, --tentative
  // lets it in, marked.
  fsg::test::TempDir tmp;
  const std::string json = tmp.path("t.json"), db = fsg::test::store_address(tmp, "t.fsg");
  fsg::test::write_text(json, R"({"format": "fsg-graph", "version": 1, "scenes": [{"name": "t", "nodes": [
    {"id": 1, "role": "object", "label": "kettle", "box_min": [0, 0, 0], "box_max": [0.2, 0.2, 0.3], "existence": 0.9},
    {"id": 2, "role": "object", "label": "kettle", "box_min": [1, 0, 0], "box_max": [1.2, 0.2, 0.3],
     "existence": 0.125, "tentative": true}]}]})");
  ASSERT_EQ(run_fsg("import " + q(db) + " " + q(json)).exit_code, 0);
  auto r = run_fsg("query " + q(db) + " kettle");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("exist"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.900"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(1 row)"), std::string::npos) << r.out;
  r = run_fsg("query " + q(db) + " kettle --tentative");
  EXPECT_NE(r.out.find("(2 rows)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.125"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(tentative)"), std::string::npos) << r.out;
  r = run_fsg("query " + q(db) + " kettle --tentative --json");
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_EQ(j["rows"][1]["existence"], 0.125);
  EXPECT_EQ(j["rows"][1]["tentative"], true);
}
