// /api/nodes/{id}: everything the page's node panel shows.
#include "web/api.h"
#include "web/json_model.h"

#include <map>

namespace fsg::web {
namespace {

// {id, label, role} of the other end of an edge or a candidate (null parent: null).
nlohmann::json brief(const Store& store, NodeId id, std::map<NodeId, nlohmann::json>& cache) {
  if (id == kNoNode) return nullptr;
  auto it = cache.find(id);
  if (it != cache.end()) return it->second;
  nlohmann::json j = nullptr;
  if (auto n = store.find_node(id)) j = {{"id", n->id}, {"label", n->label}, {"role", to_string(n->role)}};
  return cache[id] = j;
}

}  // namespace

nlohmann::json api_node(Reader& reader, const std::string& node_id) {
  const NodeId id = parse_id(node_id, "node id");
  const auto node = reader.store.find_node(id);
  if (!node) throw ApiError(404, "no node with id " + std::to_string(id));
  std::map<NodeId, nlohmann::json> nodes;

  nlohmann::json parents = nlohmann::json::array(), children = nlohmann::json::array();
  for (const Edge& e : reader.store.parent_edges(id)) {
    nlohmann::json j = edge_json(e);
    j["node"] = brief(reader.store, e.parent_id, nodes);
    parents.push_back(j);
  }
  for (const Edge& e : reader.store.child_edges(id)) {
    nlohmann::json j = edge_json(e);
    j["node"] = brief(reader.store, e.child_id, nodes);
    children.push_back(j);
  }
  nlohmann::json candidates = nlohmann::json::array();
  for (const Candidate& c : reader.store.candidates(id)) {
    nlohmann::json j = candidate_json(c);
    j["node"] = brief(reader.store, c.parent_id, nodes);
    candidates.push_back(j);
  }
  nlohmann::json history = nlohmann::json::array();
  for (const CandidateSnapshot& s : reader.store.candidate_history(id)) {
    nlohmann::json j = snapshot_json(s);
    j["node"] = brief(reader.store, s.parent_id, nodes);
    history.push_back(j);
  }
  nlohmann::json observations = nlohmann::json::array();
  for (const Observation& o : reader.store.observations(id)) observations.push_back(observation_json(o));

  return {{"node", node_json(*node)},
          {"scene_id", node->scene_id},
          {"parents", parents},
          {"children", children},
          {"candidates", candidates},
          {"history", history},
          {"observations", observations},
          {"version", reader.version}};
}

}  // namespace fsg::web
