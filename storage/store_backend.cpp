// The behaviour both backends share, written once over StoreBackend's
// virtual methods: scene references, get-or-throw, merge chains, whole graphs.
#include "storage/internal/backend.h"
#include "storage/scene_ref.h"

#include <set>
#include <unordered_map>

namespace fsg {
namespace {

using K = StoreError::Kind;

NodeId remap(const std::unordered_map<NodeId, NodeId>& ids, NodeId old_id, const char* what) {
  if (old_id == kNoNode) return kNoNode;
  auto it = ids.find(old_id);
  if (it == ids.end())
    throw StoreError(K::Invalid, std::string(what) + " refers to node " + std::to_string(old_id) +
                                     ", which is not in the graph");
  return it->second;
}

}  // namespace

std::optional<Scene> StoreBackend::find_scene_by_name_or_id(const std::string& ref) const {
  // All digits, at most 18 of them (always an int64): a possible id.
  auto by_id = [&](const std::string& digits) -> std::optional<Scene> {
    if (digits.empty() || digits.size() > 18 || digits.find_first_not_of("0123456789") != std::string::npos)
      return std::nullopt;
    return find_scene(static_cast<SceneId>(std::stoll(digits)));
  };
  // '#2' is always the id, as queries write nodes; it is how an id shadowed by a name is reached.
  if (ref.size() > 1 && ref[0] == '#') return by_id(ref.substr(1));
  std::optional<Scene> named = find_scene(ref);
  std::optional<Scene> numbered = by_id(ref);
  if (named && numbered && named->id != numbered->id)
    throw StoreError(K::Invalid, "scene '" + ref + "' is ambiguous: it is the name of scene #" +
                                     std::to_string(named->id) + " and the id of scene '" + numbered->name +
                                     "'; write '#" + std::to_string(named->id) + "' or '#" +
                                     std::to_string(numbered->id) + "'");
  return named ? named : numbered;
}

Scene StoreBackend::get_scene(const std::string& name) const {
  auto s = find_scene(name);
  if (!s) {
    std::string known;
    for (const Scene& sc : scenes()) known += (known.empty() ? "" : ", ") + sc.name;
    throw StoreError(K::NotFound, "no scene named '" + name + "' in '" + path() + "'" +
                                      (known.empty() ? " (it has no scenes)" : " (scenes: " + known + ")"));
  }
  return *s;
}

std::vector<NodeMerge> StoreBackend::merge_chain(NodeId id) const {
  std::vector<NodeMerge> out;
  std::set<NodeId> seen{id};
  while (auto m = merged_into(id)) {
    out.push_back(*m);
    id = m->survivor_id;
    if (!seen.insert(id).second) break;  // a cycle cannot be written, but never loop on a damaged file
  }
  return out;
}

Node StoreBackend::get_node(NodeId id) const {
  auto n = find_node(id);
  if (!n) throw StoreError(K::NotFound, "no node with id " + std::to_string(id) + " in '" + path() + "'");
  return *n;
}

SceneId StoreBackend::write_scene_graph(const SceneGraph& g) {
  {
    // Nest inside a caller's transaction when there is one.
    nested_begin("write_scene_graph");
    try {
      const SceneId scene = add_scene(g.scene);
      std::unordered_map<NodeId, NodeId> ids;
      for (const Node& n : g.nodes) {
        if (ids.count(n.id)) throw StoreError(K::Invalid, "node id " + std::to_string(n.id) + " appears twice");
        Node copy = n;
        copy.scene_id = scene;
        ids[n.id] = add_node(copy);
      }
      for (const Edge& e : g.edges) {
        Edge copy = e;
        copy.child_id = remap(ids, e.child_id, "an edge");
        copy.parent_id = remap(ids, e.parent_id, "an edge");
        if (copy.parent_id == kNoNode) throw StoreError(K::Invalid, "an edge has no parent");
        add_edge(copy);
      }
      std::unordered_map<NodeId, std::vector<Candidate>> by_child;
      std::vector<NodeId> child_order;
      for (const Candidate& c : g.candidates) {
        Candidate copy = c;
        copy.child_id = remap(ids, c.child_id, "a candidate");
        copy.parent_id = remap(ids, c.parent_id, "a candidate");
        if (!by_child.count(copy.child_id)) child_order.push_back(copy.child_id);
        by_child[copy.child_id].push_back(copy);
      }
      for (NodeId child : child_order) set_candidates(child, by_child[child]);
      std::vector<CandidateSnapshot> history;
      for (const CandidateSnapshot& s : g.candidate_history) {
        CandidateSnapshot copy = s;
        copy.child_id = remap(ids, s.child_id, "a candidate history entry");
        copy.parent_id = remap(ids, s.parent_id, "a candidate history entry");
        history.push_back(copy);
      }
      add_candidate_history(history);
      for (const auto& [node, cloud] : g.geometry) set_geometry(remap(ids, node, "geometry"), cloud);
      for (const auto& [node, votes] : g.label_votes) set_label_votes(remap(ids, node, "label votes"), votes);
      for (const Observation& o : g.observations) {
        Observation copy = o;
        copy.node_id = remap(ids, o.node_id, "an observation");
        add_observation(copy);
      }
      nested_commit("write_scene_graph");
      return scene;
    } catch (...) {
      nested_abort("write_scene_graph");
      throw;
    }
  }
}

SceneGraph StoreBackend::read_scene_graph(SceneId scene, bool with_geometry) const {
  // One snapshot for all its reads: a batch committed meanwhile is seen whole or not at all.
  const std::unique_ptr<BackendTransaction> snapshot = begin_read();
  {
    SceneGraph g;
    auto s = find_scene(scene);
    if (!s) throw StoreError(K::NotFound, "no scene with id " + std::to_string(scene));
    g.scene = *s;
    g.nodes = nodes(scene);
    g.edges = edges(scene);
    g.candidates = scene_candidates(scene);
    g.candidate_history = scene_candidate_history(scene);
    g.observations = scene_observations(scene);
    g.label_votes = scene_label_votes(scene);
    if (with_geometry)
      for (const Node& n : g.nodes)
        if (auto cloud = geometry(n.id)) g.geometry.emplace_back(n.id, std::move(*cloud));
    return g;
  }
}
}  // namespace fsg
