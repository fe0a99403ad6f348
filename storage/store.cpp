// fsg::Store: a facade that picks the backend from the database argument and
// forwards every call to it (storage/internal/backend.h).
#include "storage/internal/store_impl.h"
#include "storage/postgres/pg_backend.h"

namespace fsg {
namespace {

// A point list the blob cannot hold is refused before any write, naming the
// node (`what`), on either backend.
void check_points(const PointCloud& points, const std::string& what) {
  if (!points.rgb.empty() && points.rgb.size() != points.xyz.size())
    throw StoreError(StoreError::Kind::Invalid, "points of " + what + ": " + std::to_string(points.xyz.size()) +
                                                    " points but " + std::to_string(points.rgb.size()) +
                                                    " colours (give one colour per point, or none)");
  if (points.xyz.size() > 0xffffffffu)
    throw StoreError(StoreError::Kind::Invalid, "points of " + what + ": more than 2^32 - 1 points");
}

}  // namespace

bool Store::is_server_address(const std::string& path) {
  return path.rfind("postgresql://", 0) == 0 || path.rfind("postgres://", 0) == 0;
}

Store Store::open(const std::string& path, const OpenOptions& options) {
  check_path(path);
  if (is_server_address(path)) return Store(PgBackend::open(path, options));
  return Store(SqliteBackend::open(path, options));
}

Store::Store(std::unique_ptr<StoreBackend> backend) : backend_(std::move(backend)) {}
Store::Store(Store&&) noexcept = default;
Store& Store::operator=(Store&&) noexcept = default;
Store::~Store() = default;

const std::string& Store::path() const { return backend_->path(); }
int Store::schema_version() const { return backend_->schema_version(); }

struct Store::Transaction::Impl {
  std::unique_ptr<BackendTransaction> tx;
};

Store::Transaction::Transaction(Store& store) : impl_(new Impl{store.backend_->begin()}) {}
Store::Transaction::~Transaction() = default;
void Store::Transaction::commit() { impl_->tx->commit(); }

SceneId Store::add_scene(const Scene& scene) { return backend_->add_scene(scene); }
void Store::update_scene(const Scene& scene) { backend_->update_scene(scene); }
void Store::delete_scene(SceneId id) { backend_->delete_scene(id); }
std::vector<Scene> Store::scenes() const { return backend_->scenes(); }
std::optional<Scene> Store::find_scene(const std::string& name) const { return backend_->find_scene(name); }
std::optional<Scene> Store::find_scene(SceneId id) const { return backend_->find_scene(id); }
std::optional<Scene> Store::find_scene_by_name_or_id(const std::string& ref) const {
  return backend_->find_scene_by_name_or_id(ref);
}
Scene Store::get_scene(const std::string& name) const { return backend_->get_scene(name); }

NodeId Store::add_node(const Node& node) { return backend_->add_node(node); }
std::vector<NodeId> Store::add_nodes(const std::vector<Node>& nodes, const std::vector<PointCloud>& points) {
  for (std::size_t i = 0; i < points.size() && i < nodes.size(); ++i)
    check_points(points[i], "node " + std::to_string(i) + " of the batch ('" + nodes[i].label + "')");
  return backend_->add_nodes(nodes, points);
}
void Store::update_node(const Node& node) { backend_->update_node(node); }
std::optional<Node> Store::find_node(NodeId id) const { return backend_->find_node(id); }
std::optional<Node> Store::find_node_by_external_id(SceneId scene, const std::string& external_id) const {
  return backend_->find_node_by_external_id(scene, external_id);
}
Node Store::get_node(NodeId id) const { return backend_->get_node(id); }
std::vector<Node> Store::nodes(SceneId scene) const { return backend_->nodes(scene); }
void Store::set_existence(NodeId id, std::optional<double> existence, bool tentative) {
  backend_->set_existence(id, existence, tentative);
}

void Store::merge_node(const NodeMerge& m) { backend_->merge_node(m); }
std::optional<NodeMerge> Store::merged_into(NodeId old_id) const { return backend_->merged_into(old_id); }
std::vector<NodeMerge> Store::merge_chain(NodeId id) const { return backend_->merge_chain(id); }
std::vector<NodeMerge> Store::merges(SceneId scene) const { return backend_->merges(scene); }

std::int64_t Store::add_edge(const Edge& edge) { return backend_->add_edge(edge); }
void Store::update_edge(const Edge& edge) { backend_->update_edge(edge); }
void Store::delete_edges_of_child(NodeId child) { backend_->delete_edges_of_child(child); }
std::vector<Edge> Store::edges(SceneId scene) const { return backend_->edges(scene); }
std::vector<Edge> Store::parent_edges(NodeId child) const { return backend_->parent_edges(child); }
std::vector<Edge> Store::child_edges(NodeId parent) const { return backend_->child_edges(parent); }

void Store::set_candidates(NodeId child, const std::vector<Candidate>& candidates) {
  backend_->set_candidates(child, candidates);
}
std::vector<Candidate> Store::candidates(NodeId child) const { return backend_->candidates(child); }
std::vector<Candidate> Store::scene_candidates(SceneId scene) const { return backend_->scene_candidates(scene); }
void Store::add_candidate_history(const std::vector<CandidateSnapshot>& snapshots) {
  backend_->add_candidate_history(snapshots);
}
std::vector<CandidateSnapshot> Store::candidate_history(NodeId child) const { return backend_->candidate_history(child); }
std::vector<CandidateSnapshot> Store::scene_candidate_history(SceneId scene) const {
  return backend_->scene_candidate_history(scene);
}

void Store::set_geometry(NodeId node, const PointCloud& points) {
  check_points(points, "node " + std::to_string(node));
  backend_->set_geometry(node, points);
}
std::optional<PointCloud> Store::geometry(NodeId node) const { return backend_->geometry(node); }
void Store::set_label_votes(NodeId node, const LabelVotes& votes) { backend_->set_label_votes(node, votes); }
std::vector<std::pair<NodeId, LabelVotes>> Store::scene_label_votes(SceneId scene) const {
  return backend_->scene_label_votes(scene);
}
void Store::add_observation(const Observation& obs) { backend_->add_observation(obs); }
std::vector<Observation> Store::observations(NodeId node) const { return backend_->observations(node); }
std::vector<Observation> Store::scene_observations(SceneId scene) const { return backend_->scene_observations(scene); }

SceneId Store::write_scene_graph(const SceneGraph& graph) { return backend_->write_scene_graph(graph); }
SceneGraph Store::read_scene_graph(SceneId scene, bool with_geometry) const {
  return backend_->read_scene_graph(scene, with_geometry);
}

std::vector<NodeId> Store::nodes_overlapping(SceneId scene, const Box3& box) const {
  return backend_->nodes_overlapping(scene, box);
}
std::vector<Neighbor> Store::nodes_within(SceneId scene, const Eigen::Vector3d& p, double radius) const {
  return backend_->nodes_within(scene, p, radius);
}
std::vector<Neighbor> Store::nearest_nodes(SceneId scene, const Eigen::Vector3d& p, std::size_t k) const {
  return backend_->nearest_nodes(scene, p, k);
}

void Store::save_ingest_state(const IngestState& state) { backend_->save_ingest_state(state); }
std::optional<Store::IngestState> Store::ingest_state(SceneId scene) const { return backend_->ingest_state(scene); }
std::optional<FrameIndex> Store::last_committed_frame(SceneId scene) const {
  return backend_->last_committed_frame(scene);
}

StoreStats Store::stats(std::optional<SceneId> scene) const { return backend_->stats(scene); }
std::string Store::check_integrity() const { return backend_->check_integrity(); }
std::int64_t Store::data_version() const { return backend_->data_version(); }

}  // namespace fsg
