// The storage backend behind fsg::Store: Store is a facade that forwards every
// call to one of these (storage/store.cpp). Two implement it: SqliteBackend
// (the embedded file, storage/store_*.cpp) and PgBackend (a PostgreSQL server,
// storage/postgres/). Internal to storage/: no public header includes it.
//
// Every method has the meaning of the Store method of the same name
// (storage/store.h); the behaviour both backends share, written once over the
// virtual methods, lives in this base class (store_backend.cpp).
#pragma once

#include "storage/store.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fsg {

// One write transaction; rolls back on destruction unless committed.
class BackendTransaction {
 public:
  virtual ~BackendTransaction() = default;
  virtual void commit() = 0;
};

class StoreBackend {
 public:
  virtual ~StoreBackend() = default;

  // The database as messages name it (for a server: the address without its password).
  virtual const std::string& path() const = 0;
  virtual int schema_version() const = 0;
  virtual std::unique_ptr<BackendTransaction> begin() = 0;

  virtual SceneId add_scene(const Scene& scene) = 0;
  virtual void update_scene(const Scene& scene) = 0;
  virtual void delete_scene(SceneId id) = 0;
  virtual std::vector<Scene> scenes() const = 0;
  virtual std::optional<Scene> find_scene(const std::string& name) const = 0;
  virtual std::optional<Scene> find_scene(SceneId id) const = 0;

  virtual NodeId add_node(const Node& node) = 0;
  virtual std::vector<NodeId> add_nodes(const std::vector<Node>& nodes, const std::vector<PointCloud>& points) = 0;
  virtual void update_node(const Node& node) = 0;
  virtual std::optional<Node> find_node(NodeId id) const = 0;
  virtual std::optional<Node> find_node_by_external_id(SceneId scene, const std::string& external_id) const = 0;
  virtual std::vector<Node> nodes(SceneId scene) const = 0;
  virtual void set_existence(NodeId id, std::optional<double> existence, bool tentative) = 0;

  virtual void merge_node(const NodeMerge& m) = 0;
  virtual std::optional<NodeMerge> merged_into(NodeId old_id) const = 0;
  virtual std::vector<NodeMerge> merges(SceneId scene) const = 0;

  virtual std::int64_t add_edge(const Edge& edge) = 0;
  virtual void update_edge(const Edge& edge) = 0;
  virtual void delete_edges_of_child(NodeId child) = 0;
  virtual std::vector<Edge> edges(SceneId scene) const = 0;
  virtual std::vector<Edge> parent_edges(NodeId child) const = 0;
  virtual std::vector<Edge> child_edges(NodeId parent) const = 0;

  virtual void set_candidates(NodeId child, const std::vector<Candidate>& candidates) = 0;
  virtual std::vector<Candidate> candidates(NodeId child) const = 0;
  virtual std::vector<Candidate> scene_candidates(SceneId scene) const = 0;
  virtual void add_candidate_history(const std::vector<CandidateSnapshot>& snapshots) = 0;
  virtual std::vector<CandidateSnapshot> candidate_history(NodeId child) const = 0;
  virtual std::vector<CandidateSnapshot> scene_candidate_history(SceneId scene) const = 0;

  virtual void set_geometry(NodeId node, const PointCloud& points) = 0;
  virtual std::optional<PointCloud> geometry(NodeId node) const = 0;
  virtual void add_observation(const Observation& obs) = 0;
  virtual std::vector<Observation> observations(NodeId node) const = 0;
  virtual std::vector<Observation> scene_observations(SceneId scene) const = 0;
  // Label votes (storage/store_label_votes.cpp, postgres/pg_label_votes.cpp).
  virtual void set_label_votes(NodeId node, const LabelVotes& votes) = 0;
  virtual std::vector<std::pair<NodeId, LabelVotes>> scene_label_votes(SceneId scene) const = 0;

  virtual std::vector<NodeId> nodes_overlapping(SceneId scene, const Box3& box) const = 0;
  virtual std::vector<Neighbor> nodes_within(SceneId scene, const Eigen::Vector3d& p, double radius) const = 0;
  virtual std::vector<Neighbor> nearest_nodes(SceneId scene, const Eigen::Vector3d& p, std::size_t k) const = 0;

  virtual void save_ingest_state(const Store::IngestState& state) = 0;
  virtual std::optional<Store::IngestState> ingest_state(SceneId scene) const = 0;
  virtual std::optional<FrameIndex> last_committed_frame(SceneId scene) const = 0;

  virtual StoreStats stats(std::optional<SceneId> scene) const = 0;
  virtual std::string check_integrity() const = 0;
  virtual std::int64_t data_version() const = 0;

  // ---- shared behaviour (store_backend.cpp, store_graph.cpp) ----
  std::optional<Scene> find_scene_by_name_or_id(const std::string& ref) const;
  Scene get_scene(const std::string& name) const;
  Node get_node(NodeId id) const;
  std::vector<NodeMerge> merge_chain(NodeId id) const;
  SceneGraph read_scene_graph(SceneId scene, bool with_geometry) const;
  // All or nothing, nested in the caller's transaction when one is open.
  SceneId write_scene_graph(const SceneGraph& graph);

 protected:
  // A nested unit of work (SAVEPOINT in an open transaction, else a
  // transaction of its own): write_scene_graph's all or nothing.
  virtual void nested_begin(const char* name) = 0;
  virtual void nested_commit(const char* name) = 0;
  // Never throws: the error being reported is the one that made us abort.
  virtual void nested_abort(const char* name) noexcept = 0;
  // A read-only snapshot for reads that must agree with each other (none:
  // the backend's reads already do, or a transaction is open).
  virtual std::unique_ptr<BackendTransaction> begin_read() const { return nullptr; }
};

}  // namespace fsg
