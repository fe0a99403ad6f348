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

OrdinalFrame make_frame(const Eigen::Vector3d& up, const Eigen::Vector3d& front, std::string source) {
  OrdinalFrame f;
  f.up = up;
  f.front = front.normalized();
  f.right = up.cross(f.front).normalized();
  f.source = std::move(source);
  return f;
}

OrdinalFrame toward_scene_centroid(const SceneData& scene, const Eigen::Vector3d& from, const Eigen::Vector3d& up) {
  const Eigen::Vector3d d = horizontal(scene.centroid_mean - from, up);
  if (d.norm() > 1e-6) return make_frame(up, d, "scene centroid");
  OrdinalFrame r = reference_frame(scene);
  r.source = "reference view (at the scene centroid)";
  return r;
}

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
double side_key(const Node& n, const OrdinalFrame& f, ast::Side side) {
  switch (side) {
    case ast::Side::Top: return -n.centroid.dot(f.up);
    case ast::Side::Bottom: return n.centroid.dot(f.up);
    case ast::Side::Left: return n.centroid.dot(f.right);
    case ast::Side::Right: return -n.centroid.dot(f.right);
  }
  return 0;
}

std::vector<std::vector<Index>> along(const SceneData& s, const OrdinalFrame& f, const std::vector<Index>& c,
                                      ast::Side side) {
  std::vector<std::pair<double, Index>> keyed;
  for (Index i : c) keyed.emplace_back(side_key(s.nodes[i], f, side), i);
  return tie_groups(std::move(keyed));
}

// Columns (axis = right, numbered left to right) or rows (axis = up, numbered
// top to bottom): connected components of "extents overlap or the gap is at
// most max(0.5 x median extent, 2 cm)". On intervals that relation's
// components are exactly what a sweep over the sorted starts merges.
std::vector<std::vector<Index>> groups_along(const SceneData& s, const OrdinalFrame& f, const std::vector<Index>& c,
                                             bool columns) {
  if (c.empty()) return {};
  const Eigen::Vector3d axis = columns ? f.right : Eigen::Vector3d(-f.up);  // rows: top first
  struct Item {
    double lo, hi;
    Index i;
  };
  std::vector<Item> items;
  std::vector<double> extents;
  for (Index i : c) {
    auto [lo, hi] = box_interval(s.nodes[i].box, axis);
    items.push_back({lo, hi, i});
    extents.push_back(hi - lo);
  }
  std::nth_element(extents.begin(), extents.begin() + static_cast<long>(extents.size() / 2), extents.end());
  double median = extents[extents.size() / 2];
  if (extents.size() % 2 == 0) {
    const double upper = median;
    const double lower = *std::max_element(extents.begin(), extents.begin() + static_cast<long>(extents.size() / 2));
    median = 0.5 * (lower + upper);
  }
  const double gap = std::max(0.5 * median, kGroupGapMin);
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.lo < b.lo || (a.lo == b.lo && a.i < b.i); });
  std::vector<std::vector<Index>> groups;
  double reach = 0;
  for (const Item& it : items) {
    if (groups.empty() || it.lo - reach > gap + 1e-12) groups.emplace_back(), reach = it.hi;
    groups.back().push_back(it.i);
    reach = std::max(reach, it.hi);
  }
  return groups;
}

}  // namespace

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
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const Eigen::Vector3d offset = mean - horizontal(pc, up);
    const bool offset_ok = offset.norm() >= kChildrenOffsetMin;
    // Children on a line through P's face give a left-right axis; when they are
    // stacked (no horizontal spread) the axis is undefined and only the offset
    // toward the children says where the face is.
    if (eig.eigenvalues()(2) > kTieDistance * kTieDistance) {
      const Eigen::Vector3d axis = horizontal(eig.eigenvectors().col(2), up).normalized();
      Eigen::Vector3d normal = up.cross(axis).normalized();
      if (!offset_ok) return toward_scene_centroid(scene, pc, up);
      if (normal.dot(offset) < 0) normal = -normal;
      return make_frame(up, normal, "part children");
    }
    if (offset_ok) return make_frame(up, offset, "part children (stacked)");
  }
  return toward_scene_centroid(scene, pc, up);
}

std::vector<Index> apply_selector(const SceneData& s, const OrdinalFrame& f, std::vector<Index> c,
                                  const ast::Selector& sel) {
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
        const double r = s.nodes[i].centroid.dot(f.right), u = s.nodes[i].centroid.dot(f.up);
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
