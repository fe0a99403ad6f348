#include "tests/engine/box_scene.h"

#include <limits>

namespace fsg::test {

Eigen::Matrix4d camera_looking_along_y(const Eigen::Vector3d& position) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 1>(0, 0) = Eigen::Vector3d(1, 0, 0);   // camera x: world +x
  T.block<3, 1>(0, 1) = Eigen::Vector3d(0, 0, -1);  // camera y (down): world -z
  T.block<3, 1>(0, 2) = Eigen::Vector3d(0, 1, 0);   // camera z (forward): world +y
  T.block<3, 1>(0, 3) = position;
  return T;
}

int root_of(const std::vector<SceneBox>& scene, int i) {
  while (scene[static_cast<std::size_t>(i)].parent >= 0) i = scene[static_cast<std::size_t>(i)].parent;
  return i;
}

namespace {

bool ray_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Box3& b, double& t_hit) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < b.min[a] || o[a] > b.max[a]) return false;
      continue;
    }
    double ta = (b.min[a] - o[a]) / d[a], tb = (b.max[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  t_hit = t0;
  return t0 > 0;
}

}  // namespace

Frame render(const std::vector<SceneBox>& scene, const CameraIntrinsics& K, const Eigen::Matrix4d& pose,
             FrameIndex index, const RenderOptions& options) {
  Frame f;
  f.index = index;
  f.frame_id = "f" + std::to_string(index);
  f.camera_to_world = pose;
  f.depth = DepthImage(K.width, K.height, 0.0f);
  f.rgb = RgbImage(K.width, K.height, Rgb{20, 20, 20});
  Image<int> id(K.width, K.height, -1);
  const Eigen::Matrix3d R = pose.topLeftCorner<3, 3>();
  const Eigen::Vector3d o = pose.topRightCorner<3, 1>();
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d d = R * Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < scene.size(); ++i) {
        double t;
        if (ray_box(o, d, scene[i].box, t) && t < best) {
          best = t;
          id.at(u, v) = static_cast<int>(i);
        }
      }
      if (id.at(u, v) >= 0) {
        f.depth.at(u, v) = static_cast<float>(best);  // d has camera z = 1, so t is the depth
        f.rgb.at(u, v) = scene[static_cast<std::size_t>(id.at(u, v))].color;
      }
    }
  // Masks: a box's pixels and those of its descendants.
  auto is_under = [&](int i, int anc) {
    for (int k = i; k >= 0; k = scene[static_cast<std::size_t>(k)].parent)
      if (k == anc) return true;
    return false;
  };
  std::vector<int> det_of(scene.size(), -1);
  for (std::size_t n = 0; n < scene.size(); ++n) {
    int x0 = K.width, y0 = K.height, x1 = -1, y1 = -1, count = 0;
    for (int v = 0; v < K.height; ++v)
      for (int u = 0; u < K.width; ++u)
        if (id.at(u, v) >= 0 && is_under(id.at(u, v), static_cast<int>(n))) {
          x0 = std::min(x0, u); y0 = std::min(y0, v); x1 = std::max(x1, u); y1 = std::max(y1, v);
          ++count;
        }
    if (count < options.min_pixels) continue;
    Detection d;
    d.id = "d" + std::to_string(n);
    d.label = scene[n].label;
    if (options.give_roles) d.role = scene[n].role;
    d.score = options.score;
    d.box = Eigen::Vector4d(x0, y0, x1 + 1, y1 + 1);
    d.mask.x0 = x0;
    d.mask.y0 = y0;
    d.mask.width = x1 - x0 + 1;
    d.mask.height = y1 - y0 + 1;
    d.mask.bits.assign(static_cast<std::size_t>(d.mask.width) * d.mask.height, 0);
    for (int v = y0; v <= y1; ++v)
      for (int u = x0; u <= x1; ++u)
        if (id.at(u, v) >= 0 && is_under(id.at(u, v), static_cast<int>(n)))
          d.mask.bits[static_cast<std::size_t>(v - y0) * d.mask.width + (u - x0)] = 1;
    det_of[n] = static_cast<int>(f.detections.size());
    f.detections.push_back(std::move(d));
  }
  for (std::size_t n = 0; n < scene.size(); ++n) {
    if (det_of[n] < 0 || scene[n].role == Role::Object) continue;
    const int r = root_of(scene, static_cast<int>(n));
    if (det_of[static_cast<std::size_t>(r)] < 0) continue;
    f.edge_scores.push_back({"d" + std::to_string(r), "d" + std::to_string(n), options.edge_score});
  }
  return f;
}

void crop_columns(Detection& d, double from, double to) {
  const int lo = static_cast<int>(from * d.mask.width), hi = static_cast<int>(to * d.mask.width);
  for (int v = 0; v < d.mask.height; ++v)
    for (int u = 0; u < d.mask.width; ++u)
      if (u < lo || u >= hi) d.mask.bits[static_cast<std::size_t>(v) * d.mask.width + u] = 0;
  d.box[0] = d.mask.x0 + lo;
  d.box[2] = d.mask.x0 + hi;
}

Box3 box_from(double x0, double y0, double z0, double x1, double y1, double z1) {
  return Box3::from_min_max({x0, y0, z0}, {x1, y1, z1});
}

CameraIntrinsics box_camera(int width, int height) {
  CameraIntrinsics K;
  K.width = width;
  K.height = height;
  K.fx = K.fy = 0.6875 * width;
  K.cx = 0.5 * width;
  K.cy = 0.5 * height;
  return K;
}

std::vector<SceneBox> small_kitchen() {
  const auto bx = box_from;
  return {
      {"cabinet", Role::Object, -1, bx(0, 0, 0, 0.8, 0.5, 0.8), {150, 40, 40}},
      {"drawer", Role::Carrier, 0, bx(0.05, -0.02, 0.45, 0.75, 0, 0.75), {200, 180, 150}},
      {"drawer", Role::Carrier, 0, bx(0.05, -0.02, 0.05, 0.75, 0, 0.35), {200, 180, 150}},
      {"handle", Role::Unit, 1, bx(0.3, -0.05, 0.58, 0.5, -0.02, 0.62), {30, 30, 200}},
      {"handle", Role::Unit, 2, bx(0.3, -0.05, 0.18, 0.5, -0.02, 0.22), {30, 30, 200}},
      {"bottle", Role::Object, -1, bx(1.0, -0.1, 0, 1.1, 0, 0.25), {40, 160, 40}},
      {"cap", Role::Unit, 5, bx(1.02, -0.12, 0.25, 1.08, -0.02, 0.29), {220, 220, 40}},
  };
}

}  // namespace fsg::test
