// Edges, candidate distributions and their history, geometry, observations
// and the ingest bookkeeping on the server (the SQLite twins:
// storage/store_edges.cpp and storage/store_geometry.cpp).
#include "storage/internal/point_codec.h"
#include "storage/internal/store_impl.h"
#include "storage/postgres/pg_backend.h"
#include "storage/postgres/pg_rows.h"

namespace fsg {
namespace {

using K = StoreError::Kind;
using pg::Params;

template <class T, class Read>
std::vector<T> all_rows(const pg::Result& r, Read read) {
  std::vector<T> out;
  out.reserve(static_cast<std::size_t>(r.rows()));
  for (int i = 0; i < r.rows(); ++i) out.push_back(read(r, i));
  return out;
}

}  // namespace

// ---- edges --------------------------------------------------------------------------

std::int64_t PgBackend::add_edge(const Edge& edge) {
  require_finite(edge.posterior, "edge posterior", edge.child_id);
  require_finite(edge.log_odds, "edge log-odds", edge.child_id);
  require_finite(edge.decision, "edge decision score", edge.child_id);
  return guarded([&] {
    const Node child = get_node(edge.child_id);
    const Node parent = get_node(edge.parent_id);
    if (child.scene_id != parent.scene_id)
      throw StoreError(K::Invalid, "edge " + std::to_string(edge.child_id) + " -> " + std::to_string(edge.parent_id) +
                                       " joins nodes of different scenes");
    Params p;
    p.add(child.scene_id).add(edge.child_id).add(edge.parent_id).add(static_cast<int>(edge.kind));
    p.add(level_pair(parent.role, child.role)).add(edge.relation).add(edge.posterior);
    p.add(edge.log_odds).add(edge.decision).add(static_cast<int>(edge.status));
    return db_->query("INSERT INTO edges(scene_id, child_id, parent_id, kind, level, relation, posterior, log_odds, "
                      "decision, status) VALUES ($1,$2,$3,$4,$5,$6,$7,$8,$9,$10) RETURNING id",
                      p)
        .int64(0, 0);
  });
}

void PgBackend::update_edge(const Edge& edge) {
  guarded([&] {
    Params p;
    p.add(static_cast<int>(edge.kind)).add(edge.relation).add(edge.posterior).add(edge.log_odds);
    p.add(edge.decision).add(static_cast<int>(edge.status)).add(edge.id);
    const pg::Result r = db_->query(
        "UPDATE edges SET kind=$1, relation=$2, posterior=$3, log_odds=$4, decision=$5, status=$6 WHERE id=$7", p);
    if (r.affected() == 0) throw StoreError(K::NotFound, "no edge with id " + std::to_string(edge.id));
  });
}

void PgBackend::delete_edges_of_child(NodeId child) {
  guarded([&] { db_->query("DELETE FROM edges WHERE child_id = $1", Params().add(child)); });
}

std::vector<Edge> PgBackend::edges(SceneId scene) const {
  return guarded([&] {
    return all_rows<Edge>(db_->query(std::string("SELECT ") + pg_rows::kEdgeColumns +
                                         " FROM edges WHERE scene_id = $1 ORDER BY id",
                                     Params().add(scene)),
                          pg_rows::edge);
  });
}

std::vector<Edge> PgBackend::parent_edges(NodeId child) const {
  return guarded([&] {
    return all_rows<Edge>(db_->query(std::string("SELECT ") + pg_rows::kEdgeColumns +
                                         " FROM edges WHERE child_id = $1 ORDER BY id",
                                     Params().add(child)),
                          pg_rows::edge);
  });
}

std::vector<Edge> PgBackend::child_edges(NodeId parent) const {
  return guarded([&] {
    return all_rows<Edge>(db_->query(std::string("SELECT ") + pg_rows::kEdgeColumns +
                                         " FROM edges WHERE parent_id = $1 ORDER BY id",
                                     Params().add(parent)),
                          pg_rows::edge);
  });
}

// ---- candidate distributions ------------------------------------------------------------

void PgBackend::set_candidates(NodeId child, const std::vector<Candidate>& candidates) {
  for (const Candidate& c : candidates) {
    require_finite(c.probability, "candidate probability", child);
    require_finite(c.log_odds, "candidate log-odds", child);
    require_finite(c.decision, "candidate decision score", child);
  }
  guarded([&] {
    db_->query("DELETE FROM candidates WHERE child_id = $1", Params().add(child));
    for (const Candidate& c : candidates) {
      Params p;
      p.add(child);
      pg_rows::add_parent(p, c.parent_id);
      p.add(c.probability).add(c.log_odds).add(c.observations).add(c.decision);
      db_->query("INSERT INTO candidates(child_id, parent_id, probability, log_odds, observations, decision) "
                 "VALUES ($1,$2,$3,$4,$5,$6)",
                 p);
    }
  });
}

std::vector<Candidate> PgBackend::candidates(NodeId child) const {
  return guarded([&] {
    return all_rows<Candidate>(
        db_->query(std::string("SELECT ") + pg_rows::kCandidateColumns +
                       " FROM candidates c WHERE child_id = $1 ORDER BY probability DESC, coalesce(parent_id, 0)",
                   Params().add(child)),
        pg_rows::candidate);
  });
}

std::vector<Candidate> PgBackend::scene_candidates(SceneId scene) const {
  return guarded([&] {
    return all_rows<Candidate>(
        db_->query(std::string("SELECT ") + pg_rows::kCandidateColumns +
                       " FROM candidates c JOIN nodes n ON n.id = c.child_id WHERE n.scene_id = $1 "
                       "ORDER BY c.child_id, coalesce(c.parent_id, 0)",
                   Params().add(scene)),
        pg_rows::candidate);
  });
}

void PgBackend::add_candidate_history(const std::vector<CandidateSnapshot>& snapshots) {
  guarded([&] {
    for (const CandidateSnapshot& s : snapshots) {
      require_finite(s.probability, "history probability", s.child_id);
      require_finite(s.log_odds, "history log-odds", s.child_id);
      Params p;
      p.add(s.child_id).add(s.frame);
      pg_rows::add_parent(p, s.parent_id);
      p.add(s.probability).add(s.log_odds);
      db_->query("INSERT INTO candidate_history(child_id, frame, parent_id, probability, log_odds) "
                 "VALUES ($1,$2,$3,$4,$5)",
                 p);
    }
  });
}

std::vector<CandidateSnapshot> PgBackend::candidate_history(NodeId child) const {
  return guarded([&] {
    return all_rows<CandidateSnapshot>(
        db_->query(std::string("SELECT ") + pg_rows::kSnapshotColumns +
                       " FROM candidate_history h WHERE h.child_id = $1 ORDER BY h.frame, h.seq",
                   Params().add(child)),
        pg_rows::snapshot);
  });
}

std::vector<CandidateSnapshot> PgBackend::scene_candidate_history(SceneId scene) const {
  return guarded([&] {
    return all_rows<CandidateSnapshot>(
        db_->query(std::string("SELECT ") + pg_rows::kSnapshotColumns +
                       " FROM candidate_history h JOIN nodes n ON n.id = h.child_id WHERE n.scene_id = $1 "
                       "ORDER BY h.child_id, h.frame, h.seq",
                   Params().add(scene)),
        pg_rows::snapshot);
  });
}

// ---- geometry and observations ------------------------------------------------------------

void PgBackend::set_geometry(NodeId node, const PointCloud& points) {
  guarded([&] {
    const std::vector<std::uint8_t> blob = point_codec::encode(points);
    Params p;
    p.add(node).add(static_cast<std::int64_t>(points.xyz.size())).add_blob(blob.data(), blob.size());
    // Only for a node that is there, so that a missing one is named as the
    // SQLite file names it (where the points are an update of the node's row).
    const pg::Result r = db_->query(
        "INSERT INTO node_geometry(node_id, point_count, points) SELECT $1::bigint, $2::bigint, $3::bytea WHERE EXISTS "
        "(SELECT 1 FROM nodes WHERE id = $1::bigint) "
        "ON CONFLICT (node_id) DO UPDATE SET point_count = excluded.point_count, points = excluded.points",
        p);
    if (r.affected() == 0)
      throw StoreError(K::NotFound, "cannot set the points of node " + std::to_string(node) +
                                        ": no node with that id in '" + path() + "'");
  });
}

std::optional<PointCloud> PgBackend::geometry(NodeId node) const {
  return guarded([&]() -> std::optional<PointCloud> {
    const pg::Result r = db_->query("SELECT points FROM node_geometry WHERE node_id = $1", Params().add(node));
    if (r.rows() == 0) return std::nullopt;
    try {
      return point_codec::decode(r.blob(0, 0));
    } catch (const std::runtime_error& e) {
      throw StoreError(K::Corrupt, "database '" + path() + "': points of node " + std::to_string(node) + ": " + e.what());
    }
  });
}

void PgBackend::add_observation(const Observation& o) {
  guarded([&] {
    Params p;
    p.add(o.node_id).add(o.frame);
    for (int k = 0; k < 4; ++k) p.add(o.box2d[k]);
    p.add(o.score);
    for (int k = 0; k < 3; ++k) p.add(o.camera_position[k]);
    for (int k = 0; k < 3; ++k) p.add(o.view_direction[k]);
    db_->query("INSERT INTO observations(node_id, frame, x0, y0, x1, y1, score, cam_x, cam_y, cam_z, dir_x, dir_y, "
               "dir_z) VALUES ($1,$2,$3,$4,$5,$6,$7,$8,$9,$10,$11,$12,$13) ON CONFLICT (node_id, frame) DO UPDATE SET "
               "x0 = excluded.x0, y0 = excluded.y0, x1 = excluded.x1, y1 = excluded.y1, score = excluded.score, "
               "cam_x = excluded.cam_x, cam_y = excluded.cam_y, cam_z = excluded.cam_z, dir_x = excluded.dir_x, "
               "dir_y = excluded.dir_y, dir_z = excluded.dir_z",
               p);
  });
}

std::vector<Observation> PgBackend::observations(NodeId node) const {
  return guarded([&] {
    return all_rows<Observation>(db_->query(std::string("SELECT ") + pg_rows::kObservationColumns +
                                                " FROM observations o WHERE o.node_id = $1 ORDER BY o.frame",
                                            Params().add(node)),
                                 pg_rows::observation);
  });
}

std::vector<Observation> PgBackend::scene_observations(SceneId scene) const {
  return guarded([&] {
    return all_rows<Observation>(
        db_->query(std::string("SELECT ") + pg_rows::kObservationColumns +
                       " FROM observations o JOIN nodes n ON n.id = o.node_id WHERE n.scene_id = $1 "
                       "ORDER BY o.node_id, o.frame",
                   Params().add(scene)),
        pg_rows::observation);
  });
}

// ---- ingest bookkeeping -------------------------------------------------------------------

void PgBackend::save_ingest_state(const IngestState& s) {
  guarded([&] {
    Params p;
    p.add(s.scene_id).add(s.sequence_path).add(s.config_json).add(s.last_committed_frame);
    p.add_blob(s.engine_state.data(), s.engine_state.size());
    db_->query("INSERT INTO ingest_runs(scene_id, sequence_path, config_json, last_committed_frame, engine_state) "
               "VALUES ($1,$2,$3,$4,$5) ON CONFLICT (scene_id) DO UPDATE SET sequence_path = excluded.sequence_path, "
               "config_json = excluded.config_json, last_committed_frame = excluded.last_committed_frame, "
               "engine_state = excluded.engine_state",
               p);
  });
}

std::optional<FrameIndex> PgBackend::last_committed_frame(SceneId scene) const {
  return guarded([&]() -> std::optional<FrameIndex> {
    const pg::Result r =
        db_->query("SELECT last_committed_frame FROM ingest_runs WHERE scene_id = $1", Params().add(scene));
    if (r.rows() == 0) return std::nullopt;
    return r.int64(0, 0);
  });
}

std::optional<Store::IngestState> PgBackend::ingest_state(SceneId scene) const {
  return guarded([&]() -> std::optional<IngestState> {
    const pg::Result r = db_->query(
        "SELECT scene_id, sequence_path, config_json, last_committed_frame, engine_state FROM ingest_runs "
        "WHERE scene_id = $1",
        Params().add(scene));
    if (r.rows() == 0) return std::nullopt;
    IngestState s;
    s.scene_id = r.int64(0, 0);
    s.sequence_path = r.text(0, 1);
    s.config_json = r.text(0, 2);
    s.last_committed_frame = r.int64(0, 3);
    s.engine_state = r.blob(0, 4);
    return s;
  });
}

}  // namespace fsg
