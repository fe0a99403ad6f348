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

// The share of `b`'s volume inside `a` (a flat box: of its area on its flat axis, by growing it 1 mm).
double share_inside(const Box3& b, const Box3& a) {
  const Box3 bb = grown(b, 0.0005);
  const Eigen::Vector3d lo = bb.min.cwiseMax(a.min), hi = bb.max.cwiseMin(a.max);
  if ((hi.array() <= lo.array()).any()) return 0.0;
  return (hi - lo).prod() / bb.extent().prod();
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
  return view_distance_range(targets, targets, s);
}

std::pair<double, double> view_distance_range(const Box3& targets, const Box3& in_view, const ViewPlannerSettings& s) {
  return view_distance_range(targets.extent().maxCoeff(), in_view, s);
}

std::pair<double, double> view_distance_range(double resolved_size, const Box3& in_view, const ViewPlannerSettings& s) {
  const double tan_half = std::min(s.image_width, s.image_height) / 2.0 / s.focal_px;
  const double radius = 0.5 * in_view.diagonal();
  const double near_fit = radius / (tan_half * s.max_fov_share);
  const double far_resolved = s.focal_px * resolved_size / s.min_target_pixels;
  return {std::max(near_fit, s.min_distance), std::min(far_resolved, s.max_distance)};
}

double resolution_size(const ViewTarget& t) {
  const double box = t.box.is_empty() ? 0.0 : t.box.extent().maxCoeff();
  return t.size > 0 ? std::min(t.size, box) : box;
}

bool box_hides_point(const Eigen::Vector3d& camera, const Eigen::Vector3d& point, const Box3& box) {
  return !box.contains(point) && segment_hits_box(camera, point, box);
}

namespace {

struct Prepared {
  Box3 target_box;
  // Every target must be resolved: the smallest target's resolution size.
  double resolved_size{0};
  Eigen::Vector3d front{Eigen::Vector3d::Zero()};
  std::vector<Eigen::Vector3d> points, centres;
};

std::string rejection_text(const ViewRejections& r) {
  return "of " + std::to_string(r.sampled) + " sampled poses " + std::to_string(r.height) + " are outside the allowed heights, " +
         std::to_string(r.unmapped) + " outside the mapped extent, " + std::to_string(r.inside) + " inside stored geometry, " +
         std::to_string(r.behind) + " behind or edge-on to the targets' front, " + std::to_string(r.occluded) + " occluded";
}

// The candidates around `view_box`'s centre with `kept` context nodes in the image.
// `targets_alone`: the last resort, no context kept.
ViewPlan sample_views(const ViewPlannerInput& in, const ViewPlannerSettings& s, const Prepared& t, const Box3& view_box,
                      const std::vector<NodeId>& kept, bool targets_alone) {
  ViewPlan plan;
  auto [near, far] = view_distance_range(t.resolved_size, view_box, s);
  // Targets so small that they span the pixels asked for only nearer than the
  // sensor returns depth: the sensor's nearest distance is the best this
  // camera can do, and a view from there resolves them better than none.
  if (targets_alone && near > far && near == s.min_distance) far = near;
  if (near > far) {
    plan.reason = "no distance both fits the targets in view (from " + std::to_string(near) +
                  " m) and resolves them (up to " + std::to_string(far) + " m)";
    return plan;
  }
  // What blocks the camera, and what may hide the targets: not the targets,
  // nor a box around a target's centre (its drawer, its cabinet).
  std::vector<Box3> blocking, occluding;
  double floor = t.target_box.min.z();
  for (const ViewTarget& vt : in.targets)
    if (!vt.box.is_empty()) blocking.push_back(grown(vt.box, s.clearance));
  for (const ViewObstacle& o : in.obstacles) {
    if (o.box.is_empty()) continue;
    floor = std::min(floor, o.box.min.z());
    // A box mostly inside a target is a fragment or duplicate of it (a second
    // detection of the same knob): it can hide nothing of the target.
    if (std::any_of(in.targets.begin(), in.targets.end(),
                    [&](const ViewTarget& vt) { return share_inside(o.box, vt.box) >= s.fragment_share; }))
      continue;
    blocking.push_back(grown(o.box, s.clearance));
    const bool is_target = std::any_of(in.targets.begin(), in.targets.end(), [&](const ViewTarget& vt) { return vt.id == o.id; });
    const bool holds_target = std::any_of(t.centres.begin(), t.centres.end(), [&](const Eigen::Vector3d& c) { return o.box.contains(c); });
    if (!is_target && !holds_target) occluding.push_back(o.box);
  }
  const Eigen::Vector3d look_at = view_box.center();
  const int steps = std::max(1, s.distance_steps);
  for (int di = 0; di < steps; ++di) {
    const double d = steps == 1 ? near : near + (far - near) * di / (steps - 1);
    for (const double el_deg : s.elevations_deg) {
      const double el = el_deg * kPi / 180.0;
      for (int ai = 0; ai < std::max(1, s.azimuth_steps); ++ai) {
        ++plan.rejected.sampled;
        const double az = 2.0 * kPi * ai / std::max(1, s.azimuth_steps);
        const Eigen::Vector3d out(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
        const Eigen::Vector3d p = look_at + d * out;
        const double height = p.z() - floor;
        if (height < s.min_height || height > s.max_height) {
          ++plan.rejected.height;
          continue;
        }
        // Beyond what the map knows a pose may be behind a wall (walls are not stored).
        if (!in.mapped_extent.is_empty() &&
            (p.x() < in.mapped_extent.min.x() || p.x() > in.mapped_extent.max.x() ||
             p.y() < in.mapped_extent.min.y() || p.y() > in.mapped_extent.max.y())) {
          ++plan.rejected.unmapped;
          continue;
        }
        if (std::any_of(blocking.begin(), blocking.end(), [&](const Box3& b) { return b.contains(p); })) {
          ++plan.rejected.inside;
          continue;
        }
        ProposedView v;
        v.position = p;
        v.look_at = look_at;
        v.distance = d;
        v.in_view = kept;
        v.front_alignment = t.front.isZero() ? 1.0 : horizontal_unit(out).dot(t.front);
        if (v.front_alignment <= 0.0) {  // never from behind or edge-on
          ++plan.rejected.behind;
          continue;
        }
        std::size_t clear = 0;
        for (const Eigen::Vector3d& q : t.points)
          clear += std::none_of(occluding.begin(), occluding.end(), [&](const Box3& b) { return box_hides_point(p, q, b); });
        v.visible_fraction = static_cast<double>(clear) / static_cast<double>(t.points.size());
        if (v.visible_fraction < s.min_visible_fraction) {
          ++plan.rejected.occluded;
          continue;
        }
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
  if (plan.feasible.empty()) plan.reason = "no feasible pose: " + rejection_text(plan.rejected);
  else plan.best = plan.feasible.front();
  return plan;
}

}  // namespace

ViewPlan plan_views(const ViewPlannerInput& in, const ViewPlannerSettings& s) {
  Prepared t;
  Eigen::Vector3d front_sum = Eigen::Vector3d::Zero();
  for (const ViewTarget& vt : in.targets) {
    if (vt.box.is_empty()) continue;
    const double size = resolution_size(vt);
    t.resolved_size = t.target_box.is_empty() ? size : std::min(t.resolved_size, size);
    t.target_box.extend(vt.box);
    front_sum += horizontal_unit(vt.front);
    const std::vector<Eigen::Vector3d> p = sample_points(vt.box);
    t.points.insert(t.points.end(), p.begin(), p.end());
    t.centres.push_back(vt.box.center());
  }
  if (t.target_box.is_empty()) {
    ViewPlan plan;
    plan.reason = "no target with a box to look at";
    return plan;
  }
  t.front = horizontal_unit(front_sum);
  // With all the context in the image if some distance allows it and a pose
  // is feasible, else with one level less (the object dropped, then the
  // carrier): the targets alone are the last resort.
  for (std::size_t levels = in.context.size() + 1; levels-- > 0;) {
    Box3 view_box = t.target_box;
    std::vector<NodeId> kept;
    for (std::size_t l = 0; l < levels; ++l)
      for (const ViewObstacle& c : in.context[l])
        if (!c.box.is_empty()) {
          view_box.extend(c.box);
          kept.push_back(c.id);
        }
    ViewPlan plan = sample_views(in, s, t, view_box, kept, levels == 0);
    if (plan.best || levels == 0) return plan;
  }
  return {};  // unreachable: the loop returns at levels 0
}

}  // namespace fsg
