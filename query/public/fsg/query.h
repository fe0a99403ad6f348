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

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fsg::ql {

// One node on the path that justified a row, in chain order (left to right).
struct PathStep {
  std::int64_t id{0};
  std::string external_id;
  std::string label;
  std::string role;       // "object", "carrier", "unit"
  int term{-1};           // index of the query term this node matched; -1: an intermediate node of `<<-`
  // The edge from this step to the next one (absent on the last step).
  std::optional<double> posterior;
  std::string edge_kind;  // "part" or "remote"
  std::string arrow;      // "<-" (this node is the child of the next) or "->" (its parent)
};

struct Row {
  std::int64_t id{0};
  std::string external_id;
  std::string label;
  std::string role;
  Eigen::Vector3d centroid{Eigen::Vector3d::Zero()};
  Eigen::Vector3d box_min{Eigen::Vector3d::Zero()};
  Eigen::Vector3d box_max{Eigen::Vector3d::Zero()};
  double score{0.0};       // the node's detection score
  double confidence{0.0};  // product of the path's edge posteriors x the label-match scores
  bool view_dependent{false};  // an ordinal was taken in the scene's reference view
  std::vector<PathStep> path;
};

// The horizontal frame of a node, as ordinals use it: a grasp approaches along -front.
struct NodeFrame {
  Eigen::Vector3d up{0, 0, 1};
  Eigen::Vector3d front{0, -1, 0};
  Eigen::Vector3d right{1, 0, 0};
  std::string source;  // how front was found: "cameras", "part children", "scene centroid", ...
};

enum class StatementKind { Find, Count, Explain, Show, Path };

class Result {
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

  // Built by the engine.
  static Result failure(std::string error);
  Result() = default;
  Result(StatementKind kind, std::string scene, std::vector<Row> rows, std::size_t total, std::string note,
         std::string text);

 private:
  StatementKind kind_{StatementKind::Find};
  std::string scene_, error_, note_, text_;
  std::vector<Row> rows_;
  std::size_t total_{0};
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
  std::size_t limit{0};              // 0: all rows
  QueryLimits limits;
};

class Connection {
 public:
  Connection(Connection&&) noexcept;
  Connection& operator=(Connection&&) noexcept;
  ~Connection();

  Result execute(const std::string& statement, const QueryOptions& options = {});

  // The scene used when neither the statement nor the options name one.
  // Returns false (and keeps the old one) when no such scene exists.
  bool use_scene(const std::string& name_or_id);
  const std::string& current_scene() const;
  std::vector<std::string> scenes() const;
  // Distinct labels and node references (#id, #external-id) of a scene, for completion.
  std::vector<std::string> labels(const std::string& scene) const;
  std::vector<std::string> node_refs(const std::string& scene) const;
  // The frame of a node (by store id): its front is the approach direction for a grasp.
  std::optional<NodeFrame> frame(std::int64_t node_id);
  void refresh();  // drop cached scene snapshots

  struct Impl;

 private:
  friend class Database;
  explicit Connection(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class Database {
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
const std::vector<std::string>& language_keywords();

}  // namespace fsg::ql
