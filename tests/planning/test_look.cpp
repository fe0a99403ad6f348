// `look`: which nodes of an answer are undecided, and the view proposed for
// them, on a store built here; and `fsg look`'s output and refusals.
#include "planning/look.h"
#include "storage/store.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fsg {
namespace {

// A cabinet (front facing -y) whose knob hangs under its top drawer at p = 0.31,
// seen only from the far left; a second drawer at p = 0.95 with a sure knob.
// drawer_face: the top drawer also has 50 stored points in the plane y = -0.01
// and was seen once from straight ahead, so its face normal says -y.
std::string kitchen(const test::TempDir& dir, bool drawer_face = false) {
  SceneGraph g;
  g.scene.name = "k";
  g.nodes = {test::box_node(3, "cabinet", Role::Object, {0, 0, 0}, {1, 0.6, 0.9}),
             test::box_node(10, "drawer", Role::Carrier, {0.02, -0.02, 0.55}, {0.98, 0.0, 0.85}),
             test::box_node(11, "drawer", Role::Carrier, {0.02, -0.02, 0.15}, {0.98, 0.0, 0.45}),
             test::box_node(20, "knob", Role::Unit, {0.47, -0.05, 0.68}, {0.53, -0.02, 0.72}),
             test::box_node(21, "knob", Role::Unit, {0.47, -0.05, 0.28}, {0.53, -0.02, 0.32})};
  for (Node& n : g.nodes) n.existence = 0.99;
  g.edges = {test::part_edge(10, 3, 0.97), test::part_edge(11, 3, 0.97), test::part_edge(20, 10, 0.31),
             test::part_edge(21, 11, 0.95)};
  const Eigen::Vector3d left(-1.5, -0.3, 0.7);
  g.observations = {test::sighting(20, 0, left, {0.5, -0.035, 0.7}),
                    test::sighting(20, 1, left + Eigen::Vector3d(0, -0.1, 0), {0.5, -0.035, 0.7})};
  if (drawer_face) {
    PointCloud face;
    for (int i = 0; i < 10; ++i)
      for (int k = 0; k < 5; ++k) face.xyz.emplace_back(0.05f + 0.09f * i, -0.01f, 0.57f + 0.06f * k);
    g.nodes[1].point_count = static_cast<std::int64_t>(face.xyz.size());
    g.geometry.push_back({10, face});
    g.observations.push_back(test::sighting(10, 0, {0.5, -1.8, 0.9}, {0.5, -0.01, 0.7}));
  }
  const std::string db = dir.path("k.fsg");
  Store store = Store::open(db, OpenOptions{OpenOptions::Mode::Create});
  store.write_scene_graph(g);
  return db;
}

TEST(Look, NamesTheUndecidedEdgeAndProposesAFrontViewFromANewSide) {
  test::TempDir dir;
  const std::string db = kitchen(dir);
  const LookAnswer a = look(db, "knob <- drawer", {});
  EXPECT_EQ(a.scene, "k");
  EXPECT_EQ(a.rows, 2u);
  EXPECT_EQ(a.undecided_rows, 1u);
  EXPECT_FALSE(a.decided());
  ASSERT_EQ(a.targets.size(), 1u);
  EXPECT_EQ(a.targets[0].id, 20);
  EXPECT_EQ(a.targets[0].why, "edge <-0.31 drawer #10");
  ASSERT_TRUE(a.view);
  EXPECT_LT(a.view->position.y(), -0.05);  // in front of the cabinet
  EXPECT_GT(a.view->front_alignment, 0.5);
  // Its front comes from the cameras that saw it (no points stored), so the
  // front pulls the view toward them and novelty away: > 37 degrees off both sightings.
  EXPECT_GT(a.view->novelty, 0.2);
  // Its drawer stays in the image: the view looks at the centre of knob and
  // drawer (0.96 x 0.05 x 0.30 m) from where their sphere (radius 0.5035 m)
  // fills 80% of the half field of view: 0.5035 / (240/525 x 0.8) = 1.377 m.
  // The cabinet would need 2.04 m, where the 6 cm knob spans under 20 px (up to 1.575 m).
  EXPECT_NEAR((a.view->look_at - Eigen::Vector3d(0.5, -0.025, 0.7)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(a.view->distance, 0.5 * std::sqrt(0.96 * 0.96 + 0.05 * 0.05 + 0.3 * 0.3) / (240.0 / 525.0 * 0.8), 1e-9);
  EXPECT_EQ(a.view->in_view, std::vector<NodeId>{10});
}

// A drawer in doubt is a target, not context: with the knob and its drawer
// both looked at, the cabinet is what stays in the image with them (knob,
// drawer and cabinet fit from 0.7471 / (240/525 x 0.8) = 2.043 m; the
// 0.96 m targets are resolved to the sensor's 3 m).
TEST(Look, ATargetIsNotItsOwnContext) {
  test::TempDir dir;
  const std::string db = kitchen(dir);
  {
    Store store = Store::open(db);
    store.set_existence(10, 0.5, false);
  }
  const LookAnswer a = look(db, "knob <- drawer", {});
  ASSERT_EQ(a.targets.size(), 2u);
  EXPECT_EQ(a.targets[0].id, 20);
  EXPECT_EQ(a.targets[1].id, 10);
  ASSERT_TRUE(a.view) << a.reason;
  EXPECT_EQ(a.view->in_view, std::vector<NodeId>{3});
  EXPECT_NEAR(a.view->distance, 0.5 * std::sqrt(1.0 + 0.65 * 0.65 + 0.81) / (240.0 / 525.0 * 0.8), 1e-9);
}

// The front to face is the carrier's where its stored points give a face
// normal: the drawer's points lie in the plane y = -0.01 and were seen from
// -y, so the view is scored against -y, not the knob's own camera side (-x).
TEST(Look, FacesTheCarriersFrontWhereItsPointsGiveOne) {
  test::TempDir dir;
  const LookAnswer a = look(kitchen(dir, true), "knob <- drawer", {});
  ASSERT_TRUE(a.view);
  const Eigen::Vector3d out = a.view->position - a.view->look_at;
  const Eigen::Vector3d horizontal = Eigen::Vector3d(out.x(), out.y(), 0).normalized();
  EXPECT_NEAR(a.view->front_alignment, horizontal.dot(Eigen::Vector3d(0, -1, 0)), 1e-9);
  EXPECT_GT(a.view->front_alignment, 0.0);
}

TEST(Look, ABarOrATentativeNodeDecidesWhatIsUndecided) {
  test::TempDir dir;
  const std::string db = kitchen(dir);
  LookSettings lenient;
  lenient.decided_probability = 0.3;
  const LookAnswer sure = look(db, "knob <- drawer", {}, lenient);
  EXPECT_TRUE(sure.decided());
  EXPECT_TRUE(sure.targets.empty());
  EXPECT_FALSE(sure.view);
  EXPECT_EQ(sure.reason, "decided: every edge and node of the answer is at p >= 0.30");

  {
    Store store = Store::open(db);
    store.set_existence(21, 0.2, true);
  }
  // The sure knob is now tentative: its row only answers with tentative nodes let in.
  const LookAnswer a = look(db, "knob <- drawer", {}, lenient);
  EXPECT_EQ(a.rows, 1u);
  EXPECT_TRUE(a.decided());
  const LookAnswer b = look(db, "knob <- drawer[bottom]", {}, lenient);
  EXPECT_TRUE(b.used_tentative);
  EXPECT_FALSE(b.decided());
  ASSERT_EQ(b.targets.size(), 1u);
  EXPECT_EQ(b.targets[0].why, "tentative, P(exists) 0.20");
}

TEST(Look, RandomBaselineKeepsTheDistanceAndIsSeeded) {
  test::TempDir dir;
  const std::string db = kitchen(dir);
  LookSettings s;
  s.random_seed = 5;
  const LookAnswer best = look(db, "knob <- drawer", {});
  const LookAnswer r1 = look(db, "knob <- drawer", {}, s);
  const LookAnswer r2 = look(db, "knob <- drawer", {}, s);
  ASSERT_TRUE(best.view && r1.view && r2.view);
  EXPECT_EQ(r1.view->distance, best.view->distance);
  EXPECT_EQ(r1.view->position, r2.view->position);
}

TEST(Look, RefusesWhatItCannotAnswer) {
  test::TempDir dir;
  const std::string db = kitchen(dir);
  EXPECT_THROW(look(db, "count knob", {}), LookError);
  try {
    look(db, "knob <- ", {});
    FAIL() << "a malformed query was taken";
  } catch (const LookError& e) {
    EXPECT_NE(std::string(e.what()).find("^"), std::string::npos) << e.what();  // the caret message
  }
  EXPECT_EQ(look(db, "oven", {}).reason, "the query answers nothing, even with tentative nodes: nothing to look at");
}

TEST(LookCli, JsonAndTextAndErrors) {
  test::TempDir dir;
  const std::string db = kitchen(dir);
  const auto j = nlohmann::json::parse(test::fsg_out("look " + test::quoted(db) + " 'knob <- drawer' --json"));
  EXPECT_EQ(j["decided"], false);
  EXPECT_EQ(j["targets"][0]["id"], 20);
  EXPECT_EQ(j["view"]["frame"], "scene");
  EXPECT_EQ(j["view"]["position"].size(), 3u);
  const std::string text = test::fsg_out("look " + test::quoted(db) + " 'knob <- drawer'");
  // Golden (docs/planning.md shows it): the knob has no stored points, so its front is the
  // side its cameras saw it from, and the view rises 60 degrees for a new direction, its
  // drawer in the image (the default bar: 0.85).
  EXPECT_EQ(text,
            "undecided: 1 of 2 row(s) (an edge or a node below p = 0.85)\n"
            "  look at knob #20: edge <-0.31 drawer #10\n"
            "view from (-0.178, -0.145, 1.892) at (0.500, -0.025, 0.700), 1.38 m (scene frame, +z up)\n"
            "facing the front 1.00, new direction 0.50, unoccluded 100%\n");
  EXPECT_EQ(j["view"]["in_view"], nlohmann::json::array({10}));
  const auto bad = test::run_fsg("look " + test::quoted(db) + " 'knob <-'");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("^"), std::string::npos) << bad.err;
  EXPECT_EQ(test::run_fsg("look " + test::quoted(db) + " knob --decided 2").exit_code, 2);
}

// The REPL's `.look`: the same answer and text as `fsg look`, in the current
// scene, JSON under `.mode json`, a clear error for a malformed query.
TEST(LookRepl, SameAnswerAsTheCli) {
  test::TempDir dir;
  const std::string db = kitchen(dir);
  const std::string cli = test::fsg_out("look " + test::quoted(db) + " 'knob <- drawer'");
  const auto r = test::run_fsg("repl " + test::quoted(db), ".use k\n.look knob <- drawer\n.mode json\n.look knob <- drawer\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.out.substr(0, cli.size()), cli);
  const auto j = nlohmann::json::parse(r.out.substr(cli.size()));
  EXPECT_EQ(j["decided"], false);
  EXPECT_EQ(j["targets"][0]["id"], 20);
  const auto bad = test::run_fsg("repl " + test::quoted(db), ".look knob <-\n.look\n");
  EXPECT_NE(bad.err.find("^"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find(".look QUERY (see docs/planning.md)"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace fsg
