// One hand-made box scene, ingested twice: once from a z-up world, once from
// the same frames in a world tilted 27 degrees (poses and up rotated, as a
// sequence whose world is not gravity-aligned, like RedKitchen). The scene
// frame makes both ingests store the same geometry, so `on` and ordinals give
// the same answers; the tilted world's own axes do not.
#include "ingest/pipeline/ingest_session.h"
#include "query/format.h"
#include "storage/scene_frame.h"
#include "tests/engine/box_scene.h"
#include "tests/test_support.h"

#include "fsg/query.h"

#include <nlohmann/json.hpp>

#include <map>
#include <sstream>

using namespace fsg;
using fsg::test::TempDir;

namespace {

// A cabinet with three touching drawers (each with a handle), a table with a cup.
std::vector<test::SceneBox> hand_made_scene() {
  const auto bx = test::box_from;
  return {
      {"cabinet", Role::Object, -1, bx(0, 0, 0, 0.8, 0.5, 0.9), {150, 40, 40}},
      {"drawer", Role::Carrier, 0, bx(0.05, -0.02, 0.62, 0.75, 0, 0.88), {200, 180, 150}},
      {"drawer", Role::Carrier, 0, bx(0.05, -0.02, 0.34, 0.75, 0, 0.60), {190, 170, 140}},
      {"drawer", Role::Carrier, 0, bx(0.05, -0.02, 0.06, 0.75, 0, 0.32), {180, 160, 130}},
      {"handle", Role::Unit, 1, bx(0.3, -0.05, 0.73, 0.5, -0.02, 0.77), {30, 30, 200}},
      {"handle", Role::Unit, 2, bx(0.3, -0.05, 0.45, 0.5, -0.02, 0.49), {30, 30, 210}},
      {"handle", Role::Unit, 3, bx(0.3, -0.05, 0.17, 0.5, -0.02, 0.21), {30, 30, 220}},
      {"table", Role::Object, -1, bx(1.0, -0.3, 0, 1.6, 0.3, 0.5), {120, 90, 40}},
      {"cup", Role::Object, -1, bx(1.2, -0.15, 0.5, 1.28, -0.07, 0.6), {240, 240, 240}},
  };
}

// A 27 degree tilt about a horizontal axis: the smallest rotation back to +z undoes it exactly.
const Eigen::Quaterniond kTilt(Eigen::AngleAxisd(27.0 * M_PI / 180.0, Eigen::Vector3d(1, 1, 0).normalized()));

std::string ingest(const std::string& path, const Eigen::Quaterniond& world_from_z_up) {
  const auto K = test::box_camera(320, 240);
  Store store = Store::open(path, OpenOptions{OpenOptions::Mode::Create});
  SequenceInfo info;
  info.name = "hand-made";
  info.intrinsics = K;
  info.up = world_from_z_up * Eigen::Vector3d::UnitZ();
  IngestOptions o;
  o.scene_name = "hand-made";
  o.sequence_path = "hand-made";
  IngestSession session(store, info, o);
  for (int t = 0; t < 12; ++t) {
    // Everything in view in every frame, looking 25 degrees down at the table top.
    Eigen::Matrix4d pose = test::camera_looking_along_y(Eigen::Vector3d(0.6 + 0.03 * t, -2.0, 1.5));
    pose.topLeftCorner<3, 3>() =
        Eigen::AngleAxisd(-25.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix() * pose.topLeftCorner<3, 3>();
    Frame f = test::render(hand_made_scene(), K, pose, t);
    f.camera_to_world = rotation_transform(world_from_z_up) * f.camera_to_world;  // the same view, in that world
    session.feed(f);
  }
  session.finish();
  return path;
}

// label -> centroids of the rows, for comparing two scenes by content.
std::multimap<std::string, Eigen::Vector3d> answers(const std::string& db, const std::string& query) {
  fsg::ql::Connection c = fsg::ql::Database::open(db).connect();
  const fsg::ql::Result r = c.execute(query);
  EXPECT_TRUE(r.ok()) << r.error();
  std::multimap<std::string, Eigen::Vector3d> out;
  for (const fsg::ql::Row& row : r.rows()) out.emplace(row.label, row.centroid);
  return out;
}

}  // namespace

TEST(TiltedScene, OnAndOrdinalsAnswerTheSameAsInTheZUpCopy) {
  TempDir tmp;
  const std::string upright = ingest(tmp.path("upright.fsg"), Eigen::Quaterniond::Identity());
  const std::string tilted = ingest(tmp.path("tilted.fsg"), kTilt);
  if (std::getenv("KEEP")) std::system(("cp " + upright + " " + tilted + " /tmp/").c_str());
  {
    Store s = Store::open(tilted, OpenOptions{OpenOptions::Mode::ReadOnly});
    const Scene scene = s.get_scene("hand-made");
    EXPECT_EQ(scene.up, Eigen::Vector3d::UnitZ());
    EXPECT_LT((scene.world_to_scene * kTilt).vec().norm(), 1e-12);
  }
  // What each query must answer (centroid heights in the z-up copy).
  const std::vector<std::tuple<std::string, std::string, double>> expected = {
      {"cup on table", "cup", 0.55},
      {"drawer[1] <- cabinet", "drawer", 0.75},
      {"drawer[top] <- cabinet", "drawer", 0.75},
      {"drawer[2] <- cabinet", "drawer", 0.47},
      {"drawer[row 3] <- cabinet", "drawer", 0.19},
      {"handle[bottom] <<- cabinet", "handle", 0.19},
      {"handle <- drawer[2 from top] <- cabinet", "handle", 0.47},
  };
  for (const auto& [query, label, z] : expected) {
    const auto a = answers(upright, query), b = answers(tilted, query);
    ASSERT_EQ(a.size(), 1u) << query;
    ASSERT_EQ(b.size(), 1u) << query << " (tilted copy)";
    EXPECT_EQ(a.begin()->first, label) << query;
    EXPECT_NEAR(a.begin()->second.z(), z, 0.03) << query;
    EXPECT_EQ(b.begin()->first, label) << query;
    EXPECT_LT((a.begin()->second - b.begin()->second).norm(), 1e-6) << query << ": the tilted copy's answer differs";
  }
  // In the tilted world's own axes (what was stored before the scene frame)
  // the cup's box is not on the table's.
  {
    Store s = Store::open(tilted, OpenOptions{OpenOptions::Mode::ReadOnly});
    SceneGraph world = s.read_scene_graph(s.get_scene("hand-made").id, false);
    scene_to_world(world);
    Store w = Store::open(tmp.path("world.fsg"), OpenOptions{OpenOptions::Mode::Create});
    w.write_scene_graph(world);
  }
  EXPECT_TRUE(answers(tmp.path("world.fsg"), "cup on table").empty());
}

TEST(TiltedScene, ExportInTheWorldFrameAndImportItBack) {
  TempDir tmp;
  const std::string tilted = ingest(tmp.path("tilted.fsg"), kTilt);
  const std::string out = tmp.path("world.json");
  const auto e = test::run_fsg("export '" + tilted + "' --frame world -o '" + out + "'");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const auto doc = nlohmann::json::parse(test::read_text(out))["scenes"][0];
  EXPECT_EQ(doc["frame"], "world");
  const Eigen::Vector3d world_up = kTilt * Eigen::Vector3d::UnitZ();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(doc["up"][k].get<double>(), world_up[k], 1e-12);
  // Re-imported, the scene is back in its gravity-aligned frame with the same boxes.
  ASSERT_EQ(test::run_fsg("import '" + tmp.path("again.fsg") + "' '" + out + "'").exit_code, 0);
  Store a = Store::open(tilted, OpenOptions{OpenOptions::Mode::ReadOnly});
  Store b = Store::open(tmp.path("again.fsg"), OpenOptions{OpenOptions::Mode::ReadOnly});
  const auto na = a.nodes(a.get_scene("hand-made").id), nb = b.nodes(b.get_scene("hand-made").id);
  ASSERT_EQ(na.size(), nb.size());
  for (std::size_t i = 0; i < na.size(); ++i) {
    EXPECT_LT((na[i].centroid - nb[i].centroid).norm(), 1e-9) << na[i].label;
    EXPECT_LT((na[i].box.min - nb[i].box.min).norm(), 1e-9) << na[i].label;
    EXPECT_LT((na[i].box.max - nb[i].box.max).norm(), 1e-9) << na[i].label;
  }
  EXPECT_EQ(b.get_scene("hand-made").up, Eigen::Vector3d::UnitZ());
  // PLY in the world frame: each point where the tilted world has it.
  auto first_vertex = [&](const std::string& frame) {
    const std::string ply = test::fsg_out("export '" + tilted + "' --format ply --frame " + frame);
    std::istringstream in(ply.substr(ply.find("end_header\n") + 11));
    Eigen::Vector3d v;
    in >> v.x() >> v.y() >> v.z();
    return v;
  };
  EXPECT_LT((first_vertex("world") - kTilt * first_vertex("scene")).norm(), 1e-5);
  const auto bad = test::run_fsg("export '" + tilted + "' --frame camera");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("unknown --frame 'camera' (expected scene or world)"), std::string::npos) << bad.err;
}

TEST(TiltedScene, QueryGivesRowsInTheWorldFrameWhenAsked) {
  TempDir tmp;
  const std::string tilted = ingest(tmp.path("tilted.fsg"), kTilt);
  const auto scene = nlohmann::json::parse(test::fsg_out("query '" + tilted + "' 'cup on table' --json"));
  const auto world = nlohmann::json::parse(test::fsg_out("query '" + tilted + "' 'cup on table' --json --frame world"));
  ASSERT_EQ(scene["rows"].size(), 1u);
  ASSERT_EQ(world["rows"].size(), 1u);
  EXPECT_EQ(scene["frame"], "scene");
  EXPECT_EQ(world["frame"], "world");
  auto vec = [](const nlohmann::json& v) { return Eigen::Vector3d(v[0].get<double>(), v[1].get<double>(), v[2].get<double>()); };
  // The same row, its centroid rotated back into the tilted world.
  EXPECT_EQ(scene["rows"][0]["id"], world["rows"][0]["id"]);
  EXPECT_LT((vec(world["rows"][0]["centroid"]) - kTilt * vec(scene["rows"][0]["centroid"])).norm(), 1e-9);
  EXPECT_LT((vec(world["rows"][0]["approach"]["up"]) - kTilt * Eigen::Vector3d::UnitZ()).norm(), 1e-9);
  const auto bad = test::run_fsg("query '" + tilted + "' cup --frame camera");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, "fsg query: unknown --frame 'camera' (expected scene or world)\n");
}
