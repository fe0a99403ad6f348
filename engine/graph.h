// The functional scene-graph model: small typed structs shared by the engine,
// the store, the interchange formats and the query engine.
//
// Edges point child -> parent (a knob's parent is its control panel), the way
// the paper draws them. The query language spells the same edge `knob <- panel`.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fsg {

using NodeId = std::int64_t;
using SceneId = std::int64_t;
using FrameIndex = std::int64_t;
constexpr NodeId kNoNode = 0;          // store ids start at 1
constexpr FrameIndex kNoFrame = -1;

// ---- roles, kinds, statuses (with their stable text names) ----------------

enum class Role { Object = 0, Carrier = 1, Unit = 2 };
enum class EdgeKind { Part = 0, Remote = 1 };
enum class EdgeStatus { Provisional = 0, Confirmed = 1 };
// Retired: merged into another node by reconciliation (see NodeMerge).
enum class NodeStatus { Active = 0, Retired = 1 };

const char* to_string(Role r);
const char* to_string(EdgeKind k);
const char* to_string(EdgeStatus s);
const char* to_string(NodeStatus s);
// Parse the names above (case-insensitive; roles also accept O/C/U). Empty on failure.
std::optional<Role> parse_role(const std::string& s);
std::optional<EdgeKind> parse_edge_kind(const std::string& s);
std::optional<EdgeStatus> parse_edge_status(const std::string& s);
std::optional<NodeStatus> parse_node_status(const std::string& s);

// The level pair of an edge, from parent and child roles: "O-C", "O-U", "C-U",
// or "O-O" etc. for unusual (e.g. remote object-object) edges.
std::string level_pair(Role parent, Role child);

// ---- geometry ---------------------------------------------------------------

// Axis-aligned box, closed on both ends. An empty box has min > max.
struct Box3 {
  Eigen::Vector3d min{Eigen::Vector3d::Constant(1.0)};
  Eigen::Vector3d max{Eigen::Vector3d::Constant(-1.0)};

  static Box3 from_min_max(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) { return {lo, hi}; }
  bool is_empty() const { return (min.array() > max.array()).any(); }
  Eigen::Vector3d center() const { return 0.5 * (min + max); }
  Eigen::Vector3d extent() const { return is_empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(max - min); }
  double volume() const;
  double diagonal() const { return extent().norm(); }
  void extend(const Eigen::Vector3d& p);
  void extend(const Box3& b);
  bool contains(const Eigen::Vector3d& p) const;
  bool operator==(const Box3& o) const { return min == o.min && max == o.max; }
};

// Closed-interval overlap: boxes that touch overlap.
bool boxes_overlap(const Box3& a, const Box3& b);
Box3 intersection(const Box3& a, const Box3& b);
double iou(const Box3& a, const Box3& b);
// Euclidean gap between the boxes (0 when they touch or overlap).
double box_gap(const Box3& a, const Box3& b);

// Oriented box (optional per node; the axis-aligned box is always present).
struct OrientedBox {
  Eigen::Vector3d center{Eigen::Vector3d::Zero()};
  Eigen::Vector3d half_extents{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond rotation{Eigen::Quaterniond::Identity()};  // box frame -> world
  bool operator==(const OrientedBox& o) const {
    return center == o.center && half_extents == o.half_extents && rotation.coeffs() == o.rotation.coeffs();
  }
};

// ---- scene ------------------------------------------------------------------

// How a scene is looked at when a query orders nodes that have no parent in the
// query ("the leftmost lamp"): either a full camera pose or a viewing direction.
struct ReferenceView {
  enum class Kind { CameraPose = 0, Direction = 1 };
  Kind kind{Kind::Direction};
  Eigen::Matrix4d camera_to_world{Eigen::Matrix4d::Identity()};  // OpenCV axes; used for CameraPose
  Eigen::Vector3d direction{0.0, 1.0, 0.0};                      // viewing direction; used for Direction
  bool operator==(const ReferenceView& o) const {
    return kind == o.kind && camera_to_world == o.camera_to_world && direction == o.direction;
  }
  // The viewing direction in world coordinates, whichever kind this is.
  Eigen::Vector3d view_direction() const;
};

struct Scene {
  SceneId id{0};
  std::string name;
  Eigen::Vector3d up{0.0, 0.0, 1.0};
  std::optional<ReferenceView> reference_view;
  std::string source;       // where it came from: "scenefun3d:420683", "ingest:<path>", ...
  std::string config_json;  // the configuration an ingest used ("" when imported)
  // The rotation (about the origin) from the world frame of the sequence the
  // scene came from to the scene frame its geometry is stored in; ingest makes
  // the scene frame gravity-aligned (storage/scene_frame.h). Identity: the
  // geometry is in the sequence's own frame.
  Eigen::Quaterniond world_to_scene{Eigen::Quaterniond::Identity()};
  bool operator==(const Scene& o) const {
    return id == o.id && name == o.name && up == o.up && reference_view == o.reference_view &&
           source == o.source && config_json == o.config_json &&
           world_to_scene.coeffs() == o.world_to_scene.coeffs();
  }
};

// ---- nodes ------------------------------------------------------------------

struct Node {
  NodeId id{kNoNode};
  SceneId scene_id{0};
  std::string external_id;  // id in the dataset it came from ("" when none)
  Role role{Role::Object};
  std::string label;
  double score{1.0};
  Eigen::Vector3d centroid{Eigen::Vector3d::Zero()};
  Box3 box;
  std::optional<OrientedBox> oriented_box;
  std::int64_t point_count{0};
  std::int64_t observation_count{0};
  FrameIndex first_frame{kNoFrame};
  FrameIndex last_frame{kNoFrame};
  NodeStatus status{NodeStatus::Active};
  // P(exists) from the frames that should have shown the node (ingest;
  // empty for imported graphs). Tentative: below the ingest's threshold, so
  // left out of query answers unless asked for (docs/method.md).
  std::optional<double> existence;
  bool tentative{false};
  bool operator==(const Node& o) const {
    return id == o.id && scene_id == o.scene_id && external_id == o.external_id && role == o.role &&
           label == o.label && score == o.score && centroid == o.centroid && box == o.box &&
           oriented_box == o.oriented_box && point_count == o.point_count &&
           observation_count == o.observation_count && first_frame == o.first_frame &&
           last_frame == o.last_frame && status == o.status && existence == o.existence &&
           tentative == o.tentative;
  }
};

// Provenance of a reconciliation merge: node `old_id` (now retired) was
// merged into `survivor_id` after frame `frame`.
struct NodeMerge {
  NodeId old_id{kNoNode};
  NodeId survivor_id{kNoNode};
  FrameIndex frame{kNoFrame};
  bool operator==(const NodeMerge& o) const {
    return old_id == o.old_id && survivor_id == o.survivor_id && frame == o.frame;
  }
};

// A node's fused points with colour; stored compactly as one binary blob.
struct PointCloud {
  std::vector<Eigen::Vector3f> xyz;
  std::vector<std::array<std::uint8_t, 3>> rgb;  // same length as xyz, or empty
  bool operator==(const PointCloud& o) const { return xyz == o.xyz && rgb == o.rgb; }
};

// One sighting of a node in one frame.
struct Observation {
  NodeId node_id{kNoNode};
  FrameIndex frame{0};
  Eigen::Vector4d box2d{Eigen::Vector4d::Zero()};  // x0 y0 x1 y1, pixels
  double score{0.0};
  Eigen::Vector3d camera_position{Eigen::Vector3d::Zero()};   // world
  Eigen::Vector3d view_direction{Eigen::Vector3d::Zero()};    // unit, camera -> node
  bool operator==(const Observation& o) const {
    return node_id == o.node_id && frame == o.frame && box2d == o.box2d && score == o.score &&
           camera_position == o.camera_position && view_direction == o.view_direction;
  }
};

// ---- edges and their posteriors --------------------------------------------

struct Edge {
  std::int64_t id{0};
  SceneId scene_id{0};
  NodeId child_id{kNoNode};
  NodeId parent_id{kNoNode};
  EdgeKind kind{EdgeKind::Part};
  std::string relation;   // free text: "pull to open or close a drawer"
  double posterior{1.0};  // z of the chosen parent
  double log_odds{0.0};   // accumulated L
  double decision{0.0};   // Lambda = L + log z
  EdgeStatus status{EdgeStatus::Confirmed};
  bool operator==(const Edge& o) const {
    return id == o.id && scene_id == o.scene_id && child_id == o.child_id && parent_id == o.parent_id &&
           kind == o.kind && relation == o.relation && posterior == o.posterior && log_odds == o.log_odds &&
           decision == o.decision && status == o.status;
  }
};

// One entry of a child's candidate-parent distribution. parent_id == kNoNode is
// the null parent ("no parent"), which the engine keeps with L = 0.
struct Candidate {
  NodeId child_id{kNoNode};
  NodeId parent_id{kNoNode};
  double probability{0.0};   // z_o
  double log_odds{0.0};      // L_o
  std::int64_t observations{0};  // frames in which the pair was seen in 2D
  double decision{0.0};      // Lambda_o
  bool operator==(const Candidate& o) const {
    return child_id == o.child_id && parent_id == o.parent_id && probability == o.probability &&
           log_odds == o.log_odds && observations == o.observations && decision == o.decision;
  }
};

// The distribution of one child at one frame (history of the posteriors).
struct CandidateSnapshot {
  NodeId child_id{kNoNode};
  FrameIndex frame{0};
  NodeId parent_id{kNoNode};
  double probability{0.0};
  double log_odds{0.0};
  bool operator==(const CandidateSnapshot& o) const {
    return child_id == o.child_id && frame == o.frame && parent_id == o.parent_id &&
           probability == o.probability && log_odds == o.log_odds;
  }
};

// A whole scene in memory: what import reads, export writes, and ingest builds.
// A node's label votes: each label a detection matched to it carried, with
// the sum of those detections' scores (the ingest's score-weighted votes,
// engine/node_fusion.h; the node's label is the top one). Empty: only the
// label is known (imported graphs, scenes stored before schema version 5).
using LabelVotes = std::map<std::string, double>;

struct SceneGraph {
  Scene scene;
  std::vector<Node> nodes;
  std::vector<Edge> edges;
  std::vector<Candidate> candidates;
  std::vector<CandidateSnapshot> candidate_history;
  std::vector<std::pair<NodeId, PointCloud>> geometry;  // optional per node
  std::vector<Observation> observations;
  std::vector<std::pair<NodeId, LabelVotes>> label_votes;  // per node that has some

  const Node* find_node(NodeId id) const;
};

// A cycle of child -> parent edges (a node its own ancestor), which readers
// refuse: queries (<<-) and the hierarchy assume a forest.
struct ParentCycle {
  std::size_t closing_edge{0};  // index in `edges` of the edge that closes it
  std::vector<NodeId> nodes;    // child -> parent -> ... -> back to the first
};
std::optional<ParentCycle> find_parent_cycle(const std::vector<Node>& nodes, const std::vector<Edge>& edges);
std::string to_string(const ParentCycle& c);  // "3 -> 5 -> 3"

}  // namespace fsg
