// The gravity-aligned scene frame (storage/scene_frame.h): the rotation rule,
// moving graphs between the world and the scene frame, the schema migration
// that gives old scenes the identity, and the JSON "world" frame.
#include "storage/interchange/graph_json.h"
#include "storage/scene_frame.h"
#include "storage/store.h"
#include "tests/test_support.h"

#include <nlohmann/json.hpp>

#include <cmath>

using namespace fsg;
using fsg::test::TempDir;

namespace {

// RedKitchen's up: minus its gravity-direction.txt, about 27 degrees from +z.
const Eigen::Vector3d kRedKitchenUp = Eigen::Vector3d(0.008874603550, -0.904425621, -0.426539183).normalized();

void expect_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol, const std::string& what) {
  EXPECT_LT((a - b).norm(), tol) << what << ": (" << a.transpose() << ") vs (" << b.transpose() << ")";
}

SceneGraph tilted_graph() {
  SceneGraph g;
  g.scene.name = "tilted";
  g.scene.up = kRedKitchenUp;
  ReferenceView v;
  v.kind = ReferenceView::Kind::CameraPose;
  v.camera_to_world.topRightCorner<3, 1>() = Eigen::Vector3d(0.5, -0.2, 1.0);
  g.scene.reference_view = v;
  Node a;
  a.id = 1, a.label = "cup", a.box = {{-0.8, -0.2, 1.9}, {-0.7, -0.1, 2.0}}, a.centroid = a.box.center();
  Node b;
  b.id = 2, b.label = "table";
  OrientedBox ob;
  ob.center = {-0.81, 0.01, 1.80};
  ob.half_extents = {0.6, 0.6, 0.022};
  ob.rotation = gravity_alignment(kRedKitchenUp).conjugate();  // level in the gravity frame
  b.oriented_box = ob;
  for (int k = 0; k < 8; ++k) {  // its box in the tilted world: the bounds of the corners
    const Eigen::Vector3d s((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
    b.box.extend(ob.center + ob.rotation * s.cwiseProduct(ob.half_extents));
  }
  b.centroid = ob.center;
  g.nodes = {a, b};
  PointCloud pc;
  pc.xyz = {{-0.75f, -0.15f, 1.95f}};
  g.geometry.emplace_back(1, pc);
  Observation o;
  o.node_id = 1, o.frame = 0, o.camera_position = {0.5, -0.2, 1.0}, o.view_direction = Eigen::Vector3d(-1, 0, 1).normalized();
  g.observations = {o};
  return g;
}

}  // namespace

TEST(SceneFrame, GravityAlignmentIsTheSmallestRotationToPlusZ) {
  // Identity exactly when up is +z (any length).
  EXPECT_EQ(gravity_alignment({0, 0, 1}).coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_EQ(gravity_alignment({0, 0, 2.5}).coeffs(), Eigen::Quaterniond::Identity().coeffs());
  const Eigen::Quaterniond q = gravity_alignment(kRedKitchenUp);
  expect_near(q * kRedKitchenUp, Eigen::Vector3d::UnitZ(), 1e-12, "up goes to +z");
  // Smallest: the axis is horizontal in both frames (normal to up and to +z),
  // the angle is the angle between them (27.2 degrees for RedKitchen).
  const Eigen::AngleAxisd aa(q);
  EXPECT_NEAR(aa.axis().dot(kRedKitchenUp), 0.0, 1e-12);
  EXPECT_NEAR(aa.axis().z(), 0.0, 1e-12);
  EXPECT_NEAR(aa.angle(), std::acos(kRedKitchenUp.z()), 1e-12);
  EXPECT_NEAR(aa.angle() * 180 / M_PI, 115.25, 0.01);  // this world's up points down-ish along -y/-z
  // Up = -z: the half turn about +x, by definition.
  const Eigen::Quaterniond flip = gravity_alignment({0, 0, -1});
  expect_near(flip * Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::UnitZ(), 1e-12, "-z");
  expect_near(flip * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX(), 1e-12, "x stays");
  // A pure tilt about a horizontal axis is undone exactly (no yaw is added).
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.47, Eigen::Vector3d(1, 2, 0).normalized()));
  EXPECT_LT((gravity_alignment(tilt * Eigen::Vector3d::UnitZ()) * tilt).vec().norm(), 1e-12);
}

TEST(SceneFrame, RotatesEveryGeometricFieldAndComesBack) {
  const SceneGraph world = tilted_graph();
  SceneGraph g = world;
  align_to_gravity(g);
  const Eigen::Quaterniond q = gravity_alignment(kRedKitchenUp);
  EXPECT_EQ(g.scene.up, Eigen::Vector3d::UnitZ());
  EXPECT_LT((g.scene.world_to_scene.coeffs() - q.coeffs()).norm(), 1e-15);
  expect_near(g.nodes[0].centroid, q * world.nodes[0].centroid, 1e-15, "centroid");
  expect_near(g.geometry[0].second.xyz[0].cast<double>(), q * world.geometry[0].second.xyz[0].cast<double>(), 1e-6,
              "points");
  expect_near(g.observations[0].camera_position, q * world.observations[0].camera_position, 1e-15, "camera");
  expect_near(g.observations[0].view_direction, q * world.observations[0].view_direction, 1e-15, "view");
  expect_near(g.scene.reference_view->camera_to_world.topRightCorner<3, 1>(), q * Eigen::Vector3d(0.5, -0.2, 1.0),
              1e-15, "reference view");
  // The table was level in the gravity frame: its box there is exact (1.2 x 1.2 x 0.044 m)
  // and its oriented box is gone; in the tilted world its box was bloated.
  EXPECT_FALSE(g.nodes[1].oriented_box);
  expect_near(g.nodes[1].box.extent(), Eigen::Vector3d(1.2, 1.2, 0.044), 1e-12, "level table");
  EXPECT_GT(world.nodes[1].box.extent().minCoeff(), 0.4);
  // The cup had no oriented box: it gets one (its tilted box), and bounds that contain it.
  ASSERT_TRUE(g.nodes[0].oriented_box);
  EXPECT_GT(g.nodes[0].box.volume(), world.nodes[0].box.volume());

  // Back to the world frame: the same geometry, no rotation left.
  SceneGraph back = g;
  scene_to_world(back);
  EXPECT_EQ(back.scene.world_to_scene.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  expect_near(back.scene.up, kRedKitchenUp, 1e-12, "up");
  expect_near(back.nodes[0].centroid, world.nodes[0].centroid, 1e-12, "centroid back");
  expect_near(back.nodes[1].centroid, world.nodes[1].centroid, 1e-12, "table back");
  expect_near(back.nodes[1].box.min, world.nodes[1].box.min, 1e-12, "table box back");
  expect_near(back.observations[0].camera_position, world.observations[0].camera_position, 1e-12, "camera back");

  // An aligned scene is left alone.
  SceneGraph again = g;
  align_to_gravity(again);
  EXPECT_EQ(again.nodes[0].box, g.nodes[0].box);
  EXPECT_EQ(again.scene.world_to_scene.coeffs(), g.scene.world_to_scene.coeffs());
}

TEST(SceneFrame, StoreKeepsTheRotationAndOldScenesGetTheIdentity) {
  TempDir tmp;
  const std::string path = tmp.path("v2.fsg");
  test::write_old_database(path, 2,
                           {"INSERT INTO scenes(name, up_x, up_y, up_z) VALUES ('legacy', 0.0089, -0.9044, -0.4265)"});
  Store s = Store::open(path);
  EXPECT_EQ(s.schema_version(), 7);
  const Scene legacy = s.get_scene("legacy");
  EXPECT_EQ(legacy.world_to_scene.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_EQ(legacy.up, Eigen::Vector3d(0.0089, -0.9044, -0.4265));  // kept as it was

  SceneGraph g = tilted_graph();
  align_to_gravity(g);
  const SceneId id = s.write_scene_graph(g);
  const Scene back = s.find_scene(id).value();
  EXPECT_EQ(back.world_to_scene.coeffs(), g.scene.world_to_scene.coeffs());
  EXPECT_EQ(back.up, Eigen::Vector3d::UnitZ());
  Scene bad = back;
  bad.world_to_scene = Eigen::Quaterniond(2, 0, 0, 0);
  try {
    s.update_scene(bad);
    FAIL() << "a non-unit rotation was stored";
  } catch (const StoreError& e) {
    EXPECT_STREQ(e.what(), "scene 'tilted' has a world-to-scene rotation that is not a unit quaternion");
  }
}

TEST(SceneFrame, JsonWritesTheWorldFrameAndReadsItBackIntoTheSceneFrame) {
  SceneGraph g = tilted_graph();
  align_to_gravity(g);
  // Scene frame: exact round trip, rotation included.
  const std::string scene_text = write_graph_json({g}, true);
  EXPECT_NE(scene_text.find("\"world_to_scene_wxyz\""), std::string::npos);
  EXPECT_EQ(scene_text.find("\"frame\": \"world\""), std::string::npos);
  const auto parsed = read_graph_json(scene_text, "s.json");
  EXPECT_EQ(write_graph_json(parsed, true), scene_text);
  EXPECT_EQ(parsed[0].scene, g.scene);

  // World frame: the file holds world coordinates and says so...
  const std::string world_text = write_graph_json({g}, true, GeometryFrame::World);
  EXPECT_NE(world_text.find("\"frame\": \"world\""), std::string::npos);
  const SceneGraph world = tilted_graph();
  const auto as_written = nlohmann::json::parse(world_text)["scenes"][0];
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(as_written["up"][k].get<double>(), kRedKitchenUp[k], 1e-12);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(as_written["nodes"][0]["centroid"][k].get<double>(), world.nodes[0].centroid[k], 1e-12);
  // ...and reads back into the scene frame it was stored in.
  const SceneGraph r = read_graph_json(world_text, "w.json").at(0);
  EXPECT_EQ(r.scene.up, Eigen::Vector3d::UnitZ());
  EXPECT_LT((r.scene.world_to_scene.coeffs() - g.scene.world_to_scene.coeffs()).norm(), 1e-15);
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    expect_near(r.nodes[i].centroid, g.nodes[i].centroid, 1e-12, "centroid");
    expect_near(r.nodes[i].box.min, g.nodes[i].box.min, 1e-12, "box min");
    expect_near(r.nodes[i].box.max, g.nodes[i].box.max, 1e-12, "box max");
  }

  // Bad rotations and frames are named.
  const std::string bad =
      test::with_replaced(scene_text, "\"world_to_scene_wxyz\"", "\"world_to_scene_wxyz\": [2, 0, 0, 0], \"x\"");
  EXPECT_EQ(test::graph_json_error(bad, "x.json"),
            "x.json: scenes[0].world_to_scene_wxyz: is not a unit quaternion (norm 2)");
  const std::string frame = test::with_replaced(world_text, "\"frame\": \"world\"", "\"frame\": \"camera\"");
  EXPECT_EQ(test::graph_json_error(frame, "x.json"),
            "x.json: scenes[0].frame: unknown frame 'camera' (expected scene or world)");
}

// Issue 20 item 25: a node's box after a rotation is the bounds of its
// rotated oriented box, R = q * obb.rotation (not its transpose). About a
// horizontal axis alone R and R^T give the same bounds; with yaw and tilt
// together they do not. Bounds by hand: half extents |R| h.
TEST(SceneFrame, AYawedAndTiltedOrientedBoxGetsTheBoundsOfItsRotation) {
  SceneGraph g;
  g.scene.name = "yaw";
  Node n;
  n.id = 1, n.label = "box";
  OrientedBox ob;
  ob.center = {1.0, 2.0, 0.5};
  ob.half_extents = {0.5, 0.2, 0.1};
  ob.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitX()));
  n.oriented_box = ob;
  n.box = {{0, 0, 0}, {2, 3, 1}};
  n.centroid = ob.center;
  g.nodes = {n};
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.25, Eigen::Vector3d(0.3, -0.4, 1.0).normalized()));
  rotate_scene_graph(g, q);
  const Eigen::Matrix3d r = (q * ob.rotation).toRotationMatrix();
  const Eigen::Vector3d half = r.cwiseAbs() * ob.half_extents;
  const Eigen::Vector3d c = q * ob.center;
  expect_near(g.nodes[0].box.min, c - half, 1e-12, "min");
  expect_near(g.nodes[0].box.max, c + half, 1e-12, "max");
  // The transposed rotation's bounds differ by centimetres here.
  const Eigen::Vector3d wrong = r.transpose().cwiseAbs() * ob.half_extents;
  EXPECT_GT((wrong - half).cwiseAbs().maxCoeff(), 0.01);
}

// ... and a reference view of the Direction kind (the SceneFun3D importer's)
// turns by q, as every other direction does.
TEST(SceneFrame, ADirectionReferenceViewTurnsByTheRotation) {
  SceneGraph g;
  g.scene.name = "direction";
  ReferenceView v;
  v.kind = ReferenceView::Kind::Direction;
  v.direction = {1, 0, 0};
  g.scene.reference_view = v;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  rotate_scene_graph(g, q);
  expect_near(g.scene.reference_view->direction, Eigen::Vector3d(0, 1, 0), 1e-12, "x turns to y");
  scene_to_world(g);
  expect_near(g.scene.reference_view->direction, Eigen::Vector3d(1, 0, 0), 1e-12, "and back");
}
