// fsg query library: open an fsg database, run FSGQL statements, read typed rows.
//
//   fsg::ql::Database db = fsg::ql::Database::open("kitchen.db");
//   if (!db.ok()) { std::cerr << db.error() << "\n"; return 1; }
//   fsg::ql::Connection conn = db.connect();
//   fsg::ql::Result r = conn.execute("handle <- drawer[2] <- cabinet near kettle");
//   if (!r.ok()) { std::cerr << r.error() << "\n"; return 1; }
//   for (const fsg::ql::Row& row : r.rows()) use(row.centroid, row.box_min, row.box_max);
//
// Nothing here throws: errors come back in Result / Database (ok(), error()).
// Queries never write: the database is opened read-only. A Connection reads a
// scene once (on first use) and answers later queries from that snapshot;
// call refresh() to see later writes. The language: docs/query-language.md.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

// The library exports exactly what this header declares (and a linker version
// script, query/exports.map, keeps everything else local).
#define FSG_QUERY_API __attribute__((visibility("default")))

namespace fsg::ql {

// One node on the path that justified a row, in chain order (left to right).
struct PathStep {
  std::int64_t id{0};
  std::string external_id;
  std::string label;
  std::string role;       // "object", "carrier", "unit"
  int term{-1};           // index of the query term this node matched; -1: an intermediate node of `<<-`
  // How well the node matched its term: the term's label score (1 for an
  // identical label, `*`, `#ref` and `="..."`; 1 for an intermediate node of
  // `<<-`, which matches no term), a factor of the row's probability; and
  // whether it came from the node's label votes (its label did not match:
  // the map is unsure which thing the node is; docs/query-language.md).
  double label_score{1.0};
  bool label_from_votes{false};
  // The edge from this step to the next one (absent on the last step).
  std::optional<double> posterior;
  std::string edge_kind;  // "part" or "remote"
  std::string arrow;      // "<-" (this node is the child of the next) or "->" (its parent)
  std::string relation;   // the edge's relation text (the affordance: "pull to open or close"), may be ""
};

// The horizontal frame of a node: up, front (horizontal), right = up x front.
// As a row's approach frame, a grasp comes toward the node along -front.
struct NodeFrame {
  Eigen::Vector3d up{0, 0, 1};
  Eigen::Vector3d front{0, -1, 0};
  Eigen::Vector3d right{1, 0, 0};
  // Where front came from: "face normal" (the node's points, oriented toward
  // the cameras that saw it), "cameras", "part children", "parent LABEL #ID
  // (...)" (borrowed from an ancestor), or "reference view".
  std::string source;
};

// The frame geometry is reported in: the scene's gravity-aligned frame (as
// stored: +z up), or the world frame of the sequence it was ingested from.
enum class GeometryFrame { Scene, World };

// Another way a row's answer could have gone (docs/query-language.md,
// "Probability, alternatives and near-misses").
struct Alternative {
  // "parent": the child of one path edge may belong to another parent (or to
  // none): `path` is that child and the runner-up, `probability` its posterior.
  // "position": a selector's pick may be another candidate once centroids
  // move within their measured uncertainty: `path` is the whole chain through
  // that candidate, `probability` its answer probability.
  std::string kind;
  double probability{0.0};
  std::int64_t id{0};  // the alternative's answer node ("parent": the runner-up parent, 0 for none)
  std::string label;
  std::vector<PathStep> path;
  std::string reason;  // "runner-up parent of knob #20: drawer #11 (0.35 vs 0.45)"
};

struct Row {
  std::string scene;         // the scene the node is in (rows of `in all scenes` come from several)
  std::int64_t scene_id{0};
  std::int64_t id{0};
  std::string external_id;
  std::string label;
  std::string role;
  Eigen::Vector3d centroid{Eigen::Vector3d::Zero()};
  Eigen::Vector3d box_min{Eigen::Vector3d::Zero()};
  Eigen::Vector3d box_max{Eigen::Vector3d::Zero()};
  // The box exactly, as an oriented box in the reported frame: in the scene
  // frame the axis-aligned box itself (rotation identity); in the world frame
  // that box rotated, with box_min / box_max its axis-aligned bounds there.
  Eigen::Vector3d box_center{Eigen::Vector3d::Zero()};
  Eigen::Vector3d box_half_extents{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond box_rotation{Eigen::Quaterniond::Identity()};
  double score{0.0};       // the node's detection score
  double confidence{0.0};  // product of the path's edge posteriors x the label-match scores
  // The answer probability: confidence x the existence of every node on the
  // path (1 where the store has none, e.g. imported graphs). Rows rank by it.
  double probability{0.0};
  bool view_dependent{false};  // an ordinal was taken in the scene's reference view
  NodeFrame approach;      // how to come at the node (a grasp approaches along -approach.front)
  // P(exists) of the node (ingested scenes; empty when the store has none,
  // e.g. imported graphs) and whether it is tentative: below the ingest's
  // threshold. Tentative nodes answer only queries that ask for them
  // (QueryOptions::include_tentative, or an `existence` filter on the term).
  std::optional<double> existence;
  bool tentative{false};
  std::vector<PathStep> path;
  // When the decision is not clear: why ("; "-separated reasons, "" when it
  // is), and the other chains or parents it could have been.
  std::string reason;
  std::vector<Alternative> alternatives;
  bool uncertain() const { return !reason.empty(); }
};

enum class StatementKind { Find, Count, Explain, Show, Path };

// A term whose label matched no node, and the labels of the scene (of the
// database, for `in all scenes`) nearest to it in spelling: "did you mean".
struct LabelSuggestion {
  std::string term;                 // the label as written ("handel")
  std::vector<std::string> labels;  // closest first, at most 3; may be empty
};

class FSG_QUERY_API Result {
 public:
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }  // with line, column and a caret
  StatementKind kind() const { return kind_; }
  const std::string& scene() const { return scene_; }
  const std::vector<Row>& rows() const { return rows_; }
  std::size_t total_rows() const { return total_; }  // before --limit
  std::int64_t count() const { return static_cast<std::int64_t>(total_); }
  const std::string& note() const { return note_; }   // why a result is empty or cut, else ""
  const std::string& text() const { return text_; }   // explain: the plan; show/path: the details
  GeometryFrame frame() const { return frame_; }      // the frame of the rows' geometry
  // `in all scenes` (QueryOptions::all_scenes): rows from every scene, each
  // naming its own (Row::scene); scene() is then "".
  bool all_scenes() const { return all_scenes_; }
  // For an empty answer: each term whose label matched no node, with the
  // nearest labels (empty otherwise).
  const std::vector<LabelSuggestion>& suggestions() const { return suggestions_; }
  // For an empty or short answer (fewer than 3 rows): the chains just below
  // the cut (an edge below min_p, a tentative node), best first, at most 3,
  // each Row's `reason` saying what missed ("1 edge below p >= 0.5: knob #20
  // <-0.31 drawer #10"). Their nodes are not among rows().
  const std::vector<Row>& near_misses() const { return near_misses_; }
  // The scene's rotation from its sequence's world frame to the scene frame
  // (identity for scenes stored in their own frame).
  const Eigen::Quaterniond& world_to_scene() const { return world_to_scene_; }

  // Built by the engine.
  static Result failure(std::string error);
  Result() = default;
  Result(StatementKind kind, std::string scene, std::vector<Row> rows, std::size_t total, std::string note,
         std::string text);
  void set_frame(GeometryFrame frame, const Eigen::Quaterniond& world_to_scene) {
    frame_ = frame;
    world_to_scene_ = world_to_scene;
  }
  void set_all_scenes(bool all) { all_scenes_ = all; }
  void set_suggestions(std::vector<LabelSuggestion> s) { suggestions_ = std::move(s); }
  void set_near_misses(std::vector<Row> r) { near_misses_ = std::move(r); }

 private:
  StatementKind kind_{StatementKind::Find};
  GeometryFrame frame_{GeometryFrame::Scene};
  Eigen::Quaterniond world_to_scene_{Eigen::Quaterniond::Identity()};
  std::string scene_, error_, note_, text_;
  std::vector<Row> rows_;
  std::size_t total_{0};
  bool all_scenes_{false};
  std::vector<LabelSuggestion> suggestions_;
  std::vector<Row> near_misses_;
};

// Ceilings of one statement: reaching one ends it with an error naming it
// (docs/query-language.md, "Limits"), instead of exhausting the machine.
struct QueryLimits {
  double seconds{10.0};          // wall-clock time
  std::size_t memory_mb{512};    // intermediate results: candidate pairs and walk closures
  double work{2e8};              // box tests and edge hops
};

struct QueryOptions {
  std::optional<std::string> scene;  // used when the statement has no `in scene`
  std::optional<std::size_t> limit;  // keep at most this many rows (0: none); unset: all rows
  GeometryFrame frame{GeometryFrame::Scene};  // World: rows' centroid, box and approach frame in the world frame
  bool include_tentative{false};     // let tentative nodes match every term
  // How this caller asks for tentative nodes, as an empty answer's note names it
  // ("ask for them with --tentative or ..."): the Python module says tentative=True.
  std::string tentative_hint{"--tentative"};
  // Run the statement in every scene of the database (as `in all scenes`),
  // unless the statement names its scene.
  bool all_scenes{false};
  // The edge cut: a link without an explicit `[p ...]` filter follows part and
  // remote edges that are confirmed or whose posterior is at least this (the
  // default edge rule). In [0, 1]; `fsg query --min-p`, the REPL's `.min-p`.
  double min_p{0.5};
  QueryLimits limits;
};

class FSG_QUERY_API Connection {
 public:
  Connection(Connection&&) noexcept;
  Connection& operator=(Connection&&) noexcept;
  ~Connection();

  Result execute(const std::string& statement, const QueryOptions& options = {});
  // Stops the statement running on this connection: execute() returns soon with
  // the error "interrupted". Safe from another thread and from a signal handler
  // (it sets one lock-free flag); no effect when no statement runs.
  void interrupt();

  // The scene used when neither the statement nor the options name one.
  // Returns false (and keeps the old one) when no such scene exists.
  bool use_scene(const std::string& name_or_id);
  const std::string& current_scene() const;
  std::vector<std::string> scenes() const;
  // Distinct labels and node references (#id, #external-id) of a scene, for completion.
  std::vector<std::string> labels(const std::string& scene) const;
  std::vector<std::string> node_refs(const std::string& scene) const;
  // The approach frame of a node (by store id), in the scene frame: a grasp
  // comes toward the node along -front (the same as Row::approach).
  std::optional<NodeFrame> frame(std::int64_t node_id);
  void refresh();  // drop cached scene snapshots

  struct Impl;

 private:
  friend class Database;
  explicit Connection(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class FSG_QUERY_API Database {
 public:
  static Database open(const std::string& path);
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  const std::string& path() const { return path_; }
  // A connection of its own (each holds its own read-only store handle).
  Connection connect() const;

 private:
  std::string path_, error_;
};

// Keywords of the language (for completion and highlighting).
FSG_QUERY_API const std::vector<std::string>& language_keywords();

}  // namespace fsg::ql
