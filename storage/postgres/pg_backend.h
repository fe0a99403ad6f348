// The PostgreSQL backend: the same store on a server, reached by a libpq
// address (postgresql://...). Same schema versions and migrations as the
// SQLite file (pg_schema.cpp), one transaction per Store::Transaction, the
// same answers: spatial look-ups use the cube extension with GiST indexes (or,
// for the benchmark, PostGIS: pg_spatial_index.h) as a prefilter and decide on
// the stored doubles as the SQLite backend does.
// docs/storage.md, "PostgreSQL".
#pragma once

#include "storage/internal/backend.h"

#include <memory>
#include <string>
#include <vector>

namespace fsg {

namespace pg {
class Connection;
}

class PgBackend final : public StoreBackend {
 public:
  // Connects and checks (or, writing, creates and migrates) the schema.
  static std::unique_ptr<StoreBackend> open(const std::string& address, const OpenOptions& options);
  ~PgBackend() override;

  const std::string& path() const override { return display_; }
  int schema_version() const override { return version_; }
  std::unique_ptr<BackendTransaction> begin() override;

  SceneId add_scene(const Scene& scene) override;
  void update_scene(const Scene& scene) override;
  void delete_scene(SceneId id) override;
  std::vector<Scene> scenes() const override;
  std::optional<Scene> find_scene(const std::string& name) const override;
  std::optional<Scene> find_scene(SceneId id) const override;
  NodeId add_node(const Node& node) override;
  std::vector<NodeId> add_nodes(const std::vector<Node>& nodes, const std::vector<PointCloud>& points) override;
  void update_node(const Node& node) override;
  std::optional<Node> find_node(NodeId id) const override;
  std::optional<Node> find_node_by_external_id(SceneId scene, const std::string& external_id) const override;
  std::vector<Node> nodes(SceneId scene) const override;
  void set_existence(NodeId id, std::optional<double> existence, bool tentative) override;
  void merge_node(const NodeMerge& m) override;
  std::optional<NodeMerge> merged_into(NodeId old_id) const override;
  std::vector<NodeMerge> merges(SceneId scene) const override;
  std::int64_t add_edge(const Edge& edge) override;
  void update_edge(const Edge& edge) override;
  void delete_edges_of_child(NodeId child) override;
  std::vector<Edge> edges(SceneId scene) const override;
  std::vector<Edge> parent_edges(NodeId child) const override;
  std::vector<Edge> child_edges(NodeId parent) const override;
  void set_candidates(NodeId child, const std::vector<Candidate>& candidates) override;
  std::vector<Candidate> candidates(NodeId child) const override;
  std::vector<Candidate> scene_candidates(SceneId scene) const override;
  void add_candidate_history(const std::vector<CandidateSnapshot>& snapshots) override;
  std::vector<CandidateSnapshot> candidate_history(NodeId child) const override;
  std::vector<CandidateSnapshot> scene_candidate_history(SceneId scene) const override;
  void set_geometry(NodeId node, const PointCloud& points) override;
  std::optional<PointCloud> geometry(NodeId node) const override;
  void set_label_votes(NodeId node, const LabelVotes& votes) override;
  std::vector<std::pair<NodeId, LabelVotes>> scene_label_votes(SceneId scene) const override;
  void add_observation(const Observation& obs) override;
  std::vector<Observation> observations(NodeId node) const override;
  std::vector<Observation> scene_observations(SceneId scene) const override;
  std::vector<NodeId> nodes_overlapping(SceneId scene, const Box3& box) const override;
  std::vector<Neighbor> nodes_within(SceneId scene, const Eigen::Vector3d& p, double radius) const override;
  std::vector<Neighbor> nearest_nodes(SceneId scene, const Eigen::Vector3d& p, std::size_t k) const override;
  void save_ingest_state(const Store::IngestState& state) override;
  std::optional<Store::IngestState> ingest_state(SceneId scene) const override;
  std::optional<FrameIndex> last_committed_frame(SceneId scene) const override;
  StoreStats stats(std::optional<SceneId> scene) const override;
  std::string check_integrity() const override;
  std::int64_t data_version() const override;

  // Converts server failures into StoreErrors naming the server (pg_open.cpp).
  [[noreturn]] void rethrow(const std::exception_ptr& e) const;
  template <class F>
  auto guarded(F&& f) const -> decltype(f()) {
    try {
      return f();
    } catch (const StoreError&) {
      throw;
    } catch (const std::bad_alloc&) {
      throw;
    } catch (...) {
      rethrow(std::current_exception());
    }
  }
  pg::Connection& db() const { return *db_; }

 protected:
  void nested_begin(const char* name) override;
  void nested_commit(const char* name) override;
  void nested_abort(const char* name) noexcept override;
  std::unique_ptr<BackendTransaction> begin_read() const override;

 private:
  using IngestState = Store::IngestState;
  PgBackend(std::unique_ptr<pg::Connection> db, std::string display);
  std::vector<Neighbor> within_exact(SceneId scene, const Eigen::Vector3d& p, double radius) const;
  void refresh_statistics_after_bulk(std::size_t inserted) const;
  std::unique_ptr<pg::Connection> db_;
  std::string display_;
  int version_{0};
  bool read_only_{false};
  bool postgis_{false};  // the PostGIS index layout (pg_spatial_index.h), not cube's
  std::vector<bool> nested_own_;  // per open nested unit: did it BEGIN (true) or SAVEPOINT?
};

}  // namespace fsg
