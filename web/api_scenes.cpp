// /api/scenes, /api/scenes/{id}/graph and /api/scenes/{id}/points.
#include "web/api.h"
#include "storage/node_counts.h"
#include "web/json_model.h"

#include <cmath>
#include <unordered_set>

namespace fsg::web {
namespace {

Scene scene_by_id_or_404(const Store& store, const std::string& id_text) {
  const SceneId id = parse_id(id_text, "scene id");
  if (auto s = store.find_scene(id)) return *s;
  throw ApiError(404, "no scene with id " + std::to_string(id));
}

nlohmann::json last_frame_json(const Store& store, SceneId scene) {
  const auto frame = store.last_committed_frame(scene);
  if (!frame || *frame == kNoFrame) return nullptr;
  return *frame;
}

// Where the scene was seen from, for the page's first camera: the mean camera
// position of the observations, and the reference view's direction.
nlohmann::json cameras_json(const Store& store, const Scene& scene) {
  const std::vector<Observation> obs = store.scene_observations(scene.id);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Observation& o : obs) sum += o.camera_position;
  return {{"count", obs.size()},
          {"mean_position", obs.empty() ? nlohmann::json(nullptr) : vec3_json(sum / static_cast<double>(obs.size()))},
          {"reference_direction",
           scene.reference_view ? vec3_json(scene.reference_view->view_direction()) : nlohmann::json(nullptr)}};
}

// Millimetres are far below what a screen shows and keep the JSON short.
double mm(float v) { return std::round(static_cast<double>(v) * 1000.0) / 1000.0; }

}  // namespace

Scene find_scene_or_404(const Store& store, const std::string& ref) {
  try {
    if (auto s = store.find_scene_by_name_or_id(ref)) return *s;
  } catch (const StoreError& e) {
    if (e.kind() != StoreError::Kind::Invalid) throw;
    throw ApiError(400, e.what());  // a name of one scene and the id of another (the page sends '#N')
  }
  std::string names;
  for (const Scene& s : store.scenes()) names += (names.empty() ? "" : ", ") + s.name;
  throw ApiError(404, "no scene '" + ref + "' (scenes: " + (names.empty() ? "none yet" : names) + ")");
}

nlohmann::json api_scenes(Reader& reader) {
  nlohmann::json out = nlohmann::json::array();
  const StoreStats stats = reader.store.stats();
  for (const Scene& s : reader.store.scenes()) {
    nlohmann::json j = scene_json(s);
    for (const SceneStats& st : stats.scenes)
      if (st.scene_id == s.id) {
        j["nodes"] = st.nodes;  // every row: active + tentative + retired, as `fsg scenes`
        const NodeCounts c = node_counts(reader.store, s.id);
        j["active"] = c.active;
        j["tentative"] = c.tentative;
        j["retired"] = c.retired;
        j["edges"] = st.edges;
      }
    j["last_committed_frame"] = last_frame_json(reader.store, s.id);
    out.push_back(j);
  }
  return {{"scenes", out}, {"version", reader.version}};
}

nlohmann::json api_graph(Reader& reader, const std::string& scene_id) {
  const Scene scene = scene_by_id_or_404(reader.store, scene_id);
  // Nodes first, then edges: each call reads the latest commit, so an edge may
  // name a node written after the node list was read. Such edges are left out
  // (the next poll brings both).
  const std::vector<Node> nodes = reader.store.nodes(scene.id);
  std::unordered_set<NodeId> ids;
  nlohmann::json nodes_json = nlohmann::json::array();
  for (const Node& n : nodes) {
    ids.insert(n.id);
    nodes_json.push_back(node_json(n));
  }
  nlohmann::json edges_json = nlohmann::json::array();
  for (const Edge& e : reader.store.edges(scene.id))
    if (ids.count(e.child_id) && ids.count(e.parent_id)) edges_json.push_back(edge_json(e));
  return {{"scene", scene_json(scene)},
          {"nodes", nodes_json},
          {"edges", edges_json},
          {"cameras", cameras_json(reader.store, scene)},
          {"last_committed_frame", last_frame_json(reader.store, scene.id)},
          {"version", reader.version}};
}

nlohmann::json api_points(Reader& reader, const std::string& scene_id, const Params& params, std::size_t default_max) {
  const Scene scene = scene_by_id_or_404(reader.store, scene_id);
  const std::size_t max = count_param(params, "max", default_max, 2'000'000);
  const std::vector<Node> nodes = reader.store.nodes(scene.id);
  std::int64_t total = 0;
  for (const Node& n : nodes) total += n.point_count;
  // One stride for the whole scene keeps every node's density in proportion.
  const std::int64_t stride =
      max == 0 ? 0 : std::max<std::int64_t>(1, (total + static_cast<std::int64_t>(max) - 1) / static_cast<std::int64_t>(max));
  nlohmann::json out = nlohmann::json::array();
  std::int64_t kept = 0;
  for (const Node& n : nodes) {
    if (stride == 0) break;
    const auto cloud = reader.store.geometry(n.id);
    if (!cloud || cloud->xyz.empty()) continue;
    nlohmann::json xyz = nlohmann::json::array(), rgb = nlohmann::json::array();
    const bool coloured = cloud->rgb.size() == cloud->xyz.size();
    for (std::size_t i = 0; i < cloud->xyz.size(); i += static_cast<std::size_t>(stride)) {
      for (int k = 0; k < 3; ++k) xyz.push_back(mm(cloud->xyz[i][k]));
      if (coloured)
        for (int k = 0; k < 3; ++k) rgb.push_back(cloud->rgb[i][k]);
      ++kept;
    }
    out.push_back({{"id", n.id}, {"xyz", xyz}, {"rgb", coloured ? rgb : nlohmann::json(nullptr)}});
  }
  return {{"scene_id", scene.id}, {"max", max}, {"total", total}, {"kept", kept}, {"stride", stride}, {"nodes", out}};
}

}  // namespace fsg::web
