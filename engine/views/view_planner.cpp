#include "engine/views/view_planner.h"

#include <algorithm>
#include <cmath>

namespace fsg {
namespace {

constexpr double kPi = 3.14159265358979323846;

Box3 grown(const Box3& b, double margin) {
  return Box3::from_min_max(b.min.array() - margin, b.max.array() + margin);
}

// The centre and the 8 corners pulled a quarter of the way in: what "seen"
// means for a box (its centre alone would call a box half behind a wall visible).
std::vector<Eigen::Vector3d> sample_points(const Box3& b) {
  const Eigen::Vector3d c = b.center();
  std::vector<Eigen::Vector3d> pts{c};
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1) ? b.max.x() : b.min.x(), (i & 2) ? b.max.y() : b.min.y(),
                                 (i & 4) ? b.max.z() : b.min.z());
    pts.push_back(c + 0.75 * (corner - c));
  }
  return pts;
}

Eigen::Vector3d horizontal_unit(const Eigen::Vector3d& v) {
  const Eigen::Vector3d h(v.x(), v.y(), 0.0);
  const double n = h.norm();
  return n > 1e-9 ? Eigen::Vector3d(h / n) : Eigen::Vector3d::Zero();
}

}  // namespace

bool segment_hits_box(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Box3& box) {
  if (box.is_empty()) return false;
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector3d d = b - a;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (a[k] < box.min[k] || a[k] > box.max[k]) return false;
      continue;
    }
    double lo = (box.min[k] - a[k]) / d[k], hi = (box.max[k] - a[k]) / d[k];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
    if (t0 > t1) return false;
  }
  return true;
}

std::pair<double, double> view_distance_range(const Box3& targets, const ViewPlannerSettings& s) {
  const double tan_half = std::min(s.image_width, s.image_height) / 2.0 / s.focal_px;
  const double radius = 0.5 * targets.diagonal();
  const double near_fit = radius / (tan_half * s.max_fov_share);
  const double far_resolved = s.focal_px * targets.extent().maxCoeff() / s.min_target_pixels;
  return {std::max(near_fit, s.min_distance), std::min(far_resolved, s.max_distance)};
}

ViewPlan plan_views(const ViewPlannerInput& in, const ViewPlannerSettings& s) {
  ViewPlan plan;
  Box3 target_box;
  Eigen::Vector3d front_sum = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> points, centres;
  for (const ViewTarget& t : in.targets) {
    if (t.box.is_empty()) continue;
    target_box.extend(t.box);
    front_sum += horizontal_unit(t.front);
    const std::vector<Eigen::Vector3d> p = sample_points(t.box);
    points.insert(points.end(), p.begin(), p.end());
    centres.push_back(t.box.center());
  }
  if (target_box.is_empty()) {
    plan.reason = "no target with a box to look at";
    return plan;
  }
  const Eigen::Vector3d front = horizontal_unit(front_sum);
  const auto [near, far] = view_distance_range(target_box, s);
  if (near > far) {
    plan.reason = "no distance both fits the targets in view (from " + std::to_string(near) +
                  " m) and resolves them (up to " + std::to_string(far) + " m)";
    return plan;
  }
  // What blocks the camera, and what may hide the targets: not the targets,
  // nor a box around a target's centre (its drawer, its cabinet).
  std::vector<Box3> blocking, occluding;
  double floor = target_box.min.z();
  for (const ViewTarget& t : in.targets)
    if (!t.box.is_empty()) blocking.push_back(grown(t.box, s.clearance));
  for (const ViewObstacle& o : in.obstacles) {
    if (o.box.is_empty()) continue;
    floor = std::min(floor, o.box.min.z());
    blocking.push_back(grown(o.box, s.clearance));
    const bool is_target = std::any_of(in.targets.begin(), in.targets.end(), [&](const ViewTarget& t) { return t.id == o.id; });
    const bool holds_target = std::any_of(centres.begin(), centres.end(), [&](const Eigen::Vector3d& c) { return o.box.contains(c); });
    if (!is_target && !holds_target) occluding.push_back(o.box);
  }
  const Eigen::Vector3d look_at = target_box.center();
  const int steps = std::max(1, s.distance_steps);
  for (int di = 0; di < steps; ++di) {
    const double d = steps == 1 ? near : near + (far - near) * di / (steps - 1);
    for (const double el_deg : s.elevations_deg) {
      const double el = el_deg * kPi / 180.0;
      for (int ai = 0; ai < std::max(1, s.azimuth_steps); ++ai) {
        const double az = 2.0 * kPi * ai / std::max(1, s.azimuth_steps);
        const Eigen::Vector3d out(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
        const Eigen::Vector3d p = look_at + d * out;
        const double height = p.z() - floor;
        if (height < s.min_height || height > s.max_height) continue;
        if (std::any_of(blocking.begin(), blocking.end(), [&](const Box3& b) { return b.contains(p); })) continue;
        ProposedView v;
        v.position = p;
        v.look_at = look_at;
        v.distance = d;
        v.front_alignment = front.isZero() ? 1.0 : horizontal_unit(out).dot(front);
        if (v.front_alignment <= 0.0) continue;  // never from behind or edge-on
        std::size_t clear = 0;
        for (const Eigen::Vector3d& q : points)
          clear += std::none_of(occluding.begin(), occluding.end(), [&](const Box3& b) { return segment_hits_box(p, q, b); });
        v.visible_fraction = static_cast<double>(clear) / static_cast<double>(points.size());
        if (v.visible_fraction < s.min_visible_fraction) continue;
        double nearest_seen = -1.0;
        for (const Eigen::Vector3d& seen : in.seen_from) nearest_seen = std::max(nearest_seen, (-out).dot(seen.normalized()));
        v.novelty = in.seen_from.empty() ? 1.0 : std::clamp(1.0 - nearest_seen, 0.0, 1.0);
        v.score = s.weight_front * v.front_alignment + s.weight_novelty * v.novelty + s.weight_visible * v.visible_fraction;
        plan.feasible.push_back(v);
      }
    }
  }
  // Best first; equal scores: nearer, then the earlier sample (stable sort), so the plan is deterministic.
  std::stable_sort(plan.feasible.begin(), plan.feasible.end(), [](const ProposedView& a, const ProposedView& b) {
    if (a.score != b.score) return a.score > b.score;
    return a.distance < b.distance;
  });
  if (plan.feasible.empty())
    plan.reason = "every sampled pose is inside stored geometry, outside the allowed heights, behind the targets or occluded";
  else plan.best = plan.feasible.front();
  return plan;
}

}  // namespace fsg
