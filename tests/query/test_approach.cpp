// What a row carries for a planner (query/approach.h, fsg/query.h): the
// approach frame and its source, and geometry in the world frame of the
// sequence on request.
#include "tests/test_support.h"

#include "fsg/query.h"
#include "query/approach.h"
#include "query/format.h"
#include "storage/scene_frame.h"
#include "storage/store.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace {

// A box node whose external id is "label-id" (the rows name it).
fsg::Node box_node(fsg::NodeId id, const std::string& label, fsg::Role role, Eigen::Vector3d lo, Eigen::Vector3d hi) {
  fsg::Node n = fsg::test::box_node(id, label, role, lo, hi);
  n.external_id = label + "-" + std::to_string(id);
  return n;
}

// Points on a square patch centred at c, spanned by unit vectors a and b.
std::vector<Eigen::Vector3f> patch(const Eigen::Vector3d& c, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   double half) {
  std::vector<Eigen::Vector3f> out;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j) out.push_back((c + a * (half * i / 10) + b * (half * j / 10)).cast<float>());
  return out;
}

// A panel knob at (1, 0, 1) facing +x (its face is the plane x = 1), seen by
// two cameras both on the +x side but 1.5 m to the north: their mean direction
// is about 45 degrees off the face.
fsg::SceneGraph knob_scene(const std::vector<Eigen::Vector3f>& points) {
  fsg::SceneGraph g;
  g.scene.name = "knobs";
  fsg::Node k = box_node(1, "knob", fsg::Role::Unit, {0.98, -0.02, 0.98}, {1.02, 0.02, 1.02});
  k.point_count = static_cast<std::int64_t>(points.size());
  g.nodes.push_back(k);
  if (!points.empty()) g.geometry.emplace_back(1, fsg::PointCloud{points, {}});
  for (int f = 0; f < 2; ++f) {
    fsg::Observation o;
    o.node_id = 1;
    o.frame = f;
    o.camera_position = {2.5, 1.5 + 0.2 * f, 1.2};
    o.view_direction = (k.centroid - o.camera_position).normalized();
    g.observations.push_back(o);
  }
  return g;
}

fsg::ql::NodeFrame approach_of(const fsg::SceneGraph& g, const fsg::test::TempDir& tmp, const std::string& name) {
  const std::string db = fsg::test::store_address(tmp, name + ".fsg");
  {
    fsg::Store s = fsg::Store::open(db, fsg::OpenOptions{fsg::OpenOptions::Mode::Create});
    s.write_scene_graph(g);
  }
  fsg::ql::Connection c = fsg::ql::Database::open(db).connect();
  const fsg::ql::Result r = c.execute("knob");
  EXPECT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.rows().size(), 1u);
  const auto f = c.frame(r.rows().at(0).id);
  EXPECT_TRUE(f.has_value());
  EXPECT_EQ(f->source, r.rows().at(0).approach.source) << "conn.frame() and the row agree";
  return r.rows().at(0).approach;
}

}  // namespace

TEST(QueryApproach, TheFaceNormalOfTheNodesPointsBeatsTheCamerasMeanDirection) {
  fsg::test::TempDir tmp;
  const Eigen::Vector3d c(1, 0, 1), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  // Flat points on the face: its normal, on the side the cameras are.
  const auto face = approach_of(knob_scene(patch(c, y, z, 0.02)), tmp, "face");
  EXPECT_EQ(face.source, "face normal");
  EXPECT_LT((face.front - Eigen::Vector3d(1, 0, 0)).norm(), 1e-6);
  EXPECT_LT((face.right - Eigen::Vector3d(0, 1, 0)).norm(), 1e-6);  // up x front
  // No points (or too few, or not flat, or a top face): the cameras' mean direction.
  const Eigen::Vector3d toward_cameras = Eigen::Vector3d(1.5, 1.6, 0).normalized();
  std::vector<Eigen::Vector3f> blob;
  for (int i = 0; i < 64; ++i) blob.push_back((c + 0.02 * Eigen::Vector3d(i % 4, (i / 4) % 4, i / 16)).cast<float>());
  const std::vector<Eigen::Vector3f> flat = patch(c, y, z, 0.02);
  const std::vector<std::pair<std::string, std::vector<Eigen::Vector3f>>> others = {
      {"none", {}},
      {"few", std::vector<Eigen::Vector3f>(flat.begin(), flat.begin() + 19)},
      {"blob", blob},
      {"top", patch(c, Eigen::Vector3d::UnitX(), y, 0.02)}};
  for (const auto& [name, points] : others) {
    const auto f = approach_of(knob_scene(points), tmp, name);
    EXPECT_EQ(f.source, "cameras") << name;
    EXPECT_NEAR((f.front - toward_cameras).norm(), 0.0, 0.02) << name;  // the mean of two unit directions
  }
  // The flatness and horizontality thresholds, directly.
  const std::vector<Eigen::Vector3d> cams = {{3, 0, 1}};
  std::vector<Eigen::Vector3f> thick = patch(c, y, z, 0.02);
  for (auto& p : thick) p.x() += static_cast<float>(0.018 * ((&p - thick.data()) % 2 ? 1 : -1));  // +-1.8 cm off the plane
  EXPECT_FALSE(fsg::ql::face_normal(thick, cams, z).has_value());  // variance along x is no longer the smallest by far
  // Faces whose normal leans 50 (40) degrees up from the horizontal: its horizontal part 0.64 (0.77) vs 0.7.
  for (const auto& [degrees, accepted] : {std::pair<double, bool>{50.0, false}, {40.0, true}}) {
    const double a = degrees * M_PI / 180.0;
    const Eigen::Vector3d normal(0, std::cos(a), std::sin(a)), along = Eigen::Vector3d::UnitX();
    EXPECT_EQ(fsg::ql::face_normal(patch(c, along, normal.cross(along), 0.02), cams, z).has_value(), accepted) << degrees;
  }
}

TEST(QueryApproach, NodesWithoutEvidenceBorrowTheirParentsFrontElseFaceTheViewer) {
  fsg::test::TempDir tmp;
  fsg::SceneGraph g;
  g.scene.name = "borrow";
  fsg::ReferenceView west;
  west.direction = {-1, 0, 0};  // the viewer looks west: facing them is front +x
  g.scene.reference_view = west;
  // A cabinet facing south (its two drawers' fronts are 30 cm south of its centroid, 60 cm apart).
  g.nodes = {box_node(1, "cabinet", fsg::Role::Object, {0, 0, 0}, {1.2, 0.6, 0.9}),
             box_node(2, "drawer", fsg::Role::Carrier, {0.02, -0.02, 0.5}, {0.58, 0, 0.8}),
             box_node(3, "drawer", fsg::Role::Carrier, {0.62, -0.02, 0.5}, {1.18, 0, 0.8}),
             box_node(4, "knob", fsg::Role::Unit, {0.28, -0.05, 0.63}, {0.32, -0.02, 0.67}),
             box_node(5, "knob", fsg::Role::Unit, {5, 5, 1}, {5.04, 5.04, 1.04}),
             box_node(6, "knob", fsg::Role::Unit, {6, 6, 1}, {6.04, 6.04, 1.04}),
             box_node(7, "knob", fsg::Role::Unit, {7, 7, 1}, {7.04, 7.04, 1.04}),
             box_node(8, "knob", fsg::Role::Unit, {0.56, -0.04, 0.70}, {0.60, 0.0, 0.74})};
  auto edge = [](fsg::NodeId c, fsg::NodeId p) {
    fsg::Edge e;
    e.child_id = c, e.parent_id = p, e.posterior = 0.9, e.relation = "pull";
    return e;
  };
  g.edges = {edge(2, 1), edge(3, 1), edge(4, 2), edge(8, 2), edge(6, 7), edge(7, 6)};  // 6 and 7: a cycle
  const std::string db = fsg::test::store_address(tmp, "b.fsg");
  {
    fsg::Store s = fsg::Store::open(db, fsg::OpenOptions{fsg::OpenOptions::Mode::Create});
    s.write_scene_graph(g);
  }
  fsg::ql::Connection c = fsg::ql::Database::open(db).connect();
  // Knob 4 sits on its drawer's front face (1.5 cm off it, 28 cm from the sides):
  // that face's normal. Knob 8 sits on the drawer's corner, as near its side as
  // its front: it borrows the drawer's front, which the drawer takes from the
  // cabinet's face it sits on (its two knobs are centred on it, 1.75 cm off).
  const fsg::ql::Result r = c.execute("knob <- drawer");
  ASSERT_EQ(r.rows().size(), 2u);
  EXPECT_EQ(r.rows()[0].id, 4);
  EXPECT_EQ(r.rows()[0].approach.source, "face of its parent drawer #2");
  EXPECT_EQ(r.rows()[1].approach.source, "parent drawer #2 (face of its parent cabinet #1)");
  for (const fsg::ql::Row& row : r.rows()) EXPECT_LT((row.approach.front - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
  EXPECT_EQ(r.rows()[0].path[0].relation, "pull");
  EXPECT_EQ(fsg::ql::face_of_box(g.nodes[1].box, {0.3, -0.035, 0.65}), std::optional<Eigen::Vector3d>({0, -1, 0}));
  EXPECT_FALSE(fsg::ql::face_of_box(g.nodes[1].box, {0.3, -0.06, 0.65}));  // 6 cm off: not on it
  EXPECT_FALSE(fsg::ql::face_of_box(g.nodes[1].box, {0.57, -0.01, 0.65}));  // 1 cm from the front and the side
  // A lone knob, and knobs whose parents form a cycle: the reference viewer's frame, no hang.
  for (fsg::NodeId id : {5, 6, 7}) {
    const auto f = c.frame(id);
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->source, "reference view") << id;
    EXPECT_LT((f->front - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12) << id;
  }
}

TEST(QueryApproach, RowsInTheWorldFrameOfTheSequence) {
  fsg::test::TempDir tmp;
  // A scene stored in its gravity-aligned frame, from a world whose up was tilted.
  const Eigen::Vector3d world_up = Eigen::Vector3d(0.2, -0.9, 0.4).normalized();
  const Eigen::Quaterniond q = fsg::gravity_alignment(world_up);
  fsg::SceneGraph g;
  g.scene.name = "tilted";
  g.scene.world_to_scene = q;
  g.nodes = {box_node(1, "cabinet", fsg::Role::Object, {0, 0, 0}, {1.2, 0.6, 0.9}),
             box_node(2, "drawer", fsg::Role::Carrier, {0.02, -0.02, 0.5}, {0.58, 0, 0.8}),
             box_node(3, "drawer", fsg::Role::Carrier, {0.62, -0.02, 0.5}, {1.18, 0, 0.8})};
  for (fsg::NodeId c : {2, 3}) {
    fsg::Edge e;
    e.child_id = c, e.parent_id = 1;
    g.edges.push_back(e);
  }
  const std::string db = fsg::test::store_address(tmp, "t.fsg");
  {
    fsg::Store s = fsg::Store::open(db, fsg::OpenOptions{fsg::OpenOptions::Mode::Create});
    s.write_scene_graph(g);
  }
  fsg::ql::Connection c = fsg::ql::Database::open(db).connect();
  fsg::ql::QueryOptions world;
  world.frame = fsg::ql::GeometryFrame::World;
  const fsg::ql::Result s = c.execute("cabinet"), w = c.execute("cabinet", world);
  ASSERT_EQ(s.rows().size(), 1u);
  ASSERT_EQ(w.rows().size(), 1u);
  EXPECT_EQ(s.frame(), fsg::ql::GeometryFrame::Scene);
  EXPECT_EQ(w.frame(), fsg::ql::GeometryFrame::World);
  EXPECT_LT((w.world_to_scene().coeffs() - q.coeffs()).norm(), 1e-15);
  const fsg::ql::Row& a = s.rows()[0];
  const fsg::ql::Row& b = w.rows()[0];
  // The scene frame: the stored box, axis-aligned.
  EXPECT_EQ(a.box_center, Eigen::Vector3d(0.6, 0.3, 0.45));
  EXPECT_EQ(a.box_half_extents, Eigen::Vector3d(0.6, 0.3, 0.45));
  EXPECT_EQ(a.box_rotation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  // The world frame: the same geometry rotated back, exactly, and bounds that contain it.
  const Eigen::Quaterniond back = q.conjugate();
  EXPECT_LT((b.centroid - back * a.centroid).norm(), 1e-12);
  EXPECT_LT((b.box_center - back * a.box_center).norm(), 1e-12);
  EXPECT_EQ(b.box_half_extents, a.box_half_extents);
  EXPECT_LT((b.box_rotation.coeffs() - back.coeffs()).norm(), 1e-12);
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner =
        b.box_center + b.box_rotation * Eigen::Vector3d(k & 1 ? 0.6 : -0.6, k & 2 ? 0.3 : -0.3, k & 4 ? 0.45 : -0.45);
    EXPECT_TRUE((corner.array() >= b.box_min.array() - 1e-12).all() && (corner.array() <= b.box_max.array() + 1e-12).all());
  }
  EXPECT_EQ(a.approach.source, "part children");
  EXPECT_LT((b.approach.front - back * a.approach.front).norm(), 1e-12);
  EXPECT_LT((b.approach.up - world_up).norm(), 1e-12);  // the scene's +z is the sequence's up
  // JSON says which frame and gives the exact box there.
  const auto j = nlohmann::json::parse(fsg::ql::format_json(w));
  EXPECT_EQ(j["frame"], "world");
  ASSERT_TRUE(j["rows"][0].contains("oriented_box"));
  EXPECT_FALSE(nlohmann::json::parse(fsg::ql::format_json(s))["rows"][0].contains("oriented_box"));
}
