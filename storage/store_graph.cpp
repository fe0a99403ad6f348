// Whole-scene reads and writes, and statistics.
#include "storage/internal/store_impl.h"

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

SceneId Store::write_scene_graph(const SceneGraph& g) {
  return guarded(*impl_, [&] {
    // Nest inside a caller's transaction when there is one (SAVEPOINT nests).
    impl_->db.exec("SAVEPOINT write_scene_graph");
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
      for (const Observation& o : g.observations) {
        Observation copy = o;
        copy.node_id = remap(ids, o.node_id, "an observation");
        add_observation(copy);
      }
      impl_->db.exec("RELEASE write_scene_graph");
      return scene;
    } catch (...) {
      // After an I/O error SQLite may have rolled the whole transaction back,
      // and this savepoint with it: the error to report is the original one,
      // not "no such savepoint".
      try {
        impl_->db.exec("ROLLBACK TO write_scene_graph");
        impl_->db.exec("RELEASE write_scene_graph");
      } catch (const sql::Error&) {
      }
      throw;
    }
  });
}

SceneGraph Store::read_scene_graph(SceneId scene, bool with_geometry) const {
  return guarded(*impl_, [&] {
    SceneGraph g;
    auto s = find_scene(scene);
    if (!s) throw StoreError(K::NotFound, "no scene with id " + std::to_string(scene));
    g.scene = *s;
    g.nodes = nodes(scene);
    g.edges = edges(scene);
    g.candidates = scene_candidates(scene);
    g.candidate_history = scene_candidate_history(scene);
    g.observations = scene_observations(scene);
    if (with_geometry)
      for (const Node& n : g.nodes)
        if (auto cloud = geometry(n.id)) g.geometry.emplace_back(n.id, std::move(*cloud));
    return g;
  });
}

StoreStats Store::stats(std::optional<SceneId> only) const {
  return guarded(*impl_, [&] {
    StoreStats out;
    out.schema_version = impl_->version;
    for (const Scene& sc : scenes()) {
      if (only && *only != sc.id) continue;
      SceneStats s;
      s.scene_id = sc.id;
      s.name = sc.name;
      sql::Statement roles = impl_->db.cached(
          "SELECT role, count(*), min(min_x), min(min_y), min(min_z), max(max_x), max(max_y), max(max_z) "
          "FROM nodes WHERE scene_id = ? GROUP BY role");
      roles.bind(1, sc.id);
      while (roles.step()) {
        const std::int64_t n = roles.column_int64(1);
        s.nodes += n;
        const std::int64_t role = roles.column_int64(0);
        (role == 0 ? s.objects : role == 1 ? s.carriers : s.units) += n;
        s.bounds.extend(Box3{{roles.column_double(2), roles.column_double(3), roles.column_double(4)},
                             {roles.column_double(5), roles.column_double(6), roles.column_double(7)}});
      }
      sql::Statement edges = impl_->db.cached(
          "SELECT kind, status, count(*) FROM edges WHERE scene_id = ? GROUP BY kind, status");
      edges.bind(1, sc.id);
      while (edges.step()) {
        const std::int64_t n = edges.column_int64(2);
        s.edges += n;
        (edges.column_int64(0) == 0 ? s.part_edges : s.remote_edges) += n;
        if (edges.column_int64(1) == 1) s.confirmed_edges += n;
      }
      auto count = [&](const char* sql) {
        sql::Statement st = impl_->db.cached(sql);
        st.bind(1, sc.id);
        return st.step() ? st.column_int64(0) : 0;
      };
      s.candidates = count("SELECT count(*) FROM candidates c JOIN nodes n ON n.id = c.child_id WHERE n.scene_id = ?");
      s.observations =
          count("SELECT count(*) FROM observations o JOIN nodes n ON n.id = o.node_id WHERE n.scene_id = ?");
      s.points = count(
          "SELECT ifnull(sum(g.point_count), 0) FROM node_geometry g JOIN nodes n ON n.id = g.node_id "
          "WHERE n.scene_id = ?");
      out.scenes.push_back(s);
    }
    return out;
  });
}

}  // namespace fsg
