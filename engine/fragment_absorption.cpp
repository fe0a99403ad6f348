#include "engine/fragment_absorption.h"

#include <algorithm>

namespace fsg {
namespace {

constexpr double kMinExtent = 0.001;  // m: a planar slice still has a volume

double floored_volume(const Box3& b) {
  if (b.is_empty()) return 0.0;
  double v = 1.0;
  for (int axis = 0; axis < 3; ++axis) v *= std::max(kMinExtent, b.max[axis] - b.min[axis]);
  return v;
}

}  // namespace

double box_share_inside(const Box3& small, const Box3& large, double pad) {
  if (small.is_empty() || large.is_empty()) return 0.0;
  double inside = 1.0, whole = 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double mid = 0.5 * (small.min[axis] + small.max[axis]);
    const double half = 0.5 * std::max(kMinExtent, small.max[axis] - small.min[axis]);
    const double lo = mid - half, hi = mid + half;
    whole *= hi - lo;
    inside *= std::max(0.0, std::min(hi, large.max[axis] + pad) - std::max(lo, large.min[axis] - pad));
  }
  return inside / whole;
}

bool fragment_inside(const MapNode& a, const MapNode& b, const MergeEvidence& e,
                     const std::function<double(const std::string&, const std::string&)>& J,
                     const ReconcileConfig& c) {
  if (!(c.inside_share > 0) || !e.same_role || e.covisible || e.nested || a.role == Role::Unit) return false;
  if (!(a.label == b.label || J(a.label, b.label) >= c.inside_min_label_similarity)) return false;
  const bool a_smaller = floored_volume(a.box) < floored_volume(b.box);
  const MapNode& small = a_smaller ? a : b;
  const MapNode& large = a_smaller ? b : a;
  return box_share_inside(small.box, large.box, c.overlap_radius) >= c.inside_share;
}

}  // namespace fsg
