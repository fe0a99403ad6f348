// Scenes and nodes.
#include "storage/internal/obb_codec.h"
#include "storage/internal/store_impl.h"

#include <cmath>
#include <cstring>
#include <set>

namespace fsg {

using K = StoreError::Kind;

void validate_node(const Node& n) {
  if (!n.centroid.allFinite() || !n.box.min.allFinite() || !n.box.max.allFinite() || !std::isfinite(n.score))
    throw StoreError(K::Invalid, "node '" + n.label + "' has a non-finite centroid, box or score");
  if (n.box.is_empty())
    throw StoreError(K::Invalid, "node '" + n.label + "' has an empty box (min > max on some axis)");
  if (n.existence && !(*n.existence >= 0.0 && *n.existence <= 1.0))
    throw StoreError(K::Invalid, "node '" + n.label + "' has an existence outside [0, 1]");
}

void validate_scene(const Scene& s) {
  if (s.name.empty()) throw StoreError(K::Invalid, "a scene needs a non-empty name");
  if (!s.up.allFinite() || s.up.norm() < 1e-9)
    throw StoreError(K::Invalid, "scene '" + s.name + "' has an invalid up axis");
  if (!s.world_to_scene.coeffs().allFinite() || std::abs(s.world_to_scene.norm() - 1.0) > 1e-6)
    throw StoreError(K::Invalid, "scene '" + s.name + "' has a world-to-scene rotation that is not a unit quaternion");
}

void bind_node_fields(sql::Statement& st, const Node& n) {
  st.bind(1, n.scene_id).bind(2, n.external_id).bind(3, static_cast<int>(n.role)).bind(4, n.label);
  st.bind(5, n.score);
  for (int k = 0; k < 3; ++k) st.bind(6 + k, n.centroid[k]);
  for (int k = 0; k < 3; ++k) st.bind(9 + k, n.box.min[k]);
  for (int k = 0; k < 3; ++k) st.bind(12 + k, n.box.max[k]);
  if (n.oriented_box) {
    const std::array<double, 10> v = obb_codec::encode(*n.oriented_box);
    st.bind_blob(15, v.data(), obb_codec::kBytes);
  } else {
    st.bind_null(15);
  }
  st.bind(16, n.point_count).bind(17, n.observation_count).bind(18, n.first_frame);
  st.bind(19, n.last_frame).bind(20, static_cast<int>(n.status));
  if (n.existence)
    st.bind(21, *n.existence);
  else
    st.bind_null(21);
  st.bind(22, n.tentative ? 1 : 0);
}

namespace {

constexpr const char* kInsertNodeColumns =
    "INSERT INTO nodes(scene_id, external_id, role, label, score, cx, cy, cz, min_x, min_y, min_z, "
    "max_x, max_y, max_z, obb, point_count, observation_count, first_frame, last_frame, status, existence, "
    "tentative, id";

std::string placeholders(int n) {
  std::string s = "(";
  for (int i = 0; i < n; ++i) s += i ? ",?" : "?";
  return s + ")";
}

}  // namespace

const std::string kInsertNodeSql = std::string(kInsertNodeColumns) + ") VALUES " + placeholders(23);

std::string insert_nodes_from_bulk_rows_sql() {
  const std::string columns = std::string(kInsertNodeColumns).substr(std::strlen("INSERT INTO nodes(")) +
                              ", geometry, geometry_points";
  return std::string(kInsertNodeColumns) + ", geometry, geometry_points) SELECT " + columns + " FROM fsg_bulk_rows";
}

namespace {

Scene read_scene_row(const sql::Statement& st) {
  Scene s;
  s.id = st.column_int64(0);
  s.name = st.column_text(1);
  s.up = {st.column_double(2), st.column_double(3), st.column_double(4)};
  if (!st.column_is_null(5)) s.reference_view = reference_view_from_json(st.column_text(5));
  s.source = st.column_text(6);
  s.config_json = st.column_text(7);
  s.world_to_scene = Eigen::Quaterniond(st.column_double(8), st.column_double(9), st.column_double(10),
                                        st.column_double(11));
  return s;
}

constexpr const char* kSceneColumns =
    "id, name, up_x, up_y, up_z, ref_view, source, config_json, frame_qw, frame_qx, frame_qy, frame_qz";

void bind_scene_fields(sql::Statement& st, const Scene& s) {
  st.bind(1, s.name).bind(2, s.up.x()).bind(3, s.up.y()).bind(4, s.up.z());
  if (s.reference_view)
    st.bind(5, reference_view_to_json(*s.reference_view));
  else
    st.bind_null(5);
  st.bind(6, s.source).bind(7, s.config_json);
  const Eigen::Quaterniond& q = s.world_to_scene;
  st.bind(8, q.w()).bind(9, q.x()).bind(10, q.y()).bind(11, q.z());
}


}  // namespace

// ---- scenes ---------------------------------------------------------------------

SceneId SqliteBackend::add_scene(const Scene& scene) {
  validate_scene(scene);
  return guarded(*impl_, [&] {
    if (find_scene(scene.name)) throw StoreError(K::Invalid, "scene '" + scene.name + "' already exists");
    sql::Statement st = impl_->db.cached(
        "INSERT INTO scenes(name, up_x, up_y, up_z, ref_view, source, config_json, frame_qw, frame_qx, frame_qy, "
        "frame_qz) VALUES (?,?,?,?,?,?,?,?,?,?,?)");
    bind_scene_fields(st, scene);
    st.run();
    return impl_->db.last_insert_rowid();
  });
}

void SqliteBackend::update_scene(const Scene& scene) {
  validate_scene(scene);
  guarded(*impl_, [&] {
    sql::Statement st = impl_->db.cached(
        "UPDATE scenes SET name=?, up_x=?, up_y=?, up_z=?, ref_view=?, source=?, config_json=?, frame_qw=?, "
        "frame_qx=?, frame_qy=?, frame_qz=? WHERE id=?");
    bind_scene_fields(st, scene);
    st.bind(12, scene.id);
    st.run();
    if (impl_->db.changes() == 0) throw StoreError(K::NotFound, "no scene with id " + std::to_string(scene.id));
  });
}

void SqliteBackend::delete_scene(SceneId id) {
  guarded(*impl_, [&] {
    impl_->db.cached("DELETE FROM scenes WHERE id = ?").bind(1, id).run();
    impl_->touched();
  });
}

std::vector<Scene> SqliteBackend::scenes() const {
  return guarded(*impl_, [&] {
    std::vector<Scene> out;
    sql::Statement st = impl_->db.cached(std::string("SELECT ") + kSceneColumns + " FROM scenes ORDER BY id");
    while (st.step()) out.push_back(read_scene_row(st));
    return out;
  });
}

std::optional<Scene> SqliteBackend::find_scene(const std::string& name) const {
  return guarded(*impl_, [&]() -> std::optional<Scene> {
    sql::Statement st = impl_->db.cached(std::string("SELECT ") + kSceneColumns + " FROM scenes WHERE name = ?");
    st.bind(1, name);
    if (!st.step()) return std::nullopt;
    return read_scene_row(st);
  });
}

std::optional<Scene> SqliteBackend::find_scene(SceneId id) const {
  return guarded(*impl_, [&]() -> std::optional<Scene> {
    sql::Statement st = impl_->db.cached(std::string("SELECT ") + kSceneColumns + " FROM scenes WHERE id = ?");
    st.bind(1, id);
    if (!st.step()) return std::nullopt;
    return read_scene_row(st);
  });
}

// ---- nodes ------------------------------------------------------------------------

NodeId SqliteBackend::add_node(const Node& node) {
  validate_node(node);
  return guarded(*impl_, [&] {
    bool keep_id = node.id > 0 &&
                   impl_->db.cached("SELECT 1 FROM nodes WHERE id = ?").bind(1, node.id).step() == false;
    sql::Statement st = impl_->db.cached(kInsertNodeSql);
    bind_node_fields(st, node);
    if (keep_id)
      st.bind(23, node.id);
    else
      st.bind_null(23);
    st.run();
    impl_->touched();
    return impl_->db.last_insert_rowid();
  });
}

void SqliteBackend::update_node(const Node& node) {
  validate_node(node);
  guarded(*impl_, [&] {
    sql::Statement st = impl_->db.cached(
        "UPDATE nodes SET scene_id=?, external_id=?, role=?, label=?, score=?, cx=?, cy=?, cz=?, min_x=?, "
        "min_y=?, min_z=?, max_x=?, max_y=?, max_z=?, obb=?, point_count=?, observation_count=?, "
        "first_frame=?, last_frame=?, status=?, existence=?, tentative=? WHERE id=?");
    bind_node_fields(st, node);
    st.bind(23, node.id);
    st.run();
    if (impl_->db.changes() == 0) throw StoreError(K::NotFound, "no node with id " + std::to_string(node.id));
    impl_->touched();
  });
}

std::optional<Node> SqliteBackend::find_node(NodeId id) const {
  return guarded(*impl_, [&]() -> std::optional<Node> {
    sql::Statement st = impl_->db.cached(std::string("SELECT ") + kNodeColumns + " FROM nodes WHERE id = ?");
    st.bind(1, id);
    if (!st.step()) return std::nullopt;
    return read_node_row(st);
  });
}

std::optional<Node> SqliteBackend::find_node_by_external_id(SceneId scene, const std::string& external_id) const {
  return guarded(*impl_, [&]() -> std::optional<Node> {
    sql::Statement st = impl_->db.cached(std::string("SELECT ") + kNodeColumns +
                                          " FROM nodes WHERE scene_id = ? AND external_id = ?");
    st.bind(1, scene).bind(2, external_id);
    if (!st.step()) return std::nullopt;
    return read_node_row(st);
  });
}

void SqliteBackend::set_existence(NodeId id, std::optional<double> existence, bool tentative) {
  if (existence && !(*existence >= 0.0 && *existence <= 1.0))
    throw StoreError(K::Invalid, "node " + std::to_string(id) + ": existence outside [0, 1]");
  guarded(*impl_, [&] {
    sql::Statement st = impl_->db.cached("UPDATE nodes SET existence = ?, tentative = ? WHERE id = ?");
    if (existence)
      st.bind(1, *existence);
    else
      st.bind_null(1);
    st.bind(2, tentative ? 1 : 0).bind(3, id);
    st.run();
    if (impl_->db.changes() == 0) throw StoreError(K::NotFound, "no node with id " + std::to_string(id));
  });
}

void SqliteBackend::merge_node(const NodeMerge& m) {
  guarded(*impl_, [&] {
    const Node old_node = get_node(m.old_id);
    const Node survivor = get_node(m.survivor_id);
    if (old_node.scene_id != survivor.scene_id)
      throw StoreError(K::Invalid, "cannot merge node " + std::to_string(m.old_id) + " into node " +
                                       std::to_string(m.survivor_id) + " of another scene");
    if (survivor.status != NodeStatus::Active)
      throw StoreError(K::Invalid, "cannot merge node " + std::to_string(m.old_id) + " into node " +
                                       std::to_string(m.survivor_id) + ", which was itself merged away");
    impl_->db.exec("SAVEPOINT merge_node");
    try {
      auto run = [&](const char* sql) {
        sql::Statement st = impl_->db.cached(sql);
        st.bind(1, m.survivor_id).bind(2, m.old_id);
        st.run();
      };
      // Its sightings and its history now belong to the survivor. A frame
      // that saw both (a wrong association reconciliation undid) keeps one
      // sighting: the union of the two 2D boxes (the pixels of both
      // detections) and the better score; camera and viewing direction are
      // the survivor's (same frame, same camera).
      run("UPDATE observations SET "
          "x0 = min(x0, (SELECT o.x0 FROM observations o WHERE o.node_id = ?2 AND o.frame = observations.frame)), "
          "y0 = min(y0, (SELECT o.y0 FROM observations o WHERE o.node_id = ?2 AND o.frame = observations.frame)), "
          "x1 = max(x1, (SELECT o.x1 FROM observations o WHERE o.node_id = ?2 AND o.frame = observations.frame)), "
          "y1 = max(y1, (SELECT o.y1 FROM observations o WHERE o.node_id = ?2 AND o.frame = observations.frame)), "
          "score = max(score, (SELECT o.score FROM observations o WHERE o.node_id = ?2 AND o.frame = observations.frame)) "
          "WHERE node_id = ?1 AND frame IN (SELECT frame FROM observations WHERE node_id = ?2)");
      run("DELETE FROM observations WHERE node_id = ?2 AND frame IN (SELECT frame FROM observations WHERE node_id = ?1)");
      run("UPDATE observations SET node_id = ? WHERE node_id = ?");
      run("UPDATE candidate_history SET child_id = ? WHERE child_id = ?");
      // Earlier merges into it now lead on to the survivor as well; their rows stay.
      auto drop = [&](const char* sql) { impl_->db.cached(sql).bind(1, m.old_id).run(); };
      drop("DELETE FROM edges WHERE child_id = ?1 OR parent_id = ?1");
      drop("DELETE FROM candidates WHERE child_id = ?1 OR parent_id = ?1");
      // Its votes are in the survivor's now; dropped like its points, so that a
      // retired node is the same whichever batch its merge fell in (--resume).
      drop("DELETE FROM node_label_votes WHERE node_id = ?1");
      sql::Statement up = impl_->db.cached(
          "UPDATE nodes SET status = 1, point_count = 0, tentative = 0, geometry = NULL, geometry_points = 0 "
          "WHERE id = ?");
      up.bind(1, m.old_id).run();
      sql::Statement ins =
          impl_->db.cached("INSERT INTO node_merges(old_id, survivor_id, scene_id, frame) VALUES (?,?,?,?)");
      ins.bind(1, m.old_id).bind(2, m.survivor_id).bind(3, old_node.scene_id).bind(4, m.frame);
      ins.run();
      impl_->db.exec("RELEASE merge_node");
    } catch (...) {
      impl_->db.exec("ROLLBACK TO merge_node");
      impl_->db.exec("RELEASE merge_node");
      throw;
    }
    impl_->touched();
  });
}

std::optional<NodeMerge> SqliteBackend::merged_into(NodeId old_id) const {
  return guarded(*impl_, [&]() -> std::optional<NodeMerge> {
    sql::Statement st = impl_->db.cached("SELECT old_id, survivor_id, frame FROM node_merges WHERE old_id = ?");
    st.bind(1, old_id);
    if (!st.step()) return std::nullopt;
    return NodeMerge{st.column_int64(0), st.column_int64(1), st.column_int64(2)};
  });
}

std::vector<NodeMerge> SqliteBackend::merges(SceneId scene) const {
  return guarded(*impl_, [&] {
    std::vector<NodeMerge> out;
    sql::Statement st = impl_->db.cached(
        "SELECT old_id, survivor_id, frame FROM node_merges WHERE scene_id = ? ORDER BY frame, rowid");
    st.bind(1, scene);
    while (st.step()) out.push_back({st.column_int64(0), st.column_int64(1), st.column_int64(2)});
    return out;
  });
}

std::vector<Node> SqliteBackend::nodes(SceneId scene) const {
  return guarded(*impl_, [&] {
    std::vector<Node> out;
    sql::Statement st =
        impl_->db.cached(std::string("SELECT ") + kNodeColumns + " FROM nodes WHERE scene_id = ? ORDER BY id");
    st.bind(1, scene);
    while (st.step()) out.push_back(read_node_row(st));
    return out;
  });
}

}  // namespace fsg
