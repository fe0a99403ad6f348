// Ordinals and positions (`[2]`, `[top]`, `[left column]`, ...): the frame of a
// parent (up, front, right) and the selection rules of docs/query-language.md.
#pragma once

#include "query/ast.h"
#include "query/scene_data.h"

#include <string>
#include <vector>

namespace fsg::ql {

struct OrdinalFrame {
  Eigen::Vector3d up{0, 0, 1};
  Eigen::Vector3d front{0, -1, 0};
  Eigen::Vector3d right{1, 0, 0};  // up x front: the right hand of a person facing the parent
  std::string source;              // "cameras", "part children", "reference view"
};

// The frame with this up and (normalised) front; right = up x front.
OrdinalFrame make_frame(const Eigen::Vector3d& up, const Eigen::Vector3d& front, std::string source);

// Constants of the position rules (documented in docs/query-language.md).
constexpr double kTieDistance = 0.01;        // candidates within 1 cm on an axis are tied
// Columns/rows (natural breaks): a group starts at a gap between consecutive
// centroids larger than max(kGroupGapMin, kGroupExtentShare x median extent)
// and than kGroupLargestShare x the largest gap.
constexpr double kGroupGapMin = 0.02;
constexpr double kGroupExtentShare = 0.5;
constexpr double kGroupLargestShare = 0.5;
// P's front from its part children is determined only when their mean lies at
// least this far in front of or behind P's centroid along the normal...
constexpr double kChildrenOffsetMin = 0.05;
// ...and they spread at least this far along the left-right axis.
constexpr double kChildrenSpreadMin = 0.10;

// P's frame: from the cameras that observed it (camera_positions), else from
// its part children's centroids when they determine a side, else facing the
// viewer of the scene's reference view.
OrdinalFrame parent_frame(const SceneData& scene, Index parent, const std::vector<Eigen::Vector3d>& camera_positions,
                          const std::vector<Index>& part_children);
// The frame of the scene's reference view (for terms with no parent in the query).
OrdinalFrame reference_frame(const SceneData& scene);

// Centroids to read instead of the stored ones (a few nodes, moved).
using CentroidOverride = std::vector<std::pair<Index, Eigen::Vector3d>>;

// Applies one selector to `candidates` (order of the result: by id), reading
// the centroids of `moved` from it instead of the scene.
std::vector<Index> apply_selector(const SceneData& scene, const OrdinalFrame& frame, std::vector<Index> candidates,
                                  const ast::Selector& selector, const CentroidOverride* moved = nullptr);

// Interval of a box projected onto a unit axis.
std::pair<double, double> box_interval(const Box3& box, const Eigen::Vector3d& axis);

}  // namespace fsg::ql
