// A map node under construction and its update from one matched detection:
// voxel fusion of the points (first point per voxel kept; the voxel doubles
// when the cloud exceeds max_points), per-axis median centroid, axis-aligned
// box of the fused points, histogram EMA h <- normalise(keep h + (1-keep) h_obs),
// and label votes weighted by detection score (the label is the top vote).
#pragma once

#include "engine/config.h"
#include "engine/existence.h"
#include "engine/frame.h"
#include "engine/lifting.h"
#include "engine/voxel_key_set.h"

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace fsg {

struct MapNode {
  NodeId id{kNoNode};
  Role role{Role::Object};
  std::map<std::string, double> label_votes;
  std::string label;
  double score_sum{0.0};
  std::vector<Eigen::Vector3f> points;
  std::vector<Rgb> colors;  // same length as points, or empty
  double voxel{0.005};
  Eigen::Vector3d centroid{Eigen::Vector3d::Zero()};
  Box3 box;
  std::vector<float> histogram;
  std::int64_t observations{0};
  FrameIndex first_frame{kNoFrame};
  FrameIndex last_frame{kNoFrame};
  std::vector<FrameIndex> frames;  // frames it was matched in, increasing
  // Per frame it was matched in, its own detection's 2D box (x0 y0 x1 y1),
  // with (their union) those of the nodes it absorbed that were views of it.
  std::map<FrameIndex, Eigen::Vector4d> frame_boxes;
  // Per frame, the union of the 2D boxes of the detections it took over from
  // absorbed nodes named as something else (a false-positive "kettle" taken
  // in on its points): not sightings of this node for the covisibility test
  // (reconcile.sighting_min_label_similarity; docs/method.md, "Reconciliation").
  std::map<FrameIndex, Eigen::Vector4d> absorbed_boxes;
  ExistenceEvidence existence;     // per frame: detected (+) or should have been seen (-)
  // Per frame it was detected in by a mask clear of the image border, that
  // mask's area times the squared depth (pixels m^2: the apparent size, up to
  // the viewing angle, at 1 m), with those of the nodes it absorbed: what the
  // front end's masks say the thing's size is (existence.area_from_detections).
  std::map<FrameIndex, double> mask_sizes;
  double existence_sum{0.0};       // the sum of `existence` (kept by set_existence and absorb)
  NodeId merged_into{kNoNode};     // reconciliation moved it into this node

  bool alive() const { return merged_into == kNoNode; }
  double score() const { return observations > 0 ? score_sum / double(observations) : 0.0; }
  // Rebuilds the voxel index after loading points (resume).
  void reindex();

  VoxelKeySet voxel_keys;
  // centroid and box are those of `points` as they are (set by fusion and
  // absorb; false after loading a state, whose stored box and centroid the
  // next fusion recomputes from the points).
  bool geometry_current{false};
};

// Sets the existence evidence of one frame (replacing that frame's), keeping existence_sum.
void set_existence(MapNode& node, FrameIndex frame, double evidence);

// Starts a node from a lifted detection.
MapNode make_node(NodeId id, Role role, const std::string& label, double score, const LiftedMask& lifted,
                  FrameIndex frame, const FusionConfig& config);
// Fuses a matched detection into the node.
void fuse(MapNode& node, const std::string& label, double score, const LiftedMask& lifted, FrameIndex frame,
          const FusionConfig& config);
// The node's label from its score-weighted votes: votes of labels with the
// same key (`key`, e.g. the interactability map's entry: "oven control
// panel" and "control panel") are pooled; the best pooled group whose key is
// not empty wins when it holds at least `known_share` of all votes (a label
// the map can reason about), else the best group; within the group, the most
// voted label (ties: alphabetical). Without `key` every label is its own group.
//
// With `J` and `pool_similarity` > 0, one thing's names are pooled first
// (docs/method.md, "Stage 2": the label): groups with labels whose J exceeds
// `pool_similarity` (the evaluation's node-hit threshold, 0.75: names it takes
// for one thing) form a cluster, except a generic name (a group near two
// groups that are not near each other: "furniture" near "cabinet" and
// "dresser"), which stays alone. The rule above then chooses among clusters
// (a cluster counts as known through its best known group), and takes the
// chosen cluster's best known group, else its most voted one. So "dresser"
// 2.45 and "drawer chest" 1.34 (J 0.765) outweigh a confusion "nightstand"
// 3.64 (J 0.52 to both): the label is "dresser". Only the 16 most voted
// groups are pooled (a bound on the J tests per fusion).
// With `part_word_names` (the map's part words: "hardware" names a handle or
// a knob), a part word's votes go first to the most voted group of a type it
// names, when the node has one: "hardware" 8.56 and "knob" 1.61 make "knob".
std::string choose_label(const std::map<std::string, double>& votes,
                         const std::function<std::string(const std::string&)>& key, double known_share,
                         const std::function<double(const std::string&, const std::string&)>& J = {},
                         double pool_similarity = 0.0,
                         const std::function<std::set<std::string>(const std::string&)>& part_word_names = {});

// The smallest 2D box (x0 y0 x1 y1) holding both.
Eigen::Vector4d box2d_union(const Eigen::Vector4d& a, const Eigen::Vector4d& b);

// Reconciliation: moves everything `other` holds into `survivor` — points
// (re-voxelised at the survivor's voxel, then capped), label votes and score
// sums (added), observation counts and frames (united; a frame's 2D boxes
// by their union, below), the histogram
// (weighted by observations), existence evidence (merge_evidence) — and
// marks `other` merged into it (its points are released). 2D boxes, per
// frame by their union: `other`'s own join the survivor's own when
// `sightings` (a view of the same thing), else its absorbed_boxes; `other`'s
// absorbed ones join its absorbed_boxes.
void absorb(MapNode& survivor, MapNode& other, const FusionConfig& config, bool sightings = false);

// Moves the points of `from` for which `moves` holds (with their colours)
// into `to` (voxel-fused at to's voxel, then capped) and refreshes both
// nodes' centroid and box; nothing else changes (a node split in two by a
// frame that saw its halves apart: association.split_merged). Returns the
// number of points taken from `from`.
std::size_t split_points(MapNode& from, MapNode& to, const std::function<bool(const Eigen::Vector3f&)>& moves,
                         const FusionConfig& config);

}  // namespace fsg
