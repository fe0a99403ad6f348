// Issue 20 items 15 and 22: a scene reference '#N' is always an id; a bare
// value that is one scene's name and another's id is refused naming both
// (Store::find_scene_by_name_or_id, the one rule the CLI, queries, Python and
// the viewer share); `fsg show DB '#1'` takes query syntax for a node; a
// failed statement is named in the project's words, not by its SQL.
#include "storage/internal/sqlite.h"
#include "storage/scene_ref.h"
#include "storage/store.h"
#include "tests/test_support.h"

#include <nlohmann/json.hpp>

namespace fsg::test {
namespace {

using nlohmann::json;
const auto q = fsg::test::quoted;

json scene_doc(const std::string& name, const std::string& label) {
  json node = {{"id", 1}, {"role", "object"}, {"label", label}, {"box_min", {0, 0, 0}}, {"box_max", {1, 1, 1}}};
  return {{"format", "fsg-graph"}, {"version", 1}, {"scenes", {{{"name", name}, {"nodes", {node}}}}}};
}

// Scene "2" has id 1, scene "chain" has id 2: `2` names one and numbers the other.
class SceneRefs : public ::testing::Test {
 protected:
  void SetUp() override {
    write_text(tmp_.path("a.json"), scene_doc("2", "kettle").dump());
    write_text(tmp_.path("b.json"), scene_doc("chain", "oven").dump());
    ASSERT_EQ(run_fsg("import " + q(db()) + " " + q(tmp_.path("a.json"))).exit_code, 0);
    ASSERT_EQ(run_fsg("import " + q(db()) + " " + q(tmp_.path("b.json"))).exit_code, 0);
  }
  std::string db() const { return tmp_.path("r.fsg"); }
  TempDir tmp_;
};

TEST_F(SceneRefs, TheStoreRule) {
  const Store s = Store::open(db(), OpenOptions{OpenOptions::Mode::ReadOnly});
  EXPECT_EQ(s.find_scene_by_name_or_id("#2")->name, "chain");
  EXPECT_EQ(s.find_scene_by_name_or_id("#1")->name, "2");
  EXPECT_EQ(s.find_scene_by_name_or_id("chain")->id, 2);
  EXPECT_EQ(s.find_scene_by_name_or_id("1")->name, "2");  // no scene is named "1": the id
  EXPECT_FALSE(s.find_scene_by_name_or_id("#3"));
  EXPECT_FALSE(s.find_scene_by_name_or_id("#"));
  EXPECT_FALSE(s.find_scene_by_name_or_id("#chain"));
  try {
    (void)s.find_scene_by_name_or_id("2");
    ADD_FAILURE() << "'2' is ambiguous";
  } catch (const StoreError& e) {
    EXPECT_EQ(e.kind(), StoreError::Kind::Invalid);
    EXPECT_STREQ(e.what(), "scene '2' is ambiguous: it is the name of scene #1 and the id of scene 'chain'; write '#1' or '#2'");
  }
  try {
    (void)get_scene_by_name_or_id(s, "#4611686018427387904");
    ADD_FAILURE() << "no such id";
  } catch (const StoreError& e) {
    EXPECT_EQ(e.kind(), StoreError::Kind::NotFound);
    EXPECT_EQ(std::string(e.what()), "no scene with id 4611686018427387904 in '" + db() + "' (scenes: #1 2, #2 chain)");
  }
}

TEST_F(SceneRefs, TheCliAndTheQueryLanguageUseIt) {
  auto r = run_fsg("stats " + q(db()) + " --scene 2");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg stats: scene '2' is ambiguous: it is the name of scene #1 and the id of scene 'chain'; write "
                   "'#1' or '#2'\n");
  r = run_fsg("stats " + q(db()) + " --scene '#2'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("scene chain: 1 nodes (1 active, 0 tentative, 0 retired; 1 objects"), std::string::npos) << r.out;
  r = run_fsg("query " + q(db()) + " 'oven' --scene 2");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg query: scene '2' is ambiguous: it is the name of scene #1 and the id of scene 'chain'; write "
                   "'#1' or '#2'\n");
  r = run_fsg("query " + q(db()) + " 'oven' --scene '#2' --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("oven"), std::string::npos) << r.out;
  r = run_fsg("query " + q(db()) + " " + q("kettle in scene \"#1\"") + " --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("kettle"), std::string::npos) << r.out;
  // The REPL's .use follows the same rule.
  r = run_fsg("repl " + q(db()), ".use 2\n.use #2\n.scenes\n");
  EXPECT_NE(r.err.find("scene '2' is ambiguous: it is the name of scene #1 and the id of scene 'chain'; write '#1' or "
                       "'#2'"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("* chain\n"), std::string::npos) << r.out << r.err;
  r = run_fsg("export " + q(db()) + " --scene '#7'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg export: no scene with id 7 in '" + db() + "' (scenes: #1 2, #2 chain)\n");
}

TEST_F(SceneRefs, ShowTakesANodeAsQueriesWriteIt) {
  const auto r = run_fsg("show " + q(db()) + " '#1'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("node #1 in scene 2\n  label     kettle\n", 0), 0u) << r.out;
  const auto none = run_fsg("show " + q(db()) + " '#99'");
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_EQ(none.err, "fsg show: no node with id 99\n");
}

TEST_F(SceneRefs, AFailedStatementIsNamedInTheProjectsWords) {
  {  // a table gone from the file: every statement on it fails
    sql::Database raw(db(), sql::Database::Mode::ReadWrite);
    raw.exec("PRAGMA foreign_keys = OFF; DROP TABLE observations;");
  }
  const auto r = run_fsg("stats " + q(db()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.find("SELECT"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("reading the observations table"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace fsg::test
