// Per-node label votes on the server (schema version 6; the SQLite twin and
// the meaning: storage/store_label_votes.cpp).
#include "storage/internal/store_impl.h"
#include "storage/postgres/pg_backend.h"

namespace fsg {

void PgBackend::set_label_votes(NodeId node, const LabelVotes& votes) {
  validate_label_votes(node, votes);
  guarded([&] {
    db_->query("DELETE FROM node_label_votes WHERE node_id = $1", pg::Params().add(node));
    for (const auto& [label, v] : votes)
      db_->query("INSERT INTO node_label_votes(node_id, label, votes) VALUES ($1,$2,$3)",
                 pg::Params().add(node).add(label).add(v));
  });
}

std::vector<std::pair<NodeId, LabelVotes>> PgBackend::scene_label_votes(SceneId scene) const {
  return guarded([&] {
    std::vector<std::pair<NodeId, LabelVotes>> out;
    const pg::Result r = db_->query(
        "SELECT v.node_id, v.label, v.votes FROM node_label_votes v JOIN nodes n ON n.id = v.node_id "
        "WHERE n.scene_id = $1 ORDER BY v.node_id, v.label",
        pg::Params().add(scene));
    for (int i = 0; i < r.rows(); ++i) {
      const NodeId id = r.int64(i, 0);
      if (out.empty() || out.back().first != id) out.emplace_back(id, LabelVotes{});
      out.back().second[r.text(i, 1)] = r.real(i, 2);
    }
    return out;
  });
}

}  // namespace fsg
