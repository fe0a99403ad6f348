#include "query/position_uncertainty.h"

#include <algorithm>
#include <cmath>

namespace fsg::ql {

Eigen::Matrix3d centroid_covariance(const Node& node, const PointCloud* points) {
  if (node.observation_count <= 0) return Eigen::Matrix3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  if (points && points->xyz.size() >= 2) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3f& p : points->xyz) mean += p.cast<double>();
    mean /= static_cast<double>(points->xyz.size());
    for (const Eigen::Vector3f& p : points->xyz) {
      const Eigen::Vector3d d = p.cast<double>() - mean;
      cov += d * d.transpose();
    }
    cov /= static_cast<double>(points->xyz.size() - 1);
  } else if (!node.box.is_empty()) {
    const Eigen::Vector3d e = node.box.extent();
    cov = (e.array().square() / 12.0).matrix().asDiagonal();  // a uniform fill of the box
  }
  // Points of one frame share that frame's errors (pose, depth, mask): the
  // independent samples of the centroid are the observations.
  return cov / static_cast<double>(node.observation_count);
}

std::vector<PositionFlip> selector_flips(const SceneData& scene, const OrdinalFrame& frame,
                                         const std::vector<Index>& candidates, const std::vector<Index>& selected,
                                         const ast::Selector& selector,
                                         const std::function<const Eigen::Matrix3d&(Index)>& covariance) {
  std::vector<PositionFlip> out;
  if (candidates.size() < 2 || candidates.size() > kFlipMaxCandidates || selected.empty()) return out;
  const std::pair<const char*, Eigen::Vector3d> axes[] = {{"up", frame.up}, {"right", frame.right}};
  for (Index b : candidates) {
    if (std::binary_search(selected.begin(), selected.end(), b)) continue;
    for (Index a : selected) {
      PositionFlip best;
      for (const auto& [name, u] : axes) {
        const Eigen::Vector3d ca = scene.nodes[a].centroid, cb = scene.nodes[b].centroid;
        const double gap = (cb - ca).dot(u);
        const double var = u.dot((covariance(a) + covariance(b)) * u);
        if (var <= 0) continue;
        const double sigma = std::sqrt(var);
        const double p = 0.5 * std::erfc(std::abs(gap) / sigma / std::sqrt(2.0));
        if (p < kFlipMin || p <= best.p_swap) continue;
        // The two trade places along u; everything else stays.
        const CentroidOverride moved = {{a, ca + gap * u}, {b, cb - gap * u}};
        const std::vector<Index> picked = apply_selector(scene, frame, candidates, selector, &moved);
        if (!std::binary_search(picked.begin(), picked.end(), b)) continue;
        best = {a, b, p, std::abs(gap), sigma, name};
      }
      if (best.p_swap > 0) out.push_back(best);
    }
  }
  return out;
}

}  // namespace fsg::ql
