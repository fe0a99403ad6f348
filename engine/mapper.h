// The per-frame pipeline (stages 1-3) with stage 4 on demand: feed posed
// frames with their detections one at a time, read the graph at any point.
// Pure: no I/O. The driver (ingest/pipeline) writes what changed to the store.
#pragma once

#include "engine/config.h"
#include "engine/edge_posterior.h"
#include "engine/frame.h"
#include "engine/interactability.h"
#include "engine/node_fusion.h"
#include "engine/reconcile.h"
#include "engine/lifting.h"
#include "engine/visibility.h"

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace fsg {

// J(a, b) in [0, 1]. The driver passes fsg::LabelSimilarity; tests pass their own.
using LabelSimilarityFn = std::function<double(const std::string&, const std::string&)>;
// Used when none is given: 1 for equal normalised labels, else the Jaccard
// overlap of their word sets (plural "s" stripped).
double token_label_similarity(const std::string& a, const std::string& b);

struct StageTimes {
  double lifting{0}, association{0}, edges{0}, hierarchy{0}, reconciliation{0};  // seconds, summed over calls
};

struct FrameReport {
  FrameIndex frame{0};
  int detections{0};
  int lifted{0};        // detections with 3D points
  int matched{0};       // fused into existing nodes
  int created{0};       // started new nodes
  int edge_candidates{0};
  int fallback_scores{0};
  int merged{0};        // nodes merged into others by reconciliation after this frame
  int merged_detections{0};  // detections of two known nodes as one, left out (association.merged_guard)
  int split_nodes{0};        // carrier nodes that spanned two siblings, split (association.split_merged)
};

// What changed since the last take_delta(): the driver's unit of writing.
struct MapperDelta {
  std::set<NodeId> nodes;     // created, fused, merged into, or merged away
  std::set<NodeId> children;  // candidate distribution re-solved or merged
  std::set<NodeId> existence; // existence evidence changed (nodes not in `nodes` too)
  std::vector<Observation> observations;
  std::vector<CandidateSnapshot> history;
  std::vector<NodeMerge> merges;  // in the order they were made
};

class Mapper {
 public:
  Mapper(EngineConfig config, InteractabilityMap map, CameraIntrinsics intrinsics, LabelSimilarityFn J = {});

  // Stages 1-3 for one frame, node existence, and every
  // reconcile.every_frames frames a reconciliation pass over the nodes
  // changed since the last one. Throws std::invalid_argument naming the
  // frame when the depth image does not match the intrinsics.
  FrameReport process(const Frame& frame);
  // The end of an ingest: reconciliation over all nodes until nothing
  // merges (then shape with edges(true)). Returns the number of merges.
  int reconcile_all();

  // Nodes, edges (stage 4 applied when `shaped`), current candidates, and
  // optionally geometry; the Scene part is left for the caller. Observations
  // and candidate history are not kept in memory (see take_delta).
  SceneGraph graph(bool with_geometry, bool shaped) const;
  std::vector<Edge> edges(bool shaped) const;
  // The node as the graph holds it (no scene, no external id).
  Node describe(const MapNode& v) const;
  // P(exists) (existence.*) and whether it is below existence.tentative_below.
  double existence(NodeId id) const;
  bool tentative(NodeId id) const;
  // Every reconciliation merge so far, in order.
  const std::vector<NodeMerge>& merges() const { return merges_; }
  // Nodes with a candidate-parent distribution (the children edges() decides).
  std::vector<NodeId> fine_nodes() const;
  std::vector<Candidate> candidates(NodeId child) const;
  // Any node ever made, merged ones included (check alive()).
  const MapNode* node(NodeId id) const;
  std::size_t node_count() const { return nodes_.size() - merges_.size(); }  // alive nodes
  std::size_t id_count() const { return nodes_.size(); }
  // The alive node that holds `id` now (itself unless merged away).
  NodeId current(NodeId id) const;
  // Children that currently have a parent (cheap; stage 4 does not change it).
  std::size_t edge_count() const;

  MapperDelta take_delta();

  // Exact snapshot of the engine state (for resume); load into a Mapper built
  // with the same config. Throws std::invalid_argument on a bad snapshot.
  // Without points the snapshot stays small; load_state then asks `points`
  // for each node's fused cloud (the store keeps them as node geometry).
  std::vector<std::uint8_t> save_state(bool with_points = true) const;
  void load_state(const std::vector<std::uint8_t>& bytes,
                  const std::function<PointCloud(NodeId)>& points = {});

  const StageTimes& times() const { return times_; }
  StageTimes& mutable_times() { return times_; }
  std::int64_t frames_processed() const { return frames_processed_; }
  const EngineConfig& config() const { return config_; }
  const InteractabilityMap& interactability() const { return map_; }

 private:
  double similarity(const std::string& a, const std::string& b) const;
  void append_remote_edges(std::vector<Edge>& out) const;  // after the part edges
  void append_sole_target_edges(std::vector<Edge>& out) const;  // edges.sole_remote_target
  void holding_parent(const MapNode& child, const EdgePosterior& p, EdgeDecision& d) const;  // hierarchy.holding_parent
  // Stage 4 for units with no candidate parent (hierarchy.orphan_units).
  void append_orphan_edges(std::vector<Edge>& out, const std::map<NodeId, std::size_t>& edge_of) const;
  // Stage 4 for parts still without a part edge: the object holding them (hierarchy.contained_orphans).
  void append_contained_edges(std::vector<Edge>& out) const;
  // Real parents a decision may pick: established ones, else any alive one.
  std::optional<EdgeDecision> decide(const EdgePosterior& p) const;
  void relabel(MapNode& v) const;  // choose_label with the map's keys
  void touch(NodeId id);  // created or fused: box changed, due for reconciliation
  int reconcile(const std::set<NodeId>& todo, FrameIndex frame);
  void merge_nodes(NodeId keep, NodeId gone, FrameIndex frame);
  bool fragments_of_one_thing(const MapNode& a, const MapNode& b, const MergeEvidence& e,
                              const std::map<NodeId, std::set<NodeId>>& best_of) const;
  void snapshot_history(NodeId child, FrameIndex frame);
  // association.split_merged for one role's rows of this frame (after their
  // fusion and births); `before` gives a node's view computed before this
  // frame's fusion (null when none was). Returns the number of splits.
  int split_merged_nodes(const Frame& frame, const std::vector<std::size_t>& rows, const std::vector<int>& match,
                         const std::vector<NodeId>& cols, const std::vector<char>& merged,
                         const std::vector<NodeId>& node_of, const std::vector<LiftedMask>& lifted,
                         const std::function<const NodeView*(NodeId)>& before);
  std::vector<char> merged_detections(const Frame& frame, const std::vector<std::size_t>& rows,
                                      const std::vector<int>& match, const std::vector<NodeId>& cols,
                                      const std::vector<LiftedMask>& lifted, Role role,
                                      const std::function<const NodeView&(const MapNode&)>& view_of,
                                      std::set<NodeId>* seen = nullptr) const;

  EngineConfig config_;
  InteractabilityMap map_;
  CameraIntrinsics K_;
  LabelSimilarityFn J_;
  mutable std::map<std::pair<std::string, std::string>, double> j_cache_;

  std::vector<MapNode> nodes_;               // nodes_[id - 1]
  std::map<NodeId, EdgePosterior> posteriors_;  // by child
  std::map<NodeId, EdgePosterior> remote_posteriors_;  // by remote unit: what it operates
  std::map<std::pair<NodeId, NodeId>, std::int64_t> support_;  // (carrier, unit) 2D containments
  std::map<NodeId, NodeId> carrier_2d_;      // unit -> carrier of its latest frame (2D-Hierarchy ablation)
  std::int64_t frames_processed_{0};
  FrameIndex last_frame_{kNoFrame};
  std::vector<NodeMerge> merges_;
  std::set<NodeId> touched_;                 // changed since the last reconciliation pass
  SpatialHash hash_;                         // boxes of the alive nodes (derived; rebuilt on load)
  MapperDelta delta_;
  mutable StageTimes times_;  // edges(shaped) times stage 4
};

}  // namespace fsg
