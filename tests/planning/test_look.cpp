// `look`: which nodes of an answer are undecided, and the view proposed for
// them, on a store built here; and `fsg look`'s output and refusals.
#include "planning/look.h"
#include "planning/look_camera.h"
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
// cabinet_votes: the cabinet's stored label votes (its label stays "cabinet").
SceneGraph kitchen_graph(bool drawer_face = false, const LabelVotes& cabinet_votes = {}) {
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
  if (!cabinet_votes.empty()) g.label_votes = {{3, cabinet_votes}};
  return g;
}

std::string write(const test::TempDir& dir, const SceneGraph& g) {
  const std::string db = dir.path("k.fsg");
  Store store = Store::open(db, OpenOptions{OpenOptions::Mode::Create});
  store.write_scene_graph(g);
  return db;
}

std::string kitchen(const test::TempDir& dir, bool drawer_face = false, const LabelVotes& cabinet_votes = {}) {
  return write(dir, kitchen_graph(drawer_face, cabinet_votes));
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

// The cameras bound where a camera may stand: walls are not stored, so a
// pose beyond the stored boxes and the cameras that made them may be behind
// one. The drawer's face says -y, and every camera stood at y >= -0.5 (the
// knob's two at x -1.5, the drawer's at (0.5, -0.5, 0.9)): the head-on view
// from 1.377 m (y -1.4) is beyond that, so the view stays within y -0.5 ..
// 0.6 and x -1.5 .. 1, turned off the front (at 60 degrees up, 0.69 m out
// horizontally, at least 46 degrees off it: front alignment <= 0.475 / 0.69).
TEST(Look, StaysWithinTheStoredBoxesAndTheCamerasThatMadeThem) {
  SceneGraph g = kitchen_graph(true);
  ASSERT_EQ(g.observations.back().node_id, 10);
  g.observations.back() = test::sighting(10, 0, {0.5, -0.5, 0.9}, {0.5, -0.01, 0.7});
  test::TempDir dir;
  const LookAnswer a = look(write(dir, g), "knob <- drawer", {});
  ASSERT_TRUE(a.view) << a.reason;
  EXPECT_GE(a.view->position.y(), -0.5);
  EXPECT_LE(a.view->position.y(), 0.6);
  EXPECT_GE(a.view->position.x(), -1.5);
  EXPECT_LE(a.view->position.x(), 1.0);
  EXPECT_LT(a.view->position.y(), -0.05);  // still in front of the cabinet
  EXPECT_GT(a.view->front_alignment, 0.0);
  EXPECT_LE(a.view->front_alignment, 0.475 / (a.view->distance * 0.5) + 1e-9);
}

// The knob's fused box is 18 cm wide (a bled mask's carrier points), but its
// three detections' 2D boxes say 7 cm: 9, 9.2 and 25 px (one bled) wide, at
// ranges 2.0175, 2.0330 and 2.0068 m from their cameras, with the focal
// length of a 320 px wide image (a cabinet's box reaching x = 320: 320 x
// 525 / 640 = 262.5 px): 0.0692, 0.0713 and 0.1911 m, lower quartile (of 3:
// the smallest) 0.0692. The knob is then resolved (20 px) up to 525 x 0.0692
// / 20 = 1.816 m: the drawer stays in view (from 1.377 m), the cabinet
// (2.043 m) does not. By the box's 18 cm, up to the sensor's 3 m, the
// cabinet would stay in view too.
TEST(Look, ResolvesAUnitByItsDetectionsNotItsBloatedBox) {
  // The kitchen with the knob's box 18 cm wide and its sightings' 2D boxes
  // (width, height in px; 0 x 0: none), and a sighting of the cabinet whose
  // box reaches the image's right border.
  const auto bled_kitchen = [](const std::vector<std::pair<double, double>>& boxes) {
    SceneGraph g = kitchen_graph();
    for (Node& n : g.nodes)
      if (n.id == 20) n.box = Box3::from_min_max({0.41, -0.05, 0.68}, {0.59, -0.02, 0.72});
    g.observations.clear();
    const std::vector<Eigen::Vector3d> cameras{{-1.5, -0.3, 0.7}, {-1.5, -0.4, 0.7}, {-1.5, -0.2, 0.7}};
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      Observation o = test::sighting(20, static_cast<FrameIndex>(i), cameras[i], {0.5, -0.035, 0.7});
      o.box2d = {100, 100, 100 + boxes[i].first, 100 + boxes[i].second};
      g.observations.push_back(o);
    }
    Observation cabinet = test::sighting(3, 0, {0.5, -0.4, 1.2}, {0.5, 0.3, 0.45});
    cabinet.box2d = {0, 20, 320, 240};
    g.observations.push_back(cabinet);
    return g;
  };
  test::TempDir dir;
  const std::string db = write(dir, bled_kitchen({{9, 4}, {9.2, 5}, {25, 6}}));
  const LookAnswer a = look(db, "knob <- drawer", {});
  ASSERT_TRUE(a.view) << a.reason;
  EXPECT_EQ(a.view->in_view, std::vector<NodeId>{10});
  EXPECT_NEAR(a.view->distance, 0.5 * std::sqrt(0.96 * 0.96 + 0.05 * 0.05 + 0.3 * 0.3) / (240.0 / 525.0 * 0.8), 1e-9);
  // The quartile is the first sighting's 9 px at 2.0175 m: a bound that
  // resolves it only to 1.37 m (< 1.377) drops the drawer, to 1.38 m keeps it.
  const double quartile = 9 * std::sqrt(4 + 0.265 * 0.265) / 262.5;
  LookSettings fine;
  fine.views.min_target_pixels = 525 * quartile / 1.37;
  ASSERT_TRUE(look(db, "knob <- drawer", {}, fine).view);
  EXPECT_TRUE(look(db, "knob <- drawer", {}, fine).view->in_view.empty());
  fine.views.min_target_pixels = 525 * quartile / 1.38;
  EXPECT_EQ(look(db, "knob <- drawer", {}, fine).view->in_view, std::vector<NodeId>{10});
  // Without 2D boxes the fused box rules: knob, drawer and cabinet in view.
  test::TempDir bare;
  const LookAnswer b = look(write(bare, bled_kitchen({{0, 0}, {0, 0}, {0, 0}})), "knob <- drawer", {});
  ASSERT_TRUE(b.view) << b.reason;
  EXPECT_EQ(b.view->in_view, (std::vector<NodeId>{10, 3}));
}

// A drawer in doubt is a target, not context: with the knob and its drawer
// both looked at, the cabinet is what may stay in the image with them (knob,
// drawer and cabinet fit from 0.7471 / (240/525 x 0.8) = 2.043 m) where the
// camera resolves every target there: at 10 px for a side (the 6 cm knob up
// to 3.15 m, the sensor's 3 m). At the default 20 px the knob is resolved
// only up to 1.575 m, so the cabinet is dropped and knob and drawer are seen
// alone from 1.377 m: nothing is listed as kept (the drawer is no context).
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
  EXPECT_TRUE(a.view->in_view.empty());
  EXPECT_NEAR(a.view->distance, 0.5 * std::sqrt(0.96 * 0.96 + 0.05 * 0.05 + 0.3 * 0.3) / (240.0 / 525.0 * 0.8), 1e-9);
  LookSettings coarse;
  coarse.views.min_target_pixels = 10;
  const LookAnswer c = look(db, "knob <- drawer", {}, coarse);
  ASSERT_EQ(c.targets.size(), 2u);
  ASSERT_TRUE(c.view) << c.reason;
  EXPECT_EQ(c.view->in_view, std::vector<NodeId>{3});
  EXPECT_NEAR(c.view->distance, 0.5 * std::sqrt(1.0 + 0.65 * 0.65 + 0.81) / (240.0 / 525.0 * 0.8), 1e-9);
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
  EXPECT_EQ(sure.reason, "decided: every edge, node and label match of the answer is at p >= 0.30");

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

// A node matched by its label votes is a label the map is unsure of: the
// cabinet seen 3.0 as "cabinet" and 2.0 as "oven" answers `oven` at label
// score 0.40, below the bar, so every row through it is undecided, with the
// cabinet as the target; at 9.0 of 10.0 votes (0.90) the label is decided and
// only the knob's edge is not. The bar applies to the label score as to the
// edges: at 0.3 the same 0.40 passes. (Both targets in one view needs the 1 m
// cabinet in the image, from 2.04 m, where the 6 cm knob spans 15 px: a
// 10 px camera bound keeps both; at the default 20 px look falls back to
// the first target, the cabinet, alone.)
TEST(Look, ALabelMatchedByVotesBelowTheBarIsUndecided) {
  test::TempDir dir;
  {
    const std::string db = kitchen(dir, false, {{"cabinet", 3.0}, {"oven", 2.0}});
    const LookAnswer first = look(db, "knob <- drawer <- oven", {});
    EXPECT_EQ(first.undecided_rows, 2u);
    ASSERT_EQ(first.targets.size(), 1u);
    EXPECT_EQ(first.targets[0].id, 3);
    ASSERT_TRUE(first.view) << first.reason;
    LookSettings coarse;
    coarse.views.min_target_pixels = 10;
    const LookAnswer a = look(db, "knob <- drawer <- oven", {}, coarse);
    EXPECT_EQ(a.rows, 2u);
    EXPECT_EQ(a.undecided_rows, 2u);
    ASSERT_EQ(a.targets.size(), 2u);
    // The sure knob's row ranks first (its edge 0.95 against 0.31): its only
    // doubt is the cabinet's label; the other row's is the knob's edge.
    EXPECT_EQ(a.targets[0].id, 3);
    EXPECT_EQ(a.targets[0].why, "label from votes 0.40");
    EXPECT_EQ(a.targets[1].id, 20);
    EXPECT_EQ(a.targets[1].why, "edge <-0.31 drawer #10");
    LookSettings lenient;
    lenient.decided_probability = 0.3;
    EXPECT_TRUE(look(db, "knob <- drawer <- oven", {}, lenient).decided());
    // Its own label matches at 1: decided as before.
    EXPECT_TRUE(look(db, "knob <- drawer <- cabinet", {}, lenient).decided());
  }
  {
    // Its own label matched at the label library's is-a score (furniture:
    // 0.80, below the bar) is not a doubt: only the knob's edge is.
    test::TempDir own;
    const LookAnswer f = look(kitchen(own), "knob <- drawer <- furniture", {});
    EXPECT_EQ(f.rows, 2u);
    EXPECT_EQ(f.undecided_rows, 1u);
    ASSERT_EQ(f.targets.size(), 1u);
    EXPECT_EQ(f.targets[0].id, 20);
  }
  test::TempDir other;
  const std::string db = kitchen(other, false, {{"cabinet", 1.0}, {"oven", 9.0}});
  const LookAnswer a = look(db, "knob <- drawer <- oven", {});
  EXPECT_EQ(a.undecided_rows, 1u);
  ASSERT_EQ(a.targets.size(), 1u);
  EXPECT_EQ(a.targets[0].id, 20);
}

// An answer that would change were a tentative node real is right less often
// than the bar says when that node's P(exists) is above 1 - bar: at bar 0.3
// the knob row is decided, but a tentative second knob at 0.71 would add a
// row (0.71 > 0.70): undecided, that knob the target. At 0.70 it is not.
TEST(Look, ATentativeNodeThatWouldAnswerAboveOneMinusTheBarIsADoubt) {
  test::TempDir dir;
  const std::string db = kitchen(dir);
  LookSettings lenient;
  lenient.decided_probability = 0.3;
  {
    Store store = Store::open(db);
    store.set_existence(21, 0.71, true);
  }
  const LookAnswer a = look(db, "knob <- drawer", {}, lenient);
  EXPECT_EQ(a.rows, 1u);
  EXPECT_EQ(a.undecided_rows, 0u);
  EXPECT_EQ(a.tentative_rows, 1u);
  EXPECT_FALSE(a.used_tentative);
  EXPECT_FALSE(a.decided());
  ASSERT_EQ(a.targets.size(), 1u);
  EXPECT_EQ(a.targets[0].id, 21);
  EXPECT_EQ(a.targets[0].why, "tentative, P(exists) 0.71, would answer");
  EXPECT_TRUE(a.view);
  // Asked with tentative nodes in, the knob is a row of the answer, judged as one.
  ql::QueryOptions with_tentative;
  with_tentative.include_tentative = true;
  const LookAnswer all = look(db, "knob <- drawer", with_tentative, lenient);
  EXPECT_EQ(all.rows, 2u);
  EXPECT_EQ(all.tentative_rows, 0u);
  EXPECT_EQ(all.undecided_rows, 1u);  // the tentative knob's own row
  {
    Store store = Store::open(db);
    store.set_existence(21, 0.70, true);
  }
  const LookAnswer b = look(db, "knob <- drawer", {}, lenient);
  EXPECT_EQ(b.tentative_rows, 0u);
  EXPECT_TRUE(b.decided());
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
            "undecided: 1 of 2 row(s) (an edge, a node or a label match below p = 0.85)\n"
            "  look at knob #20: edge <-0.31 drawer #10\n"
            "view from (-0.178, -0.145, 1.892) at (0.500, -0.025, 0.700), 1.38 m (scene frame, +z up)\n"
            "facing the front 1.00, new direction 0.50, unoccluded 100%\n");
  EXPECT_EQ(j["view"]["in_view"], nlohmann::json::array({10}));
  // --camera: the camera that will take the view. The simulator's 320 x 240
  // at 262.5 px resolves the knob's 20 px at half the distance: the same
  // drawer cannot stay in view, so the view comes nearer, with the knob alone.
  const auto half = nlohmann::json::parse(
      test::fsg_out("look " + test::quoted(db) + " 'knob <- drawer' --camera 320x240@262.5 --json"));
  EXPECT_EQ(half["view"]["in_view"], nlohmann::json::array());
  EXPECT_LT(half["view"]["distance"].get<double>(), j["view"]["distance"].get<double>() / 2);
  // Without @F the default field of view: the same view as 320x240@262.5.
  EXPECT_EQ(nlohmann::json::parse(test::fsg_out("look " + test::quoted(db) + " 'knob <- drawer' --camera 320x240 --json")),
            half);
  // The default camera written out is the default.
  EXPECT_EQ(nlohmann::json::parse(test::fsg_out("look " + test::quoted(db) + " 'knob <- drawer' --camera 640x480@525 --json")),
            j);
  for (const auto& [value, message] : std::vector<std::pair<std::string, std::string>>{
           {"0x240", "width 0 is not a whole number in [1, 65536] pixels (in '0x240')"},
           {"320x-240", "height -240 is not a whole number in [1, 65536] pixels (in '320x-240')"},
           {"100000x240", "width 100000 is not a whole number in [1, 65536] pixels (in '100000x240')"},
           {"320x240@0", "focal length 0 is outside [1, 10000000] pixels (in '320x240@0')"},
           {"320x240@1e9", "focal length 1000000000 is outside [1, 10000000] pixels (in '320x240@1e9')"},
           {"320x240@nan", "expected WxH or WxH@FOCAL in pixels (e.g. 320x240@262.5), got '320x240@nan'"},
           {"320", "expected WxH or WxH@FOCAL in pixels (e.g. 320x240@262.5), got '320'"},
           {"320x240@", "expected WxH or WxH@FOCAL in pixels (e.g. 320x240@262.5), got '320x240@'"}}) {
    const auto r = test::run_fsg("look " + test::quoted(db) + " knob --camera " + test::quoted(value));
    EXPECT_EQ(r.exit_code, 2) << value;
    EXPECT_NE(r.err.find("fsg look: --camera: " + message), std::string::npos) << r.err;
  }
  EXPECT_EQ(j["tentative_rows"], 0);
  {
    Store store = Store::open(db);
    store.set_existence(21, 0.2, true);
  }
  // The tentative second knob (0.20 > 1 - 0.85) would add a row: said, and a target.
  const auto t = nlohmann::json::parse(test::fsg_out("look " + test::quoted(db) + " 'knob <- drawer' --json"));
  EXPECT_EQ(t["tentative_rows"], 1);
  EXPECT_EQ(test::fsg_out("look " + test::quoted(db) + " 'knob <- drawer'").substr(0, 188),
            "undecided: 1 of 1 row(s) (an edge, a node or a label match below p = 0.85)\n"
            "  and 1 row(s) more were a tentative node real (P(exists) above 0.15)\n"
            "  look at knob #20: edge <-0.31 drawer #10\n");
  const auto bad = test::run_fsg("look " + test::quoted(db) + " 'knob <-'");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("^"), std::string::npos) << bad.err;
  EXPECT_EQ(test::run_fsg("look " + test::quoted(db) + " knob --decided 2").exit_code, 2);
}

// The C++ entry point refuses an absurd camera set in its settings, with the
// same words as the CLI.
TEST(Look, RefusesAnAbsurdCamera) {
  test::TempDir dir;
  const std::string db = kitchen(dir);
  LookSettings settings;
  settings.views.focal_px = -5;
  try {
    look(db, "knob <- drawer", ql::QueryOptions{}, settings);
    FAIL() << "a negative focal length was accepted";
  } catch (const LookError& e) {
    EXPECT_STREQ(e.what(), "look: the camera: focal length -5 is outside [1, 10000000] pixels");
  }
  ViewPlannerSettings s;
  set_look_camera(s, "320x240", "camera");
  EXPECT_EQ(look_camera_text(s), "320x240@262.5");
  set_look_camera(s, "1280x720@1000", "camera");
  EXPECT_EQ(look_camera_text(s), "1280x720@1000");
  EXPECT_THROW(set_look_camera(s, "1280x720@ 1000", "camera"), LookError);
  EXPECT_EQ(look_camera_text(s), "1280x720@1000");  // unchanged by a refused value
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
