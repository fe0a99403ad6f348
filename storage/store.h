// The fsg store: scenes, nodes, edges, candidate-parent distributions,
// geometry and observations, with spatial look-ups; in one SQLite file (the
// embedded default) or on a PostgreSQL server (a `postgresql://` address).
// Both backends give the same answers (docs/storage.md, "Backends").
//
// Every method throws StoreError on failure; the message names the database
// file (or the server, never its password) and what went wrong. Writes made outside an explicit transaction each
// commit on their own; wrap batches in `Store::Transaction` for speed and
// atomicity (ingest commits one transaction per batch of frames).
#pragma once

#include "engine/graph.h"

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsg {

class StoreBackend;  // storage/internal/backend.h

class StoreError : public std::runtime_error {
 public:
  enum class Kind { Io, NotFsg, TooNew, Corrupt, NotFound, Invalid, Busy, ReadOnly };
  StoreError(Kind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

struct OpenOptions {
  enum class Mode { ReadOnly, ReadWrite, Create };  // Create: read-write, create the file if missing
  Mode mode{Mode::ReadWrite};
  int busy_timeout_ms{5000};
  bool verify{false};  // run PRAGMA quick_check on open (O(size of the file))
};

struct Neighbor {
  NodeId id{kNoNode};
  double distance{0.0};  // metres (not squared)
  bool operator==(const Neighbor& o) const { return id == o.id && distance == o.distance; }
};

struct SceneStats {
  SceneId scene_id{0};
  std::string name;
  std::int64_t nodes{0}, objects{0}, carriers{0}, units{0};
  std::int64_t edges{0}, part_edges{0}, remote_edges{0}, confirmed_edges{0};
  std::int64_t candidates{0}, observations{0}, points{0};
  Box3 bounds;  // union of the node boxes
};

struct StoreStats {
  int schema_version{0};
  std::vector<SceneStats> scenes;
};

class Store {
 public:
  // Schema version written by this build.
  static int code_schema_version();

  // Opens (or, with Mode::Create, creates) a store. Refuses, with a clear
  // message, files that are not fsg databases, are truncated or corrupted, or
  // carry a schema newer than this code. Read-write modes migrate older
  // schemas in place; Mode::ReadOnly never writes: it refuses an empty file
  // and an older schema (naming `fsg init`, which migrates), and reads a
  // database in a folder it cannot write as immutable (docs/storage.md).
  static Store open(const std::string& path, const OpenOptions& options = {});
  // Database names are plain file paths, or server addresses
  // (is_server_address). Throws StoreError (Invalid) for "" and ":memory:"
  // (SQLite's temporary and in-memory databases, which keep nothing) and for
  // a path with a NUL. "file:k.fsg" or "x.fsg?mode=memory" is a file of
  // exactly that name, never an SQLite URI. open() checks this first.
  static void check_path(const std::string& path);
  // "postgresql://..." or "postgres://...": a PostgreSQL server (a libpq
  // connection URI), not a file.
  static bool is_server_address(const std::string& path);

  Store(Store&&) noexcept;
  Store& operator=(Store&&) noexcept;
  ~Store();

  // The file, or the server address without its password.
  const std::string& path() const;
  int schema_version() const;

  // RAII write transaction (SQLite: BEGIN IMMEDIATE ... COMMIT; PostgreSQL: BEGIN ...
  // COMMIT); rolls back unless committed.
  class Transaction {
   public:
    explicit Transaction(Store& store);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    void commit();

   private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
  };

  // ---- scenes ----
  SceneId add_scene(const Scene& scene);  // scene.id is ignored; the name must be new
  void update_scene(const Scene& scene);
  void delete_scene(SceneId id);
  std::vector<Scene> scenes() const;
  std::optional<Scene> find_scene(const std::string& name) const;
  std::optional<Scene> find_scene(SceneId id) const;
  // What a user types for a scene: '#N' the id N, else its name, else its id; a number that is
  // a name and another scene's id throws Invalid naming both (the rule: storage/scene_ref.h).
  std::optional<Scene> find_scene_by_name_or_id(const std::string& ref) const;
  Scene get_scene(const std::string& name) const;  // throws NotFound

  // ---- nodes ----
  // Adds a node; node.id is kept when non-zero and free, otherwise a new id is chosen.
  NodeId add_node(const Node& node);
  // Bulk insert: adds every node (node.id ignored: all get new ids) and, when
  // `points` is not empty, points[i] as node i's geometry (an empty cloud:
  // none), all or nothing, inside the caller's transaction or in one of its
  // own. Rows go in in spatial order (Morton order of the box centres), so
  // the ids follow that order and the R*Tree grows along space; into an empty
  // store the external-id index is built once after the rows. Returns the ids
  // in input order. docs/storage.md, "Bulk insert".
  std::vector<NodeId> add_nodes(const std::vector<Node>& nodes, const std::vector<PointCloud>& points = {});
  void update_node(const Node& node);
  std::optional<Node> find_node(NodeId id) const;
  std::optional<Node> find_node_by_external_id(SceneId scene, const std::string& external_id) const;
  Node get_node(NodeId id) const;  // throws NotFound
  std::vector<Node> nodes(SceneId scene) const;
  // Only the existence columns (ingest updates them for every node in view).
  void set_existence(NodeId id, std::optional<double> existence, bool tentative);

  // ---- reconciliation provenance ----
  // Records that m.old_id was merged into m.survivor_id after m.frame: the
  // old node's observations and candidate history move to the survivor, its
  // edges (as child or parent), candidate rows and geometry are removed, and
  // its row stays with status retired so `fsg show OLD` can say where it went.
  // The caller rewrites the survivor and the children whose candidates changed.
  void merge_node(const NodeMerge& m);
  std::optional<NodeMerge> merged_into(NodeId old_id) const;
  // Where a node went: the merges from `id` to the node that holds it now.
  std::vector<NodeMerge> merge_chain(NodeId id) const;
  std::vector<NodeMerge> merges(SceneId scene) const;

  // ---- edges (child -> parent) ----
  std::int64_t add_edge(const Edge& edge);  // edge.scene_id defaults to the child's scene
  void update_edge(const Edge& edge);
  void delete_edges_of_child(NodeId child);
  std::vector<Edge> edges(SceneId scene) const;
  std::vector<Edge> parent_edges(NodeId child) const;
  std::vector<Edge> child_edges(NodeId parent) const;

  // ---- candidate-parent distributions ----
  void set_candidates(NodeId child, const std::vector<Candidate>& candidates);  // replaces
  std::vector<Candidate> candidates(NodeId child) const;
  std::vector<Candidate> scene_candidates(SceneId scene) const;
  void add_candidate_history(const std::vector<CandidateSnapshot>& snapshots);
  std::vector<CandidateSnapshot> candidate_history(NodeId child) const;
  std::vector<CandidateSnapshot> scene_candidate_history(SceneId scene) const;

  // ---- geometry and observations ----
  void set_geometry(NodeId node, const PointCloud& points);
  std::optional<PointCloud> geometry(NodeId node) const;
  void add_observation(const Observation& obs);  // replaces one of the same node and frame
  // A node's label votes (engine/graph.h LabelVotes), replacing its previous
  // ones (empty: removes them). Each label non-empty, each vote finite and
  // positive, else StoreError Invalid. Schema version 5; docs/storage.md.
  void set_label_votes(NodeId node, const LabelVotes& votes);
  // Every node of the scene that has votes, by node id.
  std::vector<std::pair<NodeId, LabelVotes>> scene_label_votes(SceneId scene) const;
  std::vector<Observation> observations(NodeId node) const;
  std::vector<Observation> scene_observations(SceneId scene) const;

  // ---- whole scenes ----
  // Writes a scene graph as a new scene (in one transaction unless one is open).
  // Node ids of the graph are kept where free; edges, candidates etc. are
  // remapped to the ids actually used. Returns the new scene id.
  SceneId write_scene_graph(const SceneGraph& graph);
  SceneGraph read_scene_graph(SceneId scene, bool with_geometry) const;

  // ---- spatial look-ups (exact, on the stored doubles) ----
  // Nodes whose boxes overlap `box` (closed intervals: touching counts).
  std::vector<NodeId> nodes_overlapping(SceneId scene, const Box3& box) const;
  // Nodes whose centroid lies within `radius` metres of p, nearest first.
  std::vector<Neighbor> nodes_within(SceneId scene, const Eigen::Vector3d& p, double radius) const;
  // The k nodes whose centroids are nearest to p, nearest first (ties by id).
  std::vector<Neighbor> nearest_nodes(SceneId scene, const Eigen::Vector3d& p, std::size_t k) const;

  // ---- ingest bookkeeping (resume) ----
  struct IngestState {
    SceneId scene_id{0};
    std::string sequence_path;
    std::string config_json;
    FrameIndex last_committed_frame{kNoFrame};
    std::vector<std::uint8_t> engine_state;  // opaque snapshot of the engine
  };
  void save_ingest_state(const IngestState& state);
  std::optional<IngestState> ingest_state(SceneId scene) const;
  // The ingest's last committed frame, without reading its engine snapshot (none: no ingest record).
  std::optional<FrameIndex> last_committed_frame(SceneId scene) const;

  StoreStats stats(std::optional<SceneId> scene = std::nullopt) const;
  // Full integrity check (PRAGMA integrity_check); returns "ok" or the problems.
  std::string check_integrity() const;
  // Changes whenever ANOTHER connection commits; a cheap test for a snapshot
  // going stale. A file: PRAGMA data_version, a number of this connection's
  // own (store_data_version.cpp). A server: a counter in the database that
  // every committed write moves on, this connection's too, and the same for
  // every connection (storage/postgres/pg_open.cpp).
  std::int64_t data_version() const;

  struct Impl;  // the SQLite backend's state; defined in storage/internal/store_impl.h

 private:
  explicit Store(std::unique_ptr<StoreBackend> backend);
  std::unique_ptr<StoreBackend> backend_;  // SqliteBackend or PgBackend
};

}  // namespace fsg
