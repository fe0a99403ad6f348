#include "engine/association.h"

#include "engine/visibility.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace fsg {

double gaussian_kernel(double d, double sigma) { return std::exp(-d * d / (2.0 * sigma * sigma)); }

double association_score(const ScoreTerms& t, const AssociationConfig& c) {
  return c.w_iou * t.iou + c.w_geo * gaussian_kernel(t.dist, c.sigma) + c.w_app * t.cos + c.w_sem * t.sem;
}

double distance_gate(double diagonal, const AssociationConfig& c) {
  return std::max(c.tau_d_floor, std::min(c.tau_d_max, c.tau_d_diag_factor * diagonal));
}

GateResult gate(const ScoreTerms& t, double score, double node_diagonal, const AssociationConfig& c) {
  if (!(t.dist < distance_gate(node_diagonal, c))) return GateResult::TooFar;
  if (!(t.iou > 0.0)) return GateResult::NoOverlap;
  if (!(score >= c.tau_ass)) return GateResult::LowScore;
  return GateResult::Pass;
}

double box_iou(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  const double aw = a[2] - a[0], ah = a[3] - a[1], bw = b[2] - b[0], bh = b[3] - b[1];
  if (!(aw > 0 && ah > 0 && bw > 0 && bh > 0)) return 0.0;
  const double iw = std::min(a[2], b[2]) - std::max(a[0], b[0]);
  const double ih = std::min(a[3], b[3]) - std::max(a[1], b[1]);
  if (iw <= 0 || ih <= 0) return 0.0;
  const double inter = iw * ih;
  return inter / (aw * ah + bw * bh - inter);
}

double cosine(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.empty() || a.size() != b.size()) return 0.0;
  double ab = 0, aa = 0, bb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ab += double(a[i]) * b[i];
    aa += double(a[i]) * a[i];
    bb += double(b[i]) * b[i];
  }
  if (aa <= 0 || bb <= 0) return 0.0;
  return ab / std::sqrt(aa * bb);
}

bool touches_border(const Eigen::Vector4d& box, const CameraIntrinsics& K, double margin) {
  return box[0] <= margin || box[1] <= margin || box[2] >= K.width - margin || box[3] >= K.height - margin;
}

std::optional<Eigen::Vector4d> projected_box(const std::vector<Eigen::Vector3f>& points, const Frame& frame,
                                             const CameraIntrinsics& K, const AssociationConfig& c,
                                             Eigen::Vector3d* visible_median) {
  const NodeView v = view_node(points, frame, K, c);
  if (visible_median && v.box) *visible_median = v.visible_median;
  return v.box;
}

std::vector<int> max_weight_matching(int rows, int cols, const std::vector<WeightedPair>& pairs) {
  std::vector<int> match(static_cast<std::size_t>(std::max(0, rows)), -1);
  if (pairs.empty()) return match;
  // Compact to the rows and columns that have pairs.
  std::map<int, int> rmap, cmap;
  for (const auto& p : pairs) {
    if (p.row < 0 || p.row >= rows || p.col < 0 || p.col >= cols || !(p.weight > 0)) continue;
    rmap.emplace(p.row, 0);
    cmap.emplace(p.col, 0);
  }
  std::vector<int> rback, cback;
  for (auto& [r, i] : rmap) { i = static_cast<int>(rback.size()); rback.push_back(r); }
  for (auto& [cc, i] : cmap) { i = static_cast<int>(cback.size()); cback.push_back(cc); }
  const int n = static_cast<int>(std::max(rback.size(), cback.size()));
  if (n == 0) return match;
  // Square cost matrix: cost = -weight for a pair, 0 for "no pair" (a zero
  // entry in the optimum means unmatched), so the minimum cost is the maximum weight.
  std::vector<double> cost(static_cast<std::size_t>(n) * n, 0.0);
  std::vector<char> real(static_cast<std::size_t>(n) * n, 0);
  for (const auto& p : pairs) {
    if (!rmap.count(p.row) || !cmap.count(p.col)) continue;
    const std::size_t k = static_cast<std::size_t>(rmap[p.row]) * n + cmap[p.col];
    if (!real[k] || -p.weight < cost[k]) cost[k] = -p.weight;
    real[k] = 1;
  }
  // Hungarian algorithm (shortest augmenting paths with potentials), O(n^3).
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<int> p(n + 1, 0), way(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<char> used(n + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = cost[static_cast<std::size_t>(i0 - 1) * n + (j - 1)] - u[i0] - v[j];
        if (cur < minv[j]) { minv[j] = cur; way[j] = j0; }
        if (minv[j] < delta) { delta = minv[j]; j1 = j; }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) { u[p[j]] += delta; v[j] -= delta; }
        else minv[j] -= delta;
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  for (int j = 1; j <= n; ++j) {
    const int i = p[j] - 1, jj = j - 1;
    if (i < 0 || i >= static_cast<int>(rback.size()) || jj >= static_cast<int>(cback.size())) continue;
    if (!real[static_cast<std::size_t>(i) * n + jj]) continue;
    match[static_cast<std::size_t>(rback[i])] = cback[jj];
  }
  return match;
}

}  // namespace fsg
