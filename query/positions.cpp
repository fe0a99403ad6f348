#include "query/positions.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace fsg::ql {
namespace {

Eigen::Vector3d horizontal(const Eigen::Vector3d& v, const Eigen::Vector3d& up) { return v - v.dot(up) * up; }

Eigen::Vector3d unit_up(const Scene& s) {
  const double n = s.up.norm();
  return n > 1e-9 ? Eigen::Vector3d(s.up / n) : Eigen::Vector3d(0, 0, 1);
}

// Any horizontal unit vector, for degenerate cases.
Eigen::Vector3d fallback_front(const Eigen::Vector3d& up) {
  Eigen::Vector3d f = horizontal(Eigen::Vector3d(0, -1, 0), up);
  if (f.norm() < 1e-6) f = horizontal(Eigen::Vector3d(1, 0, 0), up);
  return f.normalized();
}

// Centroids as the selectors read them: the stored ones, or some moved
// (position uncertainty: what a selector picks once centroids move).
struct Positions {
  const SceneData& s;
  const CentroidOverride* moved;
  Eigen::Vector3d operator()(Index i) const {
    if (moved)
      for (const auto& [k, c] : *moved)
        if (k == i) return c;
    return s.nodes[i].centroid;
  }
};

// Tie groups along a coordinate: sorted by `key` ascending; consecutive
// values within kTieDistance share a rank.
std::vector<std::vector<Index>> tie_groups(std::vector<std::pair<double, Index>> keyed) {
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::vector<Index>> groups;
  double last = 0;
  for (const auto& [k, i] : keyed) {
    if (groups.empty() || k - last > kTieDistance) groups.emplace_back();
    groups.back().push_back(i);
    last = k;
  }
  return groups;
}

std::vector<Index> pick(const std::vector<std::vector<Index>>& groups, int k) {
  const long n = static_cast<long>(groups.size());
  const long at = k > 0 ? k - 1 : n + k;
  if (at < 0 || at >= n) return {};
  return groups[static_cast<std::size_t>(at)];
}

std::vector<Index> pick_middle(const std::vector<std::vector<Index>>& groups) {
  if (groups.empty()) return {};
  const std::size_t n = groups.size();
  std::vector<Index> out = groups[(n - 1) / 2];
  if (n % 2 == 0) out.insert(out.end(), groups[n / 2].begin(), groups[n / 2].end());
  return out;
}

// Signed coordinate that increases toward `side`'s opposite, so ascending
// order starts at `side` (top first, left first, ...).
double side_key(const Eigen::Vector3d& c, const OrdinalFrame& f, ast::Side side) {
  switch (side) {
    case ast::Side::Top: return -c.dot(f.up);
    case ast::Side::Bottom: return c.dot(f.up);
    case ast::Side::Left: return c.dot(f.right);
    case ast::Side::Right: return -c.dot(f.right);
  }
  return 0;
}

std::vector<std::vector<Index>> along(const Positions& pos, const OrdinalFrame& f, const std::vector<Index>& c,
                                      ast::Side side) {
  std::vector<std::pair<double, Index>> keyed;
  for (Index i : c) keyed.emplace_back(side_key(pos(i), f, side), i);
  return tie_groups(std::move(keyed));
}

// Columns (axis = right, numbered left to right) or rows (axis = up, numbered
// top to bottom) by natural breaks: sorted along the axis, a new group starts
// at a gap between consecutive centroids that exceeds both
// max(kGroupGapMin, kGroupExtentShare x the median extent on the axis) and
// kGroupLargestShare x the largest gap.
std::vector<std::vector<Index>> groups_along(const Positions& pos, const OrdinalFrame& f, const std::vector<Index>& c,
                                             bool columns) {
  const SceneData& s = pos.s;
  if (c.empty()) return {};
  const Eigen::Vector3d axis = columns ? f.right : Eigen::Vector3d(-f.up);  // rows: top first
  std::vector<std::pair<double, Index>> keyed;
  std::vector<double> extents;
  for (Index i : c) {
    keyed.emplace_back(pos(i).dot(axis), i);
    const auto [lo, hi] = box_interval(s.nodes[i].box, axis);
    extents.push_back(hi - lo);
  }
  std::sort(keyed.begin(), keyed.end());
  std::sort(extents.begin(), extents.end());
  const std::size_t n = extents.size();
  const double median = n % 2 ? extents[n / 2] : 0.5 * (extents[n / 2 - 1] + extents[n / 2]);
  double largest = 0;
  for (std::size_t k = 1; k < keyed.size(); ++k) largest = std::max(largest, keyed[k].first - keyed[k - 1].first);
  const double floor = std::max(kGroupGapMin, kGroupExtentShare * median);
  std::vector<std::vector<Index>> groups(1);
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    const double gap = k ? keyed[k].first - keyed[k - 1].first : 0.0;
    if (k && gap > floor && gap > kGroupLargestShare * largest) groups.emplace_back();
    groups.back().push_back(keyed[k].second);
  }
  return groups;
}

}  // namespace

OrdinalFrame make_frame(const Eigen::Vector3d& up, const Eigen::Vector3d& front, std::string source) {
  OrdinalFrame f;
  f.up = up;
  f.front = front.normalized();
  f.right = up.cross(f.front).normalized();
  f.source = std::move(source);
  return f;
}

std::pair<double, double> box_interval(const Box3& box, const Eigen::Vector3d& axis) {
  const double c = box.center().dot(axis);
  const double h = 0.5 * (box.extent().array() * axis.array().abs()).sum();
  return {c - h, c + h};
}

OrdinalFrame reference_frame(const SceneData& scene) {
  const Eigen::Vector3d up = unit_up(scene.scene);
  Eigen::Vector3d view(0, 1, 0);
  if (scene.scene.reference_view) view = scene.scene.reference_view->view_direction();
  // The viewer looks along `view`; what they see faces them: front = -view.
  Eigen::Vector3d front = -horizontal(view, up);
  if (front.norm() < 1e-6) front = fallback_front(up);
  return make_frame(up, front, "reference view");
}

OrdinalFrame parent_frame(const SceneData& scene, Index parent, const std::vector<Eigen::Vector3d>& camera_positions,
                          const std::vector<Index>& part_children) {
  const Eigen::Vector3d up = unit_up(scene.scene);
  const Eigen::Vector3d pc = scene.nodes[parent].centroid;
  if (!camera_positions.empty()) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& cam : camera_positions) {
      const Eigen::Vector3d h = horizontal(cam - pc, up);
      if (h.norm() > 1e-9) sum += h.normalized();
    }
    if (sum.norm() > 1e-9) return make_frame(up, sum, "cameras");
  }
  if (part_children.size() >= 2) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (Index c : part_children) mean += horizontal(scene.nodes[c].centroid, up);
    mean /= static_cast<double>(part_children.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (Index c : part_children) {
      const Eigen::Vector3d d = horizontal(scene.nodes[c].centroid, up) - mean;
      cov += d * d.transpose();
    }
    // The left-right axis: the children's horizontal principal axis; front is
    // its horizontal normal on the children's side of P. Children centred on
    // P (a lid's knob) or stacked (drawers in one column) leave the side open.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const Eigen::Vector3d axis = horizontal(eig.eigenvectors().col(2), up);
    if (axis.norm() > 1e-9) {
      const Eigen::Vector3d a = axis.normalized();
      double lo = INFINITY, hi = -INFINITY;
      for (Index c : part_children) {
        const double t = scene.nodes[c].centroid.dot(a);
        lo = std::min(lo, t), hi = std::max(hi, t);
      }
      const Eigen::Vector3d normal = up.cross(a).normalized();
      const double offset = (mean - horizontal(pc, up)).dot(normal);
      if (hi - lo >= kChildrenSpreadMin && std::abs(offset) >= kChildrenOffsetMin)
        return make_frame(up, offset > 0 ? normal : Eigen::Vector3d(-normal), "part children");
    }
  }
  return reference_frame(scene);
}

std::vector<Index> apply_selector(const SceneData& scene, const OrdinalFrame& f, std::vector<Index> c,
                                  const ast::Selector& sel, const CentroidOverride* moved) {
  const Positions s{scene, moved};
  std::vector<Index> out;
  using K = ast::Selector::Kind;
  switch (sel.kind) {
    case K::Along:
      out = pick(along(s, f, c, sel.side), sel.index);
      break;
    case K::Middle: {
      // The axis the candidates spread most along.
      double lo_r = INFINITY, hi_r = -INFINITY, lo_u = INFINITY, hi_u = -INFINITY;
      for (Index i : c) {
        const double r = s(i).dot(f.right), u = s(i).dot(f.up);
        lo_r = std::min(lo_r, r), hi_r = std::max(hi_r, r), lo_u = std::min(lo_u, u), hi_u = std::max(hi_u, u);
      }
      out = pick_middle(along(s, f, c, hi_r - lo_r >= hi_u - lo_u ? ast::Side::Left : ast::Side::Top));
      break;
    }
    case K::Reading: {
      std::vector<std::vector<Index>> order;
      for (const std::vector<Index>& row : groups_along(s, f, c, false))
        for (std::vector<Index>& g : along(s, f, row, ast::Side::Left)) order.push_back(std::move(g));
      out = pick(order, sel.index);
      break;
    }
    case K::Corner: {
      const std::vector<Index> column = pick(groups_along(s, f, c, true), sel.horizontal == ast::Side::Left ? 1 : -1);
      out = pick(along(s, f, column, sel.side), 1);
      break;
    }
    case K::Group: {
      const auto groups = groups_along(s, f, c, sel.columns);
      out = sel.group_middle ? pick_middle(groups) : pick(groups, sel.index);
      break;
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace fsg::ql
