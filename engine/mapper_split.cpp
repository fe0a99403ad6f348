// association.split_merged: a carrier node that spans two siblings is split
// by the first frame that shows them apart (docs/method.md, "Stage 2").
#include "engine/association.h"
#include "engine/mapper.h"

#include <algorithm>

namespace fsg {

namespace {

double box_area(const Eigen::Vector4d& b) { return std::max(0.0, b[2] - b[0]) * std::max(0.0, b[3] - b[1]); }

// Share of `inner`'s area inside `outer`.
double share_inside(const Eigen::Vector4d& inner, const Eigen::Vector4d& outer) {
  const double a = box_area(inner);
  if (!(a > 0)) return 0.0;
  const double iw = std::min(inner[2], outer[2]) - std::max(inner[0], outer[0]);
  const double ih = std::min(inner[3], outer[3]) - std::max(inner[1], outer[1]);
  return iw > 0 && ih > 0 ? iw * ih / a : 0.0;
}

double distance_to_box(const Eigen::Vector3d& p, const Box3& b) {
  if (b.is_empty()) return std::numeric_limits<double>::infinity();
  return (p.cwiseMax(b.min).cwiseMin(b.max) - p).norm();
}

}  // namespace

// The merged-detection guard (merged_detections) keeps a merged mask from
// growing a node over a sibling once both are nodes known apart. A node
// born from a merged mask, or grown by one before its sibling was ever a
// node, already spans both; later frames that detect the two apart match
// one detection to it and start (or match) a node for the other, and the
// spanning node would keep the sibling's points, box and units for good
// (its covisibility with the sibling's node keeps reconciliation from ever
// sorting it out). Such a frame is the evidence of the split: the node's
// projection before this frame held both detections, side by side, each a
// sizable part of it. The frame's lifted boxes divide its points: those
// nearer the other detection's box than its own (and within split_margin)
// go to the other detection's node. (The 2D containment support the merged
// masks gave the sibling's units stays: stage 4 weighs it with the units'
// distance to the now separate carriers.)
int Mapper::split_merged_nodes(const Frame& frame, const std::vector<std::size_t>& rows, const std::vector<int>& match,
                               const std::vector<NodeId>& cols, const std::vector<char>& merged,
                               const std::vector<NodeId>& node_of, const std::vector<LiftedMask>& lifted,
                               const std::function<const NodeView*(NodeId)>& before) {
  const AssociationConfig& ac = config_.association;
  int splits = 0;
  for (std::size_t r1 = 0; r1 < rows.size(); ++r1) {
    if (match[r1] < 0 || merged[r1]) continue;
    const NodeId n1 = cols[static_cast<std::size_t>(match[r1])];
    const NodeView* v1 = before(n1);
    if (!v1 || !v1->box) continue;
    const Eigen::Vector4d& b1 = *v1->box;
    const std::size_t i1 = rows[r1];
    const Eigen::Vector4d& d1 = frame.detections[i1].box;
    if (share_inside(d1, b1) < ac.merged_cover || box_area(d1) < ac.merged_min_share * box_area(b1)) continue;
    for (std::size_t r2 = 0; r2 < rows.size(); ++r2) {
      const std::size_t i2 = rows[r2];
      const NodeId n2 = node_of[i2];
      if (r2 == r1 || merged[r2] || n2 == kNoNode || n2 == n1) continue;
      const Eigen::Vector4d& d2 = frame.detections[i2].box;
      if (box_iou(d1, d2) > ac.merged_max_overlap) continue;
      if (share_inside(d2, b1) < ac.merged_cover || box_area(d2) < ac.merged_min_share * box_area(b1)) continue;
      // The other node spanning both as well: two copies of the merged
      // thing, not a split this frame can decide.
      if (const NodeView* v2 = before(n2); v2 && v2->box && share_inside(d1, *v2->box) >= ac.merged_cover) continue;
      const Box3& own = lifted[i1].box;
      const Box3& other = lifted[i2].box;
      const auto theirs = [&](const Eigen::Vector3d& p) {
        const double d = distance_to_box(p, other);
        return d <= ac.split_margin && d < distance_to_box(p, own);
      };
      MapNode& from = nodes_[static_cast<std::size_t>(n1 - 1)];
      MapNode& to = nodes_[static_cast<std::size_t>(n2 - 1)];
      const auto moving = static_cast<std::size_t>(std::count_if(
          from.points.begin(), from.points.end(), [&](const Eigen::Vector3f& p) { return theirs(p.cast<double>()); }));
      // Nothing of the sibling in it, or nothing but: not a node of two.
      if (moving == 0 || from.points.size() - moving < static_cast<std::size_t>(ac.projection_min_points)) continue;
      split_points(from, to, [&](const Eigen::Vector3f& p) { return theirs(p.cast<double>()); }, config_.fusion);
      touch(n1);
      touch(n2);
      delta_.nodes.insert(n1);
      delta_.nodes.insert(n2);
      ++splits;
      break;  // one split per node and frame: its projection has changed
    }
  }
  return splits;
}

}  // namespace fsg
