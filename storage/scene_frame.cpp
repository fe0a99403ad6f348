#include "storage/scene_frame.h"

#include <cmath>

namespace fsg {
namespace {

// Rounding of a rotation and its inverse stays far below these.
constexpr double kSnap = 1e-9;
constexpr double kIdentityAngle = 1e-12;  // radians

Box3 box_of_corners(const Eigen::Vector3d& center, const Eigen::Vector3d& half, const Eigen::Matrix3d& r) {
  Box3 out;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d s((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
    out.extend(center + r * s.cwiseProduct(half));
  }
  return out;
}

bool is_identity(const Eigen::Quaterniond& q) { return q.vec().norm() < kIdentityAngle; }

void rotate_node(Node& n, const Eigen::Quaterniond& q) {
  OrientedBox obb = n.oriented_box ? *n.oriented_box
                                   : OrientedBox{n.box.center(), 0.5 * n.box.extent(), Eigen::Quaterniond::Identity()};
  obb.center = q * obb.center;
  obb.rotation = (q * obb.rotation).normalized();
  n.centroid = q * n.centroid;
  n.box = box_of_corners(obb.center, obb.half_extents, obb.rotation.toRotationMatrix());
  // A box the rotation left axis-aligned (a rotation and its inverse) needs no oriented box.
  if (is_identity(obb.rotation))
    n.oriented_box.reset();
  else
    n.oriented_box = obb;
}

}  // namespace

Eigen::Quaterniond gravity_alignment(const Eigen::Vector3d& up) {
  const Eigen::Vector3d u = up.normalized();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  if (u == z) return Eigen::Quaterniond::Identity();
  const Eigen::Vector3d axis = u.cross(z);
  const double s = axis.norm(), c = u.dot(z);
  if (s < 1e-12 && c < 0) return Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  if (s < 1e-12) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(std::atan2(s, c), axis / s));
}

Eigen::Matrix4d rotation_transform(const Eigen::Quaterniond& q) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = q.toRotationMatrix();
  return m;
}

Box3 rotated_box_bounds(const Box3& b, const Eigen::Quaterniond& q) {
  if (b.is_empty()) return b;
  return box_of_corners(q * b.center(), 0.5 * b.extent(), q.toRotationMatrix());
}

void rotate_scene_graph(SceneGraph& g, const Eigen::Quaterniond& q_in) {
  const Eigen::Quaterniond q = q_in.normalized();
  Scene& s = g.scene;
  s.up = (q * s.up).normalized();
  if ((s.up - Eigen::Vector3d::UnitZ()).norm() < kSnap) s.up = Eigen::Vector3d::UnitZ();
  if (s.reference_view) {  // only the field its kind uses (the other keeps its default)
    ReferenceView& v = *s.reference_view;
    if (v.kind == ReferenceView::Kind::CameraPose)
      v.camera_to_world = rotation_transform(q) * v.camera_to_world;
    else
      v.direction = q * v.direction;
  }
  s.world_to_scene = (q * s.world_to_scene).normalized();
  if (is_identity(s.world_to_scene)) s.world_to_scene = Eigen::Quaterniond::Identity();
  for (Node& n : g.nodes) rotate_node(n, q);
  const Eigen::Quaternionf qf = q.cast<float>();
  for (auto& [id, cloud] : g.geometry)
    for (Eigen::Vector3f& p : cloud.xyz) p = qf * p;
  for (Observation& o : g.observations) {
    o.camera_position = q * o.camera_position;
    o.view_direction = q * o.view_direction;
  }
}

void align_to_gravity(SceneGraph& g) {
  const Eigen::Quaterniond q = gravity_alignment(g.scene.up);
  if (q.coeffs() == Eigen::Quaterniond::Identity().coeffs()) return;
  rotate_scene_graph(g, q);
  g.scene.up = Eigen::Vector3d::UnitZ();
}

void scene_to_world(SceneGraph& g) {
  if (g.scene.world_to_scene.coeffs() == Eigen::Quaterniond::Identity().coeffs()) return;
  rotate_scene_graph(g, g.scene.world_to_scene.conjugate());
  g.scene.world_to_scene = Eigen::Quaterniond::Identity();
}

}  // namespace fsg
