// Row <-> struct conversions shared by the store_*.cpp files.
#include "storage/internal/obb_codec.h"
#include "storage/internal/store_impl.h"

#include <nlohmann/json.hpp>

#include <cstring>

namespace fsg {
namespace {

Role role_from_int(std::int64_t v) {
  if (v < 0 || v > 2) throw std::runtime_error("node role " + std::to_string(v) + " is out of range");
  return static_cast<Role>(v);
}

std::optional<OrientedBox> decode_obb(const std::vector<std::uint8_t>& blob) {
  if (blob.empty()) return std::nullopt;
  return obb_codec::decode(blob.data(), blob.size());
}

}  // namespace

const char* const kNodeColumns =
    "id, scene_id, external_id, role, label, score, cx, cy, cz, min_x, min_y, min_z, max_x, max_y, max_z, "
    "obb, point_count, observation_count, first_frame, last_frame, status, existence, tentative";

Node read_node_row(const sql::Statement& st) {
  Node n;
  n.id = st.column_int64(0);
  n.scene_id = st.column_int64(1);
  n.external_id = st.column_text(2);
  n.role = role_from_int(st.column_int64(3));
  n.label = st.column_text(4);
  n.score = st.column_double(5);
  n.centroid = {st.column_double(6), st.column_double(7), st.column_double(8)};
  n.box.min = {st.column_double(9), st.column_double(10), st.column_double(11)};
  n.box.max = {st.column_double(12), st.column_double(13), st.column_double(14)};
  n.oriented_box = decode_obb(st.column_blob(15));
  n.point_count = st.column_int64(16);
  n.observation_count = st.column_int64(17);
  n.first_frame = st.column_int64(18);
  n.last_frame = st.column_int64(19);
  n.status = st.column_int64(20) == 0 ? NodeStatus::Active : NodeStatus::Retired;
  if (!st.column_is_null(21)) n.existence = st.column_double(21);
  n.tentative = st.column_int64(22) != 0;
  return n;
}

const char* const kEdgeColumns =
    "id, scene_id, child_id, parent_id, kind, relation, posterior, log_odds, decision, status";

Edge read_edge_row(const sql::Statement& st) {
  Edge e;
  e.id = st.column_int64(0);
  e.scene_id = st.column_int64(1);
  e.child_id = st.column_int64(2);
  e.parent_id = st.column_int64(3);
  e.kind = st.column_int64(4) == 0 ? EdgeKind::Part : EdgeKind::Remote;
  e.relation = st.column_text(5);
  e.posterior = st.column_double(6);
  e.log_odds = st.column_double(7);
  e.decision = st.column_double(8);
  e.status = st.column_int64(9) == 0 ? EdgeStatus::Provisional : EdgeStatus::Confirmed;
  return e;
}

std::string reference_view_to_json(const ReferenceView& view) {
  nlohmann::json j;
  if (view.kind == ReferenceView::Kind::CameraPose) {
    j["kind"] = "camera_pose";
    std::vector<double> m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m.push_back(view.camera_to_world(r, c));
    j["camera_to_world"] = m;
  } else {
    j["kind"] = "direction";
    j["direction"] = {view.direction.x(), view.direction.y(), view.direction.z()};
  }
  return j.dump();
}

ReferenceView reference_view_from_json(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text);
  ReferenceView v;
  if (j.at("kind") == "camera_pose") {
    v.kind = ReferenceView::Kind::CameraPose;
    const auto m = j.at("camera_to_world").get<std::vector<double>>();
    if (m.size() != 16) throw std::runtime_error("reference view pose needs 16 numbers");
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) v.camera_to_world(r, c) = m[static_cast<std::size_t>(r * 4 + c)];
  } else {
    v.kind = ReferenceView::Kind::Direction;
    const auto d = j.at("direction").get<std::vector<double>>();
    if (d.size() != 3) throw std::runtime_error("reference view direction needs 3 numbers");
    v.direction = {d[0], d[1], d[2]};
  }
  return v;
}

}  // namespace fsg
