// /api/look (issue 21, item 5 in the viewer): `fsg look --json` over the
// viewer's readers. On the bundled (simulated) example it answers exactly what
// the CLI prints, decided and undecided; on a store built here, with known
// posteriors, the undecided edge, the bar, a scene where no pose is feasible,
// and every refusal with the parameter it names. The built store lives on the
// backend under test (FSG_TEST_BACKEND=postgres: a database on the test server).
#include "tests/web/viewer_fixture.h"

#include "fsg/query.h"
#include "planning/look.h"
#include "planning/look_json.h"
#include "storage/store.h"

#include <gtest/gtest.h>

#include <memory>
#include <set>

namespace fsg::test {
namespace {

// A cabinet (front facing -y) whose top drawer's knob #20 hangs there at
// p = 0.31, seen twice from the far left; the bottom drawer's knob #21 at 0.95
// (the store of tests/planning/test_look.cpp), and a provisional knob #22 on
// the bottom drawer at 0.45, which the default edge cut (min p 0.5) leaves
// out. Scene "sealed" is the same
// cabinet (ids + 100) inside a closed room box: every candidate camera position
// is inside stored geometry, so no pose is feasible.
SceneGraph cabinet_scene(const std::string& name, NodeId offset, bool sealed) {
  SceneGraph g;
  g.scene.name = name;
  g.nodes = {box_node(offset + 3, "cabinet", Role::Object, {0, 0, 0}, {1, 0.6, 0.9}),
             box_node(offset + 10, "drawer", Role::Carrier, {0.02, -0.02, 0.55}, {0.98, 0.0, 0.85}),
             box_node(offset + 11, "drawer", Role::Carrier, {0.02, -0.02, 0.15}, {0.98, 0.0, 0.45}),
             box_node(offset + 20, "knob", Role::Unit, {0.47, -0.05, 0.68}, {0.53, -0.02, 0.72}),
             box_node(offset + 21, "knob", Role::Unit, {0.47, -0.05, 0.28}, {0.53, -0.02, 0.32}),
             box_node(offset + 22, "knob", Role::Unit, {0.80, -0.05, 0.28}, {0.86, -0.02, 0.32})};
  if (sealed) g.nodes.push_back(box_node(offset + 1, "room", Role::Object, {-6, -6, -1}, {7, 7, 5}));
  for (Node& n : g.nodes) n.existence = 0.99;
  g.edges = {part_edge(offset + 10, offset + 3, 0.97), part_edge(offset + 11, offset + 3, 0.97),
             part_edge(offset + 20, offset + 10, 0.31), part_edge(offset + 21, offset + 11, 0.95),
             part_edge(offset + 22, offset + 11, 0.45, EdgeStatus::Provisional)};
  const Eigen::Vector3d left(-1.5, -0.3, 0.7), knob(0.5, -0.035, 0.7);
  g.observations = {sighting(offset + 20, 0, left, knob),
                    sighting(offset + 20, 1, left + Eigen::Vector3d(0, -0.1, 0), knob)};
  return g;
}

std::string built_store(const TempDir& dir) {
  const std::string db = store_address(dir, "look.fsg");
  Store store = Store::open(db, OpenOptions{OpenOptions::Mode::Create});
  store.write_scene_graph(cabinet_scene("k", 0, false));
  store.write_scene_graph(cabinet_scene("sealed", 100, true));
  return db;
}

Reply expect_status(const RunningViewer& viewer, const std::string& path, int status) {
  Reply r = viewer.get(path);
  EXPECT_EQ(r.status, status) << path << ": " << r.body.substr(0, 400);
  EXPECT_NE(r.content_type.find("application/json"), std::string::npos) << path;
  return r;
}

// The endpoint's body without the two fields it adds to `fsg look --json`.
nlohmann::json as_cli(nlohmann::json j, double bar = kDefaultDecidedProbability) {
  EXPECT_EQ(j.value("decided_probability", -1.0), bar) << j.dump();
  EXPECT_TRUE(j.contains("version") && j["version"].is_string()) << j.dump();
  j.erase("decided_probability");
  j.erase("version");
  return j;
}

std::string look_path(const std::string& query, const std::string& more = "") {
  return "/api/look?q=" + url_encode(query) + more;
}

// ---- the library call the endpoint makes: look over handles the caller holds ----

TEST(LookOverHandles, AnswersAsThePathCallDoesAndRefusesAnUnknownScene) {
  FSG_REQUIRE_BACKEND();
  TempDir dir;
  const std::string db = built_store(dir);
  const ql::Database qdb = ql::Database::open(db);
  ql::Connection conn = qdb.connect();
  const Store store = Store::open(db, OpenOptions{OpenOptions::Mode::ReadOnly});
  ql::QueryOptions in_k;
  in_k.scene = "k";
  EXPECT_EQ(look_answer_json(look(conn, store, "knob <- drawer", in_k)),
            look_answer_json(look(db, "knob <- drawer", in_k)));
  ql::QueryOptions nowhere;
  nowhere.scene = "nowhere";
  for (int overload = 0; overload < 2; ++overload) {
    try {
      overload == 0 ? look(conn, store, "knob", nowhere) : look(db, "knob", nowhere);
      ADD_FAILURE() << "an unknown scene was taken";
    } catch (const LookError& e) {
      EXPECT_EQ(std::string(e.what()), "no scene 'nowhere' in " + store.path());
    }
  }
}

// ---- the bundled example: the CLI's answer, decided and undecided ----

TEST(WebLook, OnTheExampleItAnswersExactlyWhatFsgLookJsonPrints) {
  FSG_SQLITE_ONLY();  // the example is ingested into a file by the fixture
  const RunningViewer viewer(example_db());
  std::set<bool> decided;
  for (const std::string q : {"cabinet", "knob"}) {
    const CommandResult cli = run_fsg("look '" + example_db() + "' '" + q + "' --json");
    ASSERT_EQ(cli.exit_code, 0) << cli.err;
    const nlohmann::json expected = nlohmann::json::parse(cli.out);
    const nlohmann::json served = as_cli(expect_status(viewer, look_path(q), 200).json());
    EXPECT_EQ(served, expected) << q;
    decided.insert(expected["decided"].get<bool>());
    if (expected["decided"] == true) {
      EXPECT_TRUE(served["targets"].empty());
      EXPECT_TRUE(served["view"].is_null());
      EXPECT_EQ(served["reason"], "decided: every edge, node and label match of the answer is at p >= 0.85");
    } else {
      // The page draws this pose: a position and a look-at point in the scene frame.
      ASSERT_FALSE(served["targets"].empty()) << served.dump();
      ASSERT_TRUE(served["view"].is_object()) << q << ": " << served.dump();
      EXPECT_EQ(served["view"]["frame"], "scene");
      EXPECT_EQ(served["view"]["position"].size(), 3u);
      EXPECT_EQ(served["view"]["look_at"].size(), 3u);
    }
  }
  // `cabinet` is decided and `knob` is not on the default ingest of the example.
  EXPECT_EQ(decided, (std::set<bool>{false, true}));
  // The scene as the page sends it ('#N') and by name give the same answer.
  const Store store = Store::open(example_db(), OpenOptions{OpenOptions::Mode::ReadOnly});
  const Scene scene = store.scenes().at(0);
  EXPECT_EQ(as_cli(expect_status(viewer, look_path("knob", "&scene=" + url_encode("#" + std::to_string(scene.id))), 200).json()),
            as_cli(expect_status(viewer, look_path("knob", "&scene=" + url_encode(scene.name)), 200).json()));
}

// ---- a store built here: known posteriors ----

class WebLookBuilt : public ::testing::Test {
 protected:
  void SetUp() override {
    FSG_REQUIRE_BACKEND();
    db_ = built_store(dir_);
    viewer_ = std::make_unique<RunningViewer>(db_);
  }
  // The library's own answer (what `fsg look --json` prints), for comparison.
  nlohmann::json library(const std::string& q, const std::string& scene,
                         double bar = kDefaultDecidedProbability) const {
    ql::QueryOptions o;
    o.scene = scene;
    LookSettings s;
    s.decided_probability = bar;
    return look_answer_json(look(db_, q, o, s));
  }
  void expect_error(const std::string& path, const std::string& message) const {
    const nlohmann::json j = expect_status(*viewer_, path, 400).json();
    EXPECT_EQ(j.value("status", 0), 400) << path;
    EXPECT_EQ(j.value("error", ""), message) << path;
  }
  TempDir dir_;
  std::string db_;
  std::unique_ptr<RunningViewer> viewer_;
};

TEST_F(WebLookBuilt, AnUndecidedEdgeNamesItsChildAndAProposedView) {
  const nlohmann::json j = as_cli(expect_status(*viewer_, look_path("knob <- drawer", "&scene=k"), 200).json());
  EXPECT_EQ(j, library("knob <- drawer", "k"));
  EXPECT_EQ(j["scene"], "k");
  EXPECT_EQ(j["decided"], false);
  EXPECT_EQ(j["rows"], 2);
  EXPECT_EQ(j["undecided_rows"], 1);
  EXPECT_EQ(j["used_tentative"], false);
  EXPECT_EQ(j["targets"], nlohmann::json::parse(R"([{"id": 20, "label": "knob", "why": "edge <-0.31 drawer #10"}])"));
  ASSERT_TRUE(j["view"].is_object()) << j.dump();
  EXPECT_EQ(j["view"]["frame"], "scene");
  // The knob's drawer is kept in view with it (docs/planning.md): looking at
  // the centre of the two boxes together, y -0.05..0.0, from in front of the
  // cabinet (front -y).
  EXPECT_EQ(j["view"]["in_view"], nlohmann::json::parse("[10]"));
  const std::vector<double> at = j["view"]["look_at"], from = j["view"]["position"];
  EXPECT_NEAR(at[0], 0.5, 1e-9);
  EXPECT_NEAR(at[1], -0.025, 1e-9);
  EXPECT_NEAR(at[2], 0.7, 1e-9);
  EXPECT_LT(from[1], -0.05);
  EXPECT_GT(j["view"]["distance"].get<double>(), 0.0);
}

TEST_F(WebLookBuilt, TheDecidedBarDecidesWhatIsUndecided) {
  // At 0.3 the 0.31 edge is sure: decided, nothing to look at.
  const nlohmann::json low =
      as_cli(expect_status(*viewer_, look_path("knob <- drawer", "&scene=k&decided=0.3"), 200).json(), 0.3);
  EXPECT_EQ(low, library("knob <- drawer", "k", 0.3));
  EXPECT_EQ(low["decided"], true);
  EXPECT_EQ(low["undecided_rows"], 0);
  EXPECT_TRUE(low["targets"].empty());
  EXPECT_TRUE(low["view"].is_null());
  EXPECT_EQ(low["reason"], "decided: every edge, node and label match of the answer is at p >= 0.30");
  // At 1 even the 0.95 edge and the 0.99 nodes are in doubt: both rows.
  const nlohmann::json high =
      as_cli(expect_status(*viewer_, look_path("knob <- drawer", "&scene=k&decided=1"), 200).json(), 1.0);
  EXPECT_EQ(high, library("knob <- drawer", "k", 1.0));
  EXPECT_EQ(high["undecided_rows"], 2);
  // The page's edge cut reaches look: at min p 0.4 the provisional 0.45 knob is
  // a row too, and undecided.
  const nlohmann::json cut =
      as_cli(expect_status(*viewer_, look_path("knob <- drawer", "&scene=k&min_p=0.4"), 200).json());
  EXPECT_EQ(cut["rows"], 3);
  EXPECT_EQ(cut["undecided_rows"], 2);
  // In row order: rows rank by answer probability, the 0.45 knob's above the 0.31 one's.
  EXPECT_EQ(cut["targets"], nlohmann::json::parse(R"([{"id": 22, "label": "knob", "why": "edge <-0.45 drawer #11"},
                                                     {"id": 20, "label": "knob", "why": "edge <-0.31 drawer #10"}])"));
}

TEST_F(WebLookBuilt, NoFeasiblePoseSaysWhy) {
  const nlohmann::json j = as_cli(expect_status(*viewer_, look_path("knob <- drawer", "&scene=sealed"), 200).json());
  EXPECT_EQ(j, library("knob <- drawer", "sealed"));
  EXPECT_EQ(j["decided"], false);
  ASSERT_EQ(j["targets"].size(), 1u);
  EXPECT_EQ(j["targets"][0]["id"], 120);
  EXPECT_TRUE(j["view"].is_null());
  EXPECT_NE(j["reason"].get<std::string>().find("inside stored geometry"), std::string::npos) << j.dump();
}

TEST_F(WebLookBuilt, AnEmptyAnswerHasNothingToLookAt) {
  const nlohmann::json j = as_cli(expect_status(*viewer_, look_path("cabinet <- knob", "&scene=k"), 200).json());
  EXPECT_EQ(j["rows"], 0);
  EXPECT_EQ(j["used_tentative"], true);
  EXPECT_EQ(j["decided"], false);
  EXPECT_EQ(j["reason"], "the query answers nothing, even with tentative nodes: nothing to look at");
}

TEST_F(WebLookBuilt, BadInputIsA400NamingTheParameter) {
  expect_error("/api/look", "missing query: pass the FSGQL statement as parameter q");
  expect_error("/api/look?q=%20%09", "missing query: pass the FSGQL statement as parameter q");
  expect_error(look_path(std::string(4001, 'k')), "query is 4001 bytes; the viewer runs at most 4000");
  for (const std::string bad : {"0", "-0.5", "1.5", "abc", "0.5x", "nan", "inf"})
    expect_error(look_path("knob", "&scene=k&decided=" + url_encode(bad)),
                 "parameter 'decided' must be a probability in (0, 1], got '" + bad + "'");
  expect_error(look_path("knob", "&scene=nowhere"), "parameter 'scene': no scene 'nowhere' (scenes: k, sealed)");
  expect_error(look_path("knob", "&scene=k&tentative=yes"), "parameter 'tentative' must be 1 or 0 (true or false), got 'yes'");
  expect_error(look_path("knob", "&scene=k&min_p=2"), "min_p must be a probability in [0, 1], got '2'");
  expect_error(look_path("count knob", "&scene=k"), "look takes a query that finds nodes (not count, explain, show or path)");

  // A malformed query: the query library's caret message and its position, as /api/query gives them.
  const std::string bad = "knob <- drawer[top <- cabinet";
  const ql::Database db = ql::Database::open(db_);
  ql::Connection conn = db.connect();
  const ql::Result expected = conn.execute(bad);
  ASSERT_FALSE(expected.ok());
  const nlohmann::json looked = expect_status(*viewer_, look_path(bad, "&scene=k"), 400).json();
  nlohmann::json queried = expect_status(*viewer_, "/api/query?q=" + url_encode(bad) + "&scene=k", 400).json();
  EXPECT_EQ(looked["error"], expected.error());
  EXPECT_NE(looked["error"].get<std::string>().find("^"), std::string::npos);
  EXPECT_EQ(looked, queried);  // error, message, line, column, length, status
  EXPECT_EQ(looked["line"], 1);
  EXPECT_GT(looked["column"].get<int>(), 1);
}

}  // namespace
}  // namespace fsg::test
