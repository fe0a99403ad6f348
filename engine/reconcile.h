// Duplicate reconciliation (a project extension; docs/method.md,
// "Reconciliation"): the evidence that two map nodes are one physical thing,
// the merge rule, and the spatial hash that finds candidate pairs without
// looking at the whole map.
#pragma once

#include "engine/config.h"
#include "engine/node_fusion.h"

#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

namespace fsg {

// Share of a's points (evenly sampled to at most max_points) that lie within
// `radius` of some point of b. 0 when either is empty.
double point_overlap(const std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b, double radius,
                     int max_points);

// Two sorted frame lists share a frame.
bool share_a_frame(const std::vector<FrameIndex>& a, const std::vector<FrameIndex>& b);

// The frames two nodes were both matched in: none; all nested (in each, the
// smaller of their two detection boxes lies at least `nested_share` of its
// area inside the other: one thing's detection inside the other's, a wrong
// association rather than two things side by side); or some apart (a frame
// whose boxes are not nested, or not known). nested_share <= 0: every shared
// frame is apart. A node's box in a frame is its own detection's; a frame in
// which one of them has only boxes taken over from nodes it absorbed
// (MapNode::absorbed_boxes) is not a shared sighting, unless
// `count_absorbed` (then a frame's box is the union of its own and absorbed).
enum class SharedFrames { None, Nested, Apart };
SharedFrames shared_frames(const MapNode& a, const MapNode& b, double nested_share, bool count_absorbed = false);
// Share of the smaller box's area inside the larger (x0 y0 x1 y1); 0 for empty boxes.
double nested_fraction(const Eigen::Vector4d& a, const Eigen::Vector4d& b);

// The box of the points between the per-axis quantiles q and 1 - q, from at
// most max_points evenly sampled points (q <= 0: the full box of all points).
Box3 quantile_box(const std::vector<Eigen::Vector3f>& points, double q, int max_points);

// Label compatibility: the best J over the labels holding at least
// `vote_share` of each node's score-weighted votes (so a node seen as
// "cooker" and "oven" matches one seen as "oven").
double label_compatibility(const MapNode& a, const MapNode& b,
                           const std::function<double(const std::string&, const std::string&)>& J, double vote_share);

struct MergeEvidence {
  bool same_role{false};     // else only a carrier and a unit with reconcile.cross_role
  bool covisible{false};     // matched to two detections of one frame side by side: two things, never merged
  bool nested{false};        // seen in one frame only nested (SharedFrames::Nested): labels and sizes must agree
  double label{0.0};         // label_compatibility
  double containment{0.0};   // share of the smaller node's points near the larger's
  double reverse{0.0};       // share of the larger node's points near the smaller's
  double growth{0.0};        // union box volume / larger node's box volume (quantile boxes)
  bool merge{false};
};

// The evidence and the rule (ReconcileConfig). "Smaller" is the node whose
// fused cloud covers less surface, points x voxel^2 (ties: the higher id).
MergeEvidence merge_evidence(const MapNode& a, const MapNode& b,
                             const std::function<double(const std::string&, const std::string&)>& J,
                             const ReconcileConfig& c);

// Whether the detections of `other`, merged into `survivor`, are sightings of
// it for the covisibility test (MapNode::frame_boxes, else absorbed_boxes):
// a node named as the survivor is (J of the top labels >=
// sighting_min_label_similarity) was a view of it; one named as something
// else (a false-positive "kettle" on a cabinet run) was not. Always with
// count_absorbed_sightings.
bool views_of_one_thing(const MapNode& survivor, const MapNode& other,
                        const std::function<double(const std::string&, const std::string&)>& J,
                        const ReconcileConfig& c);

// A pair that passed merge_evidence in a reconciliation round (a < b);
// strength = containment + reverse.
struct MergeCandidate {
  double strength;
  NodeId a, b;
};
// The order a round merges its pairs in, each node at most once: the
// strongest evidence first, then by ids (a, then b).
void order_merge_candidates(std::vector<MergeCandidate>& pairs);
// Which of two nodes being merged survives: the one with more observations,
// then the lower id. True: `a`.
bool first_survives(const MapNode& a, const MapNode& b);

// A cell of a regular 3D grid, and its hash.
struct GridCell {
  std::int64_t x, y, z;
  bool operator==(const GridCell& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct GridCellHash {
  std::size_t operator()(const GridCell& k) const;
};

// Node ids by the grid cells their boxes cover; a query returns the ids
// whose boxes come within `margin` of a box, sorted. Boxes covering more
// than kMaxCells cells are kept in a short list tested one by one.
class SpatialHash {
 public:
  explicit SpatialHash(double cell = 0.25) : cell_(cell) {}
  void set(NodeId id, const Box3& box);  // inserts or moves
  void erase(NodeId id);
  std::vector<NodeId> near(const Box3& box, double margin) const;
  void clear();
  static constexpr std::int64_t kMaxCells = 4096;

 private:
  std::int64_t cell_count(const Box3& box) const;
  template <class F>
  void cells(const Box3& box, F&& f) const;
  double cell_;
  std::unordered_map<GridCell, std::vector<NodeId>, GridCellHash> grid_;
  std::unordered_map<NodeId, Box3> boxes_;
  std::vector<NodeId> large_;
};

}  // namespace fsg
