// Store::Impl and the helpers the store_*.cpp files share.
#pragma once

#include "storage/centroid_index.h"
#include "storage/internal/backend.h"
#include "storage/internal/bulk_rows.h"
#include "storage/internal/sqlite.h"
#include "storage/store.h"

#include <map>
#include <memory>
#include <utility>

namespace fsg {

struct Store::Impl {
  Impl(const std::string& path, sql::Database::Mode mode) : db(path, mode) {}
  sql::Database db;
  int version{0};
  bool read_only{false};
  // fsg_bulk_rows' slot on this connection, once add_nodes registered it
  // (owned by the connection: storage/internal/bulk_rows.h).
  bulk_rows::Slot* bulk_rows{nullptr};

  // k-d trees per scene, rebuilt when the scene changes: own writes bump
  // `local_writes`; other connections' commits change PRAGMA data_version.
  struct CachedIndex {
    std::int64_t data_version{-1};
    std::int64_t local_writes{-1};
    std::unique_ptr<CentroidIndex> index;
  };
  std::map<SceneId, CachedIndex> centroid_indexes;
  std::int64_t local_writes{0};
  void touched() { ++local_writes; }
  const CentroidIndex& centroid_index(SceneId scene);
};

// The embedded backend: one SQLite file. Its methods are defined in the
// store_*.cpp files beside this folder, split by what they handle.
class SqliteBackend final : public StoreBackend {
 public:
  // Store::open for a file path: checks the file before SQLite sees it.
  static std::unique_ptr<StoreBackend> open(const std::string& path, const OpenOptions& options);

  const std::string& path() const override { return impl_->db.path(); }
  int schema_version() const override { return impl_->version; }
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
  void add_observation(const Observation& obs) override;
  std::vector<Observation> observations(NodeId node) const override;
  std::vector<Observation> scene_observations(SceneId scene) const override;
  void set_label_votes(NodeId node, const LabelVotes& votes) override;
  std::vector<std::pair<NodeId, LabelVotes>> scene_label_votes(SceneId scene) const override;
  std::vector<NodeId> nodes_overlapping(SceneId scene, const Box3& box) const override;
  std::vector<Neighbor> nodes_within(SceneId scene, const Eigen::Vector3d& p, double radius) const override;
  std::vector<Neighbor> nearest_nodes(SceneId scene, const Eigen::Vector3d& p, std::size_t k) const override;
  void save_ingest_state(const Store::IngestState& state) override;
  std::optional<Store::IngestState> ingest_state(SceneId scene) const override;
  std::optional<FrameIndex> last_committed_frame(SceneId scene) const override;
  StoreStats stats(std::optional<SceneId> scene) const override;
  std::string check_integrity() const override;
  std::int64_t data_version() const override;

 protected:
  void nested_begin(const char* name) override;
  void nested_commit(const char* name) override;
  void nested_abort(const char* name) noexcept override;

 private:
  using IngestState = Store::IngestState;
  explicit SqliteBackend(std::unique_ptr<Store::Impl> impl) : impl_(std::move(impl)) {}
  // Opens with an SQLite mode and checks what the file holds.
  static std::unique_ptr<StoreBackend> open_checked(const std::string& path, const OpenOptions& options,
                                                    sql::Database::Mode mode);
  std::unique_ptr<Store::Impl> impl_;
};

// Converts SQLite failures into StoreErrors naming the file; keeps StoreErrors.
template <class F>
auto guarded(const Store::Impl& impl, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const StoreError&) {
    throw;
  } catch (const sql::Error& e) {
    using K = StoreError::Kind;
    K kind = e.is_corruption() ? K::Corrupt : e.is_busy() ? K::Busy : K::Io;
    const int primary = e.code() & 0xff;
    if (primary == 8 /* SQLITE_READONLY */) kind = K::ReadOnly;
    if (primary == 19 /* SQLITE_CONSTRAINT */) kind = K::Invalid;
    std::string msg = e.what();
    if (kind == K::Corrupt) msg += " (the file is corrupted; restore it from a backup)";
    if (kind == K::Busy) msg += " (another process held its write lock longer than this one waits; try again)";
    throw StoreError(kind, msg);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw StoreError(StoreError::Kind::Corrupt, "database '" + impl.db.path() + "': " + e.what());
  }
}

// Node rows (store_nodes.cpp): the checks every written node passes (throws
// StoreError Invalid); binding parameters 1-22 of kInsertNodeSql (23 is the
// id) or of the update.
void validate_node(const Node& n);
void validate_scene(const Scene& s);
// Refuses a non-finite number of an edge, candidate or history row (StoreError Invalid).
void require_finite(double v, const char* what, NodeId child);
// Refuses an empty label or a vote that is not finite and positive (StoreError Invalid).
void validate_label_votes(NodeId node, const LabelVotes& votes);
void bind_node_fields(sql::Statement& st, const Node& n);
extern const std::string kInsertNodeSql;
// The insert of a whole add_nodes batch with its points, from the
// connection's fsg_bulk_rows (storage/internal/bulk_rows.h): the same columns
// as kInsertNodeSql's, then geometry and geometry_points.
std::string insert_nodes_from_bulk_rows_sql();

// Row <-> struct helpers (store_rows.cpp).
Node read_node_row(const sql::Statement& st);  // columns in kNodeColumns order
extern const char* const kNodeColumns;
Edge read_edge_row(const sql::Statement& st);  // columns in kEdgeColumns order
extern const char* const kEdgeColumns;
std::string reference_view_to_json(const ReferenceView& view);
ReferenceView reference_view_from_json(const std::string& text);

}  // namespace fsg
