// Per-node points, observations, and the ingest bookkeeping used by --resume.
#include "storage/internal/point_codec.h"
#include "storage/internal/store_impl.h"

namespace fsg {
namespace {

Observation read_observation(const sql::Statement& st) {
  Observation o;
  o.node_id = st.column_int64(0);
  o.frame = st.column_int64(1);
  o.box2d = {st.column_double(2), st.column_double(3), st.column_double(4), st.column_double(5)};
  o.score = st.column_double(6);
  o.camera_position = {st.column_double(7), st.column_double(8), st.column_double(9)};
  o.view_direction = {st.column_double(10), st.column_double(11), st.column_double(12)};
  return o;
}

constexpr const char* kObservationColumns =
    "o.node_id, o.frame, o.x0, o.y0, o.x1, o.y1, o.score, o.cam_x, o.cam_y, o.cam_z, o.dir_x, o.dir_y, o.dir_z";

}  // namespace

// The points live in the node's row (schema version 5): setting them is an
// update of that row, so a node that is not there is refused by name here
// (before, the foreign key of node_geometry refused it).
void SqliteBackend::set_geometry(NodeId node, const PointCloud& points) {
  guarded(*impl_, [&] {
    const std::vector<std::uint8_t> blob = point_codec::encode(points);
    sql::Statement st = impl_->db.cached("UPDATE nodes SET geometry_points = ?, geometry = ? WHERE id = ?");
    st.bind(1, static_cast<std::int64_t>(points.xyz.size())).bind_blob(2, blob.data(), blob.size()).bind(3, node);
    st.run();
    if (impl_->db.changes() == 0)
      throw StoreError(StoreError::Kind::NotFound, "cannot set the points of node " + std::to_string(node) +
                                                       ": no node with that id in '" + path() + "'");
  });
}

std::optional<PointCloud> SqliteBackend::geometry(NodeId node) const {
  return guarded(*impl_, [&]() -> std::optional<PointCloud> {
    sql::Statement st = impl_->db.cached("SELECT geometry FROM nodes WHERE id = ? AND geometry IS NOT NULL");
    st.bind(1, node);
    if (!st.step()) return std::nullopt;
    try {
      return point_codec::decode(st.column_blob(0));
    } catch (const std::runtime_error& e) {
      throw StoreError(StoreError::Kind::Corrupt,
                       "database '" + path() + "': points of node " + std::to_string(node) + ": " + e.what());
    }
  });
}

void SqliteBackend::add_observation(const Observation& o) {
  guarded(*impl_, [&] {
    sql::Statement st = impl_->db.cached(
        "INSERT OR REPLACE INTO observations(node_id, frame, x0, y0, x1, y1, score, cam_x, cam_y, cam_z, "
        "dir_x, dir_y, dir_z) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?)");
    st.bind(1, o.node_id).bind(2, o.frame);
    for (int k = 0; k < 4; ++k) st.bind(3 + k, o.box2d[k]);
    st.bind(7, o.score);
    for (int k = 0; k < 3; ++k) st.bind(8 + k, o.camera_position[k]);
    for (int k = 0; k < 3; ++k) st.bind(11 + k, o.view_direction[k]);
    st.run();
  });
}

std::vector<Observation> SqliteBackend::observations(NodeId node) const {
  return guarded(*impl_, [&] {
    std::vector<Observation> out;
    sql::Statement st = impl_->db.cached(std::string("SELECT ") + kObservationColumns +
                                          " FROM observations o WHERE o.node_id = ? ORDER BY o.frame");
    st.bind(1, node);
    while (st.step()) out.push_back(read_observation(st));
    return out;
  });
}

std::vector<Observation> SqliteBackend::scene_observations(SceneId scene) const {
  return guarded(*impl_, [&] {
    std::vector<Observation> out;
    sql::Statement st = impl_->db.cached(
        std::string("SELECT ") + kObservationColumns +
        " FROM observations o JOIN nodes n ON n.id = o.node_id WHERE n.scene_id = ? ORDER BY o.node_id, o.frame");
    st.bind(1, scene);
    while (st.step()) out.push_back(read_observation(st));
    return out;
  });
}

void SqliteBackend::save_ingest_state(const IngestState& s) {
  guarded(*impl_, [&] {
    sql::Statement st = impl_->db.cached(
        "INSERT OR REPLACE INTO ingest_runs(scene_id, sequence_path, config_json, last_committed_frame, "
        "engine_state) VALUES (?,?,?,?,?)");
    st.bind(1, s.scene_id).bind(2, s.sequence_path).bind(3, s.config_json).bind(4, s.last_committed_frame);
    st.bind_blob(5, s.engine_state.data(), s.engine_state.size());
    st.run();
  });
}

std::optional<FrameIndex> SqliteBackend::last_committed_frame(SceneId scene) const {
  return guarded(*impl_, [&]() -> std::optional<FrameIndex> {
    sql::Statement st = impl_->db.cached("SELECT last_committed_frame FROM ingest_runs WHERE scene_id = ?");
    st.bind(1, scene);
    if (!st.step()) return std::nullopt;
    return st.column_int64(0);
  });
}

std::optional<Store::IngestState> SqliteBackend::ingest_state(SceneId scene) const {
  return guarded(*impl_, [&]() -> std::optional<IngestState> {
    sql::Statement st = impl_->db.cached(
        "SELECT scene_id, sequence_path, config_json, last_committed_frame, engine_state FROM ingest_runs "
        "WHERE scene_id = ?");
    st.bind(1, scene);
    if (!st.step()) return std::nullopt;
    IngestState s;
    s.scene_id = st.column_int64(0);
    s.sequence_path = st.column_text(1);
    s.config_json = st.column_text(2);
    s.last_committed_frame = st.column_int64(3);
    s.engine_state = st.column_blob(4);
    return s;
  });
}

}  // namespace fsg
