// Scenes, nodes and merge provenance on the server (the SQLite twin:
// storage/store_nodes.cpp; same checks, same messages).
#include "storage/internal/store_impl.h"
#include "storage/postgres/pg_backend.h"
#include "storage/postgres/pg_rows.h"

namespace fsg {
namespace {

using K = StoreError::Kind;
using pg::Params;

const std::string kNodeInsert =
    "INSERT INTO nodes(scene_id, external_id, role, label, score, cx, cy, cz, min_x, min_y, min_z, "
    "max_x, max_y, max_z, obb, point_count, observation_count, first_frame, last_frame, status, existence, "
    "tentative, id) VALUES ($1,$2,$3,$4,$5,$6,$7,$8,$9,$10,$11,$12,$13,$14,$15,$16,$17,$18,$19,$20,$21,$22,";

}  // namespace

// ---- scenes ---------------------------------------------------------------------

SceneId PgBackend::add_scene(const Scene& scene) {
  validate_scene(scene);
  return guarded([&] {
    if (find_scene(scene.name)) throw StoreError(K::Invalid, "scene '" + scene.name + "' already exists");
    Params p;
    pg_rows::bind_scene(p, scene);
    return db_->query("INSERT INTO scenes(name, up_x, up_y, up_z, ref_view, source, config_json, frame_qw, frame_qx, "
                      "frame_qy, frame_qz) VALUES ($1,$2,$3,$4,$5,$6,$7,$8,$9,$10,$11) RETURNING id",
                      p)
        .int64(0, 0);
  });
}

void PgBackend::update_scene(const Scene& scene) {
  validate_scene(scene);
  guarded([&] {
    Params p;
    pg_rows::bind_scene(p, scene);
    p.add(scene.id);
    const pg::Result r = db_->query(
        "UPDATE scenes SET name=$1, up_x=$2, up_y=$3, up_z=$4, ref_view=$5, source=$6, config_json=$7, frame_qw=$8, "
        "frame_qx=$9, frame_qy=$10, frame_qz=$11 WHERE id=$12",
        p);
    if (r.affected() == 0) throw StoreError(K::NotFound, "no scene with id " + std::to_string(scene.id));
  });
}

void PgBackend::delete_scene(SceneId id) {
  guarded([&] { db_->query("DELETE FROM scenes WHERE id = $1", Params().add(id)); });
}

std::vector<Scene> PgBackend::scenes() const {
  return guarded([&] {
    const pg::Result r = db_->query(std::string("SELECT ") + pg_rows::kSceneColumns + " FROM scenes ORDER BY id");
    std::vector<Scene> out;
    for (int i = 0; i < r.rows(); ++i) out.push_back(pg_rows::scene(r, i));
    return out;
  });
}

std::optional<Scene> PgBackend::find_scene(const std::string& name) const {
  return guarded([&]() -> std::optional<Scene> {
    const pg::Result r =
        db_->query(std::string("SELECT ") + pg_rows::kSceneColumns + " FROM scenes WHERE name = $1", Params().add(name));
    if (r.rows() == 0) return std::nullopt;
    return pg_rows::scene(r, 0);
  });
}

std::optional<Scene> PgBackend::find_scene(SceneId id) const {
  return guarded([&]() -> std::optional<Scene> {
    const pg::Result r =
        db_->query(std::string("SELECT ") + pg_rows::kSceneColumns + " FROM scenes WHERE id = $1", Params().add(id));
    if (r.rows() == 0) return std::nullopt;
    return pg_rows::scene(r, 0);
  });
}

// ---- nodes ------------------------------------------------------------------------

NodeId PgBackend::add_node(const Node& node) {
  validate_node(node);
  return guarded([&] {
    Params p;
    pg_rows::bind_node(p, node);
    if (node.id > 0) {
      // Keep the id when it is free; the sequence then never hands it out
      // (it moves past it, as SQLite's next id is past the largest).
      Params keep = p;
      keep.add(node.id);
      const pg::Result r = db_->query(kNodeInsert + "$23) ON CONFLICT (id) DO NOTHING RETURNING id", keep);
      if (r.rows() == 1) {
        db_->query("SELECT setval('nodes_id_seq', greatest($1::bigint, (SELECT last_value FROM nodes_id_seq)))",
                   Params().add(node.id));
        return node.id;
      }
    }
    return db_->query(kNodeInsert + "nextval('nodes_id_seq')) RETURNING id", p).int64(0, 0);
  });
}

void PgBackend::update_node(const Node& node) {
  validate_node(node);
  guarded([&] {
    Params p;
    pg_rows::bind_node(p, node);
    p.add(node.id);
    const pg::Result r = db_->query(
        "UPDATE nodes SET scene_id=$1, external_id=$2, role=$3, label=$4, score=$5, cx=$6, cy=$7, cz=$8, min_x=$9, "
        "min_y=$10, min_z=$11, max_x=$12, max_y=$13, max_z=$14, obb=$15, point_count=$16, observation_count=$17, "
        "first_frame=$18, last_frame=$19, status=$20, existence=$21, tentative=$22 WHERE id=$23",
        p);
    if (r.affected() == 0) throw StoreError(K::NotFound, "no node with id " + std::to_string(node.id));
  });
}

std::optional<Node> PgBackend::find_node(NodeId id) const {
  return guarded([&]() -> std::optional<Node> {
    const pg::Result r =
        db_->query(std::string("SELECT ") + pg_rows::kNodeColumns + " FROM nodes WHERE id = $1", Params().add(id));
    if (r.rows() == 0) return std::nullopt;
    return pg_rows::node(r, 0);
  });
}

std::optional<Node> PgBackend::find_node_by_external_id(SceneId scene, const std::string& external_id) const {
  return guarded([&]() -> std::optional<Node> {
    const pg::Result r = db_->query(std::string("SELECT ") + pg_rows::kNodeColumns +
                                        " FROM nodes WHERE scene_id = $1 AND external_id = $2",
                                    Params().add(scene).add(external_id));
    if (r.rows() == 0) return std::nullopt;
    return pg_rows::node(r, 0);
  });
}

std::vector<Node> PgBackend::nodes(SceneId scene) const {
  return guarded([&] {
    const pg::Result r = db_->query(
        std::string("SELECT ") + pg_rows::kNodeColumns + " FROM nodes WHERE scene_id = $1 ORDER BY id",
        Params().add(scene));
    std::vector<Node> out;
    out.reserve(static_cast<std::size_t>(r.rows()));
    for (int i = 0; i < r.rows(); ++i) out.push_back(pg_rows::node(r, i));
    return out;
  });
}

void PgBackend::set_existence(NodeId id, std::optional<double> existence, bool tentative) {
  if (existence && !(*existence >= 0.0 && *existence <= 1.0))
    throw StoreError(K::Invalid, "node " + std::to_string(id) + ": existence outside [0, 1]");
  guarded([&] {
    Params p;
    if (existence)
      p.add(*existence);
    else
      p.add_null();
    p.add(tentative ? 1 : 0).add(id);
    if (db_->query("UPDATE nodes SET existence = $1, tentative = $2 WHERE id = $3", p).affected() == 0)
      throw StoreError(K::NotFound, "no node with id " + std::to_string(id));
  });
}

// ---- merges -----------------------------------------------------------------------

void PgBackend::merge_node(const NodeMerge& m) {
  guarded([&] {
    const Node old_node = get_node(m.old_id);
    const Node survivor = get_node(m.survivor_id);
    if (old_node.scene_id != survivor.scene_id)
      throw StoreError(K::Invalid, "cannot merge node " + std::to_string(m.old_id) + " into node " +
                                       std::to_string(m.survivor_id) + " of another scene");
    if (survivor.status != NodeStatus::Active)
      throw StoreError(K::Invalid, "cannot merge node " + std::to_string(m.old_id) + " into node " +
                                       std::to_string(m.survivor_id) + ", which was itself merged away");
    nested_begin("merge_node");
    try {
      const Params both = Params().add(m.survivor_id).add(m.old_id);
      // A frame that saw both keeps one sighting, as in the SQLite backend
      // (store_nodes.cpp): the union of the boxes, the better score.
      db_->query("UPDATE observations s SET x0 = LEAST(s.x0, o.x0), y0 = LEAST(s.y0, o.y0), "
                 "x1 = GREATEST(s.x1, o.x1), y1 = GREATEST(s.y1, o.y1), score = GREATEST(s.score, o.score) "
                 "FROM observations o WHERE s.node_id = $1 AND o.node_id = $2 AND o.frame = s.frame",
                 both);
      db_->query("DELETE FROM observations o WHERE o.node_id = $2 AND EXISTS "
                 "(SELECT 1 FROM observations s WHERE s.node_id = $1 AND s.frame = o.frame)",
                 both);
      db_->query("UPDATE observations SET node_id = $1 WHERE node_id = $2", both);
      db_->query("UPDATE candidate_history SET child_id = $1 WHERE child_id = $2", both);
      const Params old_id = Params().add(m.old_id);
      db_->query("DELETE FROM edges WHERE child_id = $1 OR parent_id = $1", old_id);
      db_->query("DELETE FROM candidates WHERE child_id = $1 OR parent_id = $1", old_id);
      db_->query("DELETE FROM node_geometry WHERE node_id = $1", old_id);
      db_->query("DELETE FROM node_label_votes WHERE node_id = $1", old_id);  // as its points: the survivor has them
      db_->query("UPDATE nodes SET status = 1, point_count = 0, tentative = 0 WHERE id = $1", old_id);
      db_->query("INSERT INTO node_merges(old_id, survivor_id, scene_id, frame) VALUES ($1,$2,$3,$4)",
                 Params().add(m.old_id).add(m.survivor_id).add(old_node.scene_id).add(m.frame));
      nested_commit("merge_node");
    } catch (...) {
      nested_abort("merge_node");
      throw;
    }
  });
}

std::optional<NodeMerge> PgBackend::merged_into(NodeId old_id) const {
  return guarded([&]() -> std::optional<NodeMerge> {
    const pg::Result r =
        db_->query("SELECT old_id, survivor_id, frame FROM node_merges WHERE old_id = $1", Params().add(old_id));
    if (r.rows() == 0) return std::nullopt;
    return NodeMerge{r.int64(0, 0), r.int64(0, 1), r.int64(0, 2)};
  });
}

std::vector<NodeMerge> PgBackend::merges(SceneId scene) const {
  return guarded([&] {
    const pg::Result r = db_->query(
        "SELECT old_id, survivor_id, frame FROM node_merges WHERE scene_id = $1 ORDER BY frame, seq", Params().add(scene));
    std::vector<NodeMerge> out;
    for (int i = 0; i < r.rows(); ++i) out.push_back({r.int64(i, 0), r.int64(i, 1), r.int64(i, 2)});
    return out;
  });
}

}  // namespace fsg
