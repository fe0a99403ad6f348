// How sure a position selector's pick is (docs/query-language.md,
// "Probability, alternatives and near-misses"): each candidate's centroid
// has a measured uncertainty (its fused points' spread over the square root
// of its observation count); a pick is unclear when another candidate would
// take its place with a probability of at least kFlipMin once two centroids
// trade places along an axis of the frame.
#pragma once

#include "query/ast.h"
#include "query/positions.h"
#include "storage/store.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace fsg::ql {

constexpr double kFlipMin = 0.05;          // P(two candidates trade places) that makes a pick unclear
constexpr std::size_t kFlipMaxCandidates = 32;  // larger groups are not tested (pairs grow as n^2)

// The covariance of a node's centroid: the covariance of its fused points
// (or, without points, of a uniform fill of its box) divided by its
// observation count. Zero for a node never observed (imported graphs: no
// measured uncertainty).
Eigen::Matrix3d centroid_covariance(const Node& node, const PointCloud* points);

// A candidate that could replace a selector's pick.
struct PositionFlip {
  Index chosen{0}, other{0};
  double p_swap{0.0};   // Phi(-|gap| / sigma)
  double gap{0.0};      // metres between the two centroids along `axis`
  double sigma{0.0};    // standard deviation of that gap
  std::string axis;     // "up" or "right"
};

// The candidates outside `selected` that `selector` picks once one of them
// trades its position along up or right with a selected one, when that trade
// has P >= kFlipMin under the centroids' covariances (`covariance` of a
// candidate). At most one flip per (chosen, other) pair: the likelier axis.
std::vector<PositionFlip> selector_flips(const SceneData& scene, const OrdinalFrame& frame,
                                         const std::vector<Index>& candidates, const std::vector<Index>& selected,
                                         const ast::Selector& selector,
                                         const std::function<const Eigen::Matrix3d&(Index)>& covariance);

}  // namespace fsg::ql
