// The fsg executable end to end: outputs, messages and exit codes.
#include "tests/test_support.h"

#include <nlohmann/json.hpp>

using fsg::test::run_fsg;
using fsg::test::TempDir;
using json = nlohmann::json;

namespace {
const auto q = fsg::test::quoted;  // 'text' for a shell command line
const std::string kExample = fsg::test::source_path("examples/kitchen-graph.json");
}  // namespace

TEST(Cli, HelpAndUsageErrors) {
  auto r = run_fsg("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("  import    Import graphs into DB"), std::string::npos) << r.out;
  r = run_fsg("import --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("usage: fsg import DB FILE..."), std::string::npos);
  r = run_fsg("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("fsg: unknown command 'frobnicate'"), std::string::npos);
  r = run_fsg("stats");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "usage: fsg stats DB [--scene S] [--json] (try --help)\n");
  r = run_fsg("stats x.fsg --bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "fsg stats: unknown option '--bogus' (try --help)\n");
}

TEST(Cli, ImportStatsShowExportOnTheBundledExample) {
  TempDir tmp;
  const std::string db = tmp.path("k.fsg");
  auto r = run_fsg("import " + q(db) + " " + q(kExample));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "imported scene 'demo_kitchen': 38 nodes, 30 edges\n");

  r = run_fsg("stats " + q(db) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json st = json::parse(r.out);
  EXPECT_EQ(st["schema_version"], 7);
  EXPECT_EQ(st["total"]["nodes"]["objects"], 8);
  EXPECT_EQ(st["total"]["nodes"]["carriers"], 11);
  EXPECT_EQ(st["total"]["nodes"]["units"], 19);
  EXPECT_EQ(st["total"]["edges"]["remote"], 1);

  r = run_fsg("show " + q(db) + " oven-1-panel --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json node = json::parse(r.out);
  EXPECT_EQ(node["label"], "control panel");
  EXPECT_EQ(node["children"].size(), 5u);
  EXPECT_EQ(node["parents"][0]["label"], "oven");

  // Re-import of the same scene is refused, then allowed with --replace.
  r = run_fsg("import " + q(db) + " " + q(kExample));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("scene 'demo_kitchen' already exists"), std::string::npos) << r.err;
  EXPECT_EQ(run_fsg("import " + q(db) + " " + q(kExample) + " --replace").exit_code, 0);

  // JSON export re-imports to the same export.
  const std::string out1 = tmp.path("1.json"), db2 = tmp.path("k2.fsg"), out2 = tmp.path("2.json");
  ASSERT_EQ(run_fsg("export " + q(db) + " --format json -o " + q(out1)).exit_code, 0);
  ASSERT_EQ(run_fsg("import " + q(db2) + " " + q(out1)).exit_code, 0);
  ASSERT_EQ(run_fsg("export " + q(db2) + " --scene demo_kitchen -o " + q(out2)).exit_code, 0);
  EXPECT_EQ(fsg::test::read_text(out1), fsg::test::read_text(out2));

  r = run_fsg("export " + q(db) + " --format dot");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("style=dashed"), std::string::npos);  // the switch -> light remote edge
}

TEST(Cli, BadDatabasesFailWithExitCodeOne) {
  TempDir tmp;
  const std::string txt = tmp.path("notes.txt");
  fsg::test::write_text(txt, "hello");
  auto r = run_fsg("stats " + q(txt));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg stats: '" + txt + "' is not an fsg database (not an SQLite file)\n");
  r = run_fsg("scenes " + q(tmp.path("missing.fsg")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no database at"), std::string::npos);
  r = run_fsg("show " + q(tmp.path("missing.fsg")) + " 3");
  EXPECT_EQ(r.exit_code, 1);
}

TEST(Cli, ImportIsAllOrNothing) {
  TempDir tmp;
  const std::string db = tmp.path("a.fsg"), bad = tmp.path("bad.json");
  fsg::test::write_text(bad, R"({"format":"fsg-graph","version":1,"scenes":[{"name":"x","nodes":[{"id":1}]}]})");
  auto r = run_fsg("import " + q(db) + " " + q(kExample) + " " + q(bad));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg import: " + bad + ": scenes[0].nodes[0]: missing \"role\"\n");
  r = run_fsg("scenes " + q(db));
  EXPECT_TRUE(r.exit_code != 0 || r.out == "(no scenes)\n") << r.out;
}

TEST(Cli, SceneFun3DImportThroughTheCli) {
  FSG_REQUIRE_SHARED(dir, "scenefun3d-graphs");
  TempDir tmp;
  const std::string db = tmp.path("sf.fsg");
  auto r = run_fsg("import " + q(db) + " " + q(dir + "/420683.json") + " " + q(dir + "/469011.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "imported scene '420683': 21 nodes, 12 edges\nimported scene '469011': 43 nodes, 24 edges\n");
  r = run_fsg("scenes " + q(db) + " --json");
  const json s = json::parse(r.out);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1]["source"], "scenefun3d:469011");
}
