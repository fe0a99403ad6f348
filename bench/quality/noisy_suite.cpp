#include "bench/quality/noisy_suite.h"

#include "engine/edge_candidates.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace fsg::quality {

namespace {

using test::SceneBox;

Box3 bx(double x0, double y0, double z0, double x1, double y1, double z1) {
  return Box3::from_min_max({x0, y0, z0}, {x1, y1, z1});
}

int add(std::vector<SceneBox>& s, std::vector<bool>& tt, SceneBox b, bool tabletop) {
  s.push_back(std::move(b));
  tt.push_back(tabletop);
  return static_cast<int>(s.size()) - 1;
}

void build(int index, std::vector<SceneBox>& s, std::vector<bool>& tt) {
  const int cabinets = 2 + index % 2;
  for (int c = 0; c < cabinets; ++c) {
    const double x0 = 0.62 * c;
    const int cab = add(s, tt, {"cabinet", Role::Object, -1, bx(x0, 0, 0, x0 + 0.6, 0.5, 0.9), {150, 40, 40}}, false);
    const int d1 = add(s, tt, {"drawer", Role::Carrier, cab, bx(x0 + 0.03, -0.02, 0.72, x0 + 0.57, 0, 0.88), {200, 180, 150}}, false);
    const int d2 = add(s, tt, {"drawer", Role::Carrier, cab, bx(x0 + 0.03, -0.02, 0.54, x0 + 0.57, 0, 0.70), {200, 180, 150}}, false);
    const int door = add(s, tt, {"door", Role::Carrier, cab, bx(x0 + 0.03, -0.02, 0.03, x0 + 0.57, 0, 0.52), {190, 170, 140}}, false);
    // Drawer handles close to the shared edge: ambiguous in 2D.
    add(s, tt, {"handle", Role::Unit, d1, bx(x0 + 0.2, -0.05, 0.735, x0 + 0.4, -0.02, 0.755), {30, 30, 200}}, false);
    add(s, tt, {"handle", Role::Unit, d2, bx(x0 + 0.2, -0.05, 0.555, x0 + 0.4, -0.02, 0.575), {30, 30, 200}}, false);
    add(s, tt, {"knob", Role::Unit, door, bx(x0 + 0.5, -0.05, 0.45, x0 + 0.53, -0.02, 0.48), {90, 90, 90}}, false);
  }
  // Table top in front of the cabinets.
  const int bottles = 3 + index % 2;
  for (int b = 0; b < bottles; ++b) {
    const double x0 = 0.15 + 0.11 * b;
    const auto g = static_cast<std::uint8_t>(60 + 50 * b);
    const int bottle = add(s, tt, {"bottle", Role::Object, -1, bx(x0, -0.68, 0.6, x0 + 0.08, -0.6, 0.85), {40, g, 40}}, true);
    add(s, tt, {"cap", Role::Unit, bottle, bx(x0 + 0.02, -0.66, 0.85, x0 + 0.06, -0.62, 0.88), {220, 220, 40}}, true);
  }
  const double px = 0.75 + 0.1 * (index % 3);
  const int pot = add(s, tt, {"pot", Role::Object, -1, bx(px, -0.75, 0.6, px + 0.22, -0.55, 0.72), {120, 120, 130}}, true);
  const int lid = add(s, tt, {"lid", Role::Carrier, pot, bx(px - 0.005, -0.755, 0.72, px + 0.225, -0.545, 0.74), {140, 140, 150}}, true);
  add(s, tt, {"knob", Role::Unit, lid, bx(px + 0.09, -0.67, 0.74, px + 0.13, -0.63, 0.77), {20, 20, 20}}, true);
  add(s, tt, {"handle", Role::Unit, pot, bx(px + 0.22, -0.67, 0.66, px + 0.30, -0.63, 0.69), {20, 20, 20}}, true);
}

Eigen::Matrix3d small_rotation(std::mt19937& rng, double sigma_deg) {
  std::normal_distribution<double> n(0.0, sigma_deg * M_PI / 180.0);
  return (Eigen::AngleAxisd(n(rng), Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(n(rng), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(n(rng), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

void grow(Mask& m, int r, int W, int H) {
  Mask g;
  g.x0 = std::max(0, m.x0 - r);
  g.y0 = std::max(0, m.y0 - r);
  const int x1 = std::min(W - 1, m.x0 + m.width - 1 + r), y1 = std::min(H - 1, m.y0 + m.height - 1 + r);
  g.width = x1 - g.x0 + 1;
  g.height = y1 - g.y0 + 1;
  g.bits.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  for (int y = g.y0; y <= y1; ++y)
    for (int x = g.x0; x <= x1; ++x) {
      bool hit = false;
      for (int dy = -r; dy <= r && !hit; ++dy)
        for (int dx = -r; dx <= r && !hit; ++dx) hit = m.contains(x + dx, y + dy);
      g.bits[static_cast<std::size_t>(y - g.y0) * g.width + (x - g.x0)] = hit;
    }
  m = std::move(g);
}

void fill_rows(Mask& m) {
  for (int y = 0; y < m.height; ++y) {
    int lo = -1, hi = -1;
    for (int x = 0; x < m.width; ++x)
      if (m.bits[static_cast<std::size_t>(y) * m.width + x]) {
        if (lo < 0) lo = x;
        hi = x;
      }
    for (int x = std::max(0, lo); lo >= 0 && x <= hi; ++x) m.bits[static_cast<std::size_t>(y) * m.width + x] = 1;
  }
}

void subtract(Mask& m, const Mask& part) {
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x)
      if (part.contains(m.x0 + x, m.y0 + y)) m.bits[static_cast<std::size_t>(y) * m.width + x] = 0;
}

void refresh_box(Detection& d) {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  for (int y = 0; y < d.mask.height; ++y)
    for (int x = 0; x < d.mask.width; ++x)
      if (d.mask.bits[static_cast<std::size_t>(y) * d.mask.width + x]) {
        x0 = std::min(x0, x); y0 = std::min(y0, y); x1 = std::max(x1, x); y1 = std::max(y1, y);
      }
  if (x1 >= 0) d.box = Eigen::Vector4d(d.mask.x0 + x0, d.mask.y0 + y0, d.mask.x0 + x1 + 1, d.mask.y0 + y1 + 1);
}

}  // namespace

CameraIntrinsics suite_camera() {
  CameraIntrinsics K;
  K.width = 320;
  K.height = 240;
  K.fx = K.fy = 262.5;
  K.cx = 159.5;
  K.cy = 119.5;
  return K;
}

SuiteScene make_scene(int index, std::uint32_t seed, int frames, const NoiseModel& noise) {
  SuiteScene sc;
  sc.name = "suite-" + std::to_string(index);
  build(index, sc.boxes, sc.tabletop);
  const CameraIntrinsics K = suite_camera();
  std::mt19937 rng(seed * 7919u + static_cast<std::uint32_t>(index));
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::normal_distribution<double> N(0.0, 1.0);
  const double width = 0.62 * (2 + index % 2);
  for (int t = 0; t < frames; ++t) {
    const double s = frames > 1 ? double(t) / (frames - 1) : 0.5;
    const Eigen::Vector3d pos(0.1 + (width - 0.2) * s, -2.0, 0.95);
    Eigen::Matrix4d pose = test::camera_looking_along_y(pos);
    test::RenderOptions ro;
    ro.min_pixels = 6;
    Frame f = test::render(sc.boxes, K, pose, t, ro);
    f.edge_scores.clear();
    if (!noise.clean) {
      for (float& d : f.depth.pixels) {
        if (d <= 0) continue;
        if (U(rng) < noise.hole_rate) { d = 0; continue; }
        d = static_cast<float>(d + N(rng) * (noise.depth_sigma + 0.002 * d * d));
      }
      // The reader reports a slightly wrong pose.
      Eigen::Matrix4d jitter = Eigen::Matrix4d::Identity();
      jitter.topLeftCorner<3, 3>() = small_rotation(rng, noise.pose_sigma_r);
      for (int a = 0; a < 3; ++a) jitter(a, 3) = N(rng) * noise.pose_sigma_t;
      f.camera_to_world = pose * jitter;
    }
    // Box index of each detection ("d<index>").
    std::vector<int> box_of;
    for (const auto& d : f.detections) box_of.push_back(std::stoi(d.id.substr(1)));
    if (!noise.clean) {
      // Object masks lose thin parts (a unit's pixels) or are filled in.
      for (std::size_t i = 0; i < f.detections.size(); ++i) {
        const auto& b = sc.boxes[static_cast<std::size_t>(box_of[i])];
        if (b.role == Role::Object) {
          for (std::size_t j = 0; j < f.detections.size(); ++j) {
            const auto& p = sc.boxes[static_cast<std::size_t>(box_of[j])];
            if (p.role == Role::Unit && test::root_of(sc.boxes, box_of[j]) == box_of[i] && U(rng) < noise.miss_thin_part)
              subtract(f.detections[i].mask, f.detections[j].mask);
          }
          if (U(rng) < noise.fill_object_mask) fill_rows(f.detections[i].mask);
        } else if (b.role == Role::Carrier && U(rng) < noise.carrier_grow) {
          grow(f.detections[i].mask, 3, K.width, K.height);
        }
        refresh_box(f.detections[i]);
        f.detections[i].score = std::clamp(0.75 + 0.15 * N(rng), 0.3, 1.0);
        if (U(rng) < noise.label_swap) {
          std::string& l = f.detections[i].label;
          if (l == "handle") l = "knob";
          else if (l == "knob") l = "handle";
          else if (l == "drawer") l = "door";
          else if (l == "door") l = "drawer";
        }
      }
      // Drop-out.
      std::vector<Detection> kept;
      std::vector<int> kept_box;
      for (std::size_t i = 0; i < f.detections.size(); ++i) {
        const Role r = sc.boxes[static_cast<std::size_t>(box_of[i])].role;
        if (U(rng) < (r == Role::Object ? noise.drop_object : noise.drop_fine)) continue;
        kept.push_back(std::move(f.detections[i]));
        kept_box.push_back(box_of[i]);
      }
      // Shuffled order.
      std::vector<std::size_t> order(kept.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::shuffle(order.begin(), order.end(), rng);
      f.detections.clear();
      box_of.clear();
      for (std::size_t i : order) {
        f.detections.push_back(std::move(kept[i]));
        box_of.push_back(kept_box[i]);
      }
    }
    // The VLM scores every (object, fine) pair whose fine mask lies in the object's.
    for (std::size_t o = 0; o < f.detections.size(); ++o) {
      if (sc.boxes[static_cast<std::size_t>(box_of[o])].role != Role::Object) continue;
      for (std::size_t c = 0; c < f.detections.size(); ++c) {
        if (sc.boxes[static_cast<std::size_t>(box_of[c])].role == Role::Object) continue;
        if (camc(f.detections[c].mask, f.detections[o].mask, 5) <= 0.9) continue;
        const bool truth = test::root_of(sc.boxes, box_of[c]) == box_of[o];
        const double s = noise.clean ? (truth ? 0.9 : 0.1) : truth ? 0.55 + 0.4 * U(rng) : 0.15 + 0.45 * U(rng);
        f.edge_scores.push_back({f.detections[o].id, f.detections[c].id, s});
      }
    }
    sc.frames.push_back(std::move(f));
  }
  return sc;
}

}  // namespace fsg::quality
