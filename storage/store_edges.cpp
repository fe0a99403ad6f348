// Edges, candidate-parent distributions and their history.
#include "storage/internal/store_impl.h"

#include <cmath>

namespace fsg {

using K = StoreError::Kind;

void require_finite(double v, const char* what, NodeId child) {
  if (!std::isfinite(v))
    throw StoreError(K::Invalid, std::string(what) + " of child " + std::to_string(child) + " is not finite");
}

namespace {

void bind_parent(sql::Statement& st, int index, NodeId parent) {
  if (parent == kNoNode)
    st.bind_null(index);
  else
    st.bind(index, parent);
}

NodeId column_parent(const sql::Statement& st, int i) { return st.column_is_null(i) ? kNoNode : st.column_int64(i); }

Candidate read_candidate(const sql::Statement& st) {
  Candidate c;
  c.child_id = st.column_int64(0);
  c.parent_id = column_parent(st, 1);
  c.probability = st.column_double(2);
  c.log_odds = st.column_double(3);
  c.observations = st.column_int64(4);
  c.decision = st.column_double(5);
  return c;
}

CandidateSnapshot read_snapshot(const sql::Statement& st) {
  CandidateSnapshot s;
  s.child_id = st.column_int64(0);
  s.frame = st.column_int64(1);
  s.parent_id = column_parent(st, 2);
  s.probability = st.column_double(3);
  s.log_odds = st.column_double(4);
  return s;
}

}  // namespace

std::int64_t SqliteBackend::add_edge(const Edge& edge) {
  require_finite(edge.posterior, "edge posterior", edge.child_id);
  require_finite(edge.log_odds, "edge log-odds", edge.child_id);
  require_finite(edge.decision, "edge decision score", edge.child_id);
  return guarded(*impl_, [&] {
    const Node child = get_node(edge.child_id);
    const Node parent = get_node(edge.parent_id);
    if (child.scene_id != parent.scene_id)
      throw StoreError(K::Invalid, "edge " + std::to_string(edge.child_id) + " -> " + std::to_string(edge.parent_id) +
                                       " joins nodes of different scenes");
    sql::Statement st = impl_->db.cached(
        "INSERT INTO edges(scene_id, child_id, parent_id, kind, level, relation, posterior, log_odds, decision, "
        "status) VALUES (?,?,?,?,?,?,?,?,?,?)");
    st.bind(1, child.scene_id).bind(2, edge.child_id).bind(3, edge.parent_id).bind(4, static_cast<int>(edge.kind));
    st.bind(5, level_pair(parent.role, child.role)).bind(6, edge.relation).bind(7, edge.posterior);
    st.bind(8, edge.log_odds).bind(9, edge.decision).bind(10, static_cast<int>(edge.status));
    st.run();
    return impl_->db.last_insert_rowid();
  });
}

void SqliteBackend::update_edge(const Edge& edge) {
  guarded(*impl_, [&] {
    sql::Statement st = impl_->db.cached(
        "UPDATE edges SET kind=?, relation=?, posterior=?, log_odds=?, decision=?, status=? WHERE id=?");
    st.bind(1, static_cast<int>(edge.kind)).bind(2, edge.relation).bind(3, edge.posterior).bind(4, edge.log_odds);
    st.bind(5, edge.decision).bind(6, static_cast<int>(edge.status)).bind(7, edge.id);
    st.run();
    if (impl_->db.changes() == 0) throw StoreError(K::NotFound, "no edge with id " + std::to_string(edge.id));
  });
}

void SqliteBackend::delete_edges_of_child(NodeId child) {
  guarded(*impl_, [&] { impl_->db.cached("DELETE FROM edges WHERE child_id = ?").bind(1, child).run(); });
}

std::vector<Edge> SqliteBackend::edges(SceneId scene) const {
  return guarded(*impl_, [&] {
    std::vector<Edge> out;
    sql::Statement st =
        impl_->db.cached(std::string("SELECT ") + kEdgeColumns + " FROM edges WHERE scene_id = ? ORDER BY id");
    st.bind(1, scene);
    while (st.step()) out.push_back(read_edge_row(st));
    return out;
  });
}

std::vector<Edge> SqliteBackend::parent_edges(NodeId child) const {
  return guarded(*impl_, [&] {
    std::vector<Edge> out;
    sql::Statement st =
        impl_->db.cached(std::string("SELECT ") + kEdgeColumns + " FROM edges WHERE child_id = ? ORDER BY id");
    st.bind(1, child);
    while (st.step()) out.push_back(read_edge_row(st));
    return out;
  });
}

std::vector<Edge> SqliteBackend::child_edges(NodeId parent) const {
  return guarded(*impl_, [&] {
    std::vector<Edge> out;
    sql::Statement st =
        impl_->db.cached(std::string("SELECT ") + kEdgeColumns + " FROM edges WHERE parent_id = ? ORDER BY id");
    st.bind(1, parent);
    while (st.step()) out.push_back(read_edge_row(st));
    return out;
  });
}

void SqliteBackend::set_candidates(NodeId child, const std::vector<Candidate>& candidates) {
  for (const Candidate& c : candidates) {
    require_finite(c.probability, "candidate probability", child);
    require_finite(c.log_odds, "candidate log-odds", child);
    require_finite(c.decision, "candidate decision score", child);
  }
  guarded(*impl_, [&] {
    impl_->db.cached("DELETE FROM candidates WHERE child_id = ?").bind(1, child).run();
    sql::Statement st = impl_->db.cached(
        "INSERT INTO candidates(child_id, parent_id, probability, log_odds, observations, decision) "
        "VALUES (?,?,?,?,?,?)");
    for (const Candidate& c : candidates) {
      st.bind(1, child);
      bind_parent(st, 2, c.parent_id);
      st.bind(3, c.probability).bind(4, c.log_odds).bind(5, c.observations).bind(6, c.decision);
      st.run();
    }
  });
}

std::vector<Candidate> SqliteBackend::candidates(NodeId child) const {
  return guarded(*impl_, [&] {
    std::vector<Candidate> out;
    sql::Statement st = impl_->db.cached(
        "SELECT child_id, parent_id, probability, log_odds, observations, decision FROM candidates "
        "WHERE child_id = ? ORDER BY probability DESC, ifnull(parent_id, 0)");
    st.bind(1, child);
    while (st.step()) out.push_back(read_candidate(st));
    return out;
  });
}

std::vector<Candidate> SqliteBackend::scene_candidates(SceneId scene) const {
  return guarded(*impl_, [&] {
    std::vector<Candidate> out;
    sql::Statement st = impl_->db.cached(
        "SELECT c.child_id, c.parent_id, c.probability, c.log_odds, c.observations, c.decision "
        "FROM candidates c JOIN nodes n ON n.id = c.child_id WHERE n.scene_id = ? "
        "ORDER BY c.child_id, ifnull(c.parent_id, 0)");
    st.bind(1, scene);
    while (st.step()) out.push_back(read_candidate(st));
    return out;
  });
}

void SqliteBackend::add_candidate_history(const std::vector<CandidateSnapshot>& snapshots) {
  guarded(*impl_, [&] {
    sql::Statement st = impl_->db.cached(
        "INSERT INTO candidate_history(child_id, frame, parent_id, probability, log_odds) VALUES (?,?,?,?,?)");
    for (const CandidateSnapshot& s : snapshots) {
      require_finite(s.probability, "history probability", s.child_id);
      require_finite(s.log_odds, "history log-odds", s.child_id);
      st.bind(1, s.child_id).bind(2, s.frame);
      bind_parent(st, 3, s.parent_id);
      st.bind(4, s.probability).bind(5, s.log_odds);
      st.run();
    }
  });
}

std::vector<CandidateSnapshot> SqliteBackend::candidate_history(NodeId child) const {
  return guarded(*impl_, [&] {
    std::vector<CandidateSnapshot> out;
    sql::Statement st = impl_->db.cached(
        "SELECT child_id, frame, parent_id, probability, log_odds FROM candidate_history WHERE child_id = ? "
        "ORDER BY frame, rowid");
    st.bind(1, child);
    while (st.step()) out.push_back(read_snapshot(st));
    return out;
  });
}

std::vector<CandidateSnapshot> SqliteBackend::scene_candidate_history(SceneId scene) const {
  return guarded(*impl_, [&] {
    std::vector<CandidateSnapshot> out;
    sql::Statement st = impl_->db.cached(
        "SELECT h.child_id, h.frame, h.parent_id, h.probability, h.log_odds FROM candidate_history h "
        "JOIN nodes n ON n.id = h.child_id WHERE n.scene_id = ? ORDER BY h.child_id, h.frame, h.rowid");
    st.bind(1, scene);
    while (st.step()) out.push_back(read_snapshot(st));
    return out;
  });
}

}  // namespace fsg
