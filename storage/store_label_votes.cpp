// Per-node label votes (schema version 6): the score-weighted labels of the
// detections matched to a node, so a query can see that the map is unsure
// between two names (docs/query-language.md, "label score"). The PostgreSQL
// twin: storage/postgres/pg_label_votes.cpp.
#include "storage/internal/store_impl.h"

#include <cmath>

namespace fsg {

void validate_label_votes(NodeId node, const LabelVotes& votes) {
  for (const auto& [label, v] : votes) {
    if (label.empty())
      throw StoreError(StoreError::Kind::Invalid, "label votes of node " + std::to_string(node) + ": an empty label");
    if (!std::isfinite(v) || v <= 0)
      throw StoreError(StoreError::Kind::Invalid, "label votes of node " + std::to_string(node) + ": the vote for '" +
                                                      label + "' is " + std::to_string(v) +
                                                      " (expected a finite number above 0)");
  }
}

void SqliteBackend::set_label_votes(NodeId node, const LabelVotes& votes) {
  validate_label_votes(node, votes);
  guarded(*impl_, [&] {
    impl_->db.cached("DELETE FROM node_label_votes WHERE node_id = ?").bind(1, node).run();
    sql::Statement st = impl_->db.cached("INSERT INTO node_label_votes(node_id, label, votes) VALUES (?,?,?)");
    for (const auto& [label, v] : votes) {
      st.bind(1, node).bind(2, label).bind(3, v);
      st.run();
    }
  });
}

std::vector<std::pair<NodeId, LabelVotes>> SqliteBackend::scene_label_votes(SceneId scene) const {
  return guarded(*impl_, [&] {
    std::vector<std::pair<NodeId, LabelVotes>> out;
    sql::Statement st = impl_->db.cached(
        "SELECT v.node_id, v.label, v.votes FROM node_label_votes v JOIN nodes n ON n.id = v.node_id "
        "WHERE n.scene_id = ? ORDER BY v.node_id, v.label");
    st.bind(1, scene);
    while (st.step()) {
      const NodeId id = st.column_int64(0);
      if (out.empty() || out.back().first != id) out.emplace_back(id, LabelVotes{});
      out.back().second[st.column_text(1)] = st.column_double(2);
    }
    return out;
  });
}

}  // namespace fsg
