#include "storage/postgres/pg_rows.h"

#include "storage/internal/obb_codec.h"
#include "storage/internal/store_impl.h"

#include <cstring>

namespace fsg::pg_rows {
namespace {

NodeId parent_at(const pg::Result& r, int row, int col) { return r.is_null(row, col) ? kNoNode : r.int64(row, col); }

}  // namespace

const char* const kSceneColumns =
    "id, name, up_x, up_y, up_z, ref_view, source, config_json, frame_qw, frame_qx, frame_qy, frame_qz";

Scene scene(const pg::Result& r, int i) {
  Scene s;
  s.id = r.int64(i, 0);
  s.name = r.text(i, 1);
  s.up = {r.real(i, 2), r.real(i, 3), r.real(i, 4)};
  if (!r.is_null(i, 5)) s.reference_view = reference_view_from_json(r.text(i, 5));
  s.source = r.text(i, 6);
  s.config_json = r.text(i, 7);
  s.world_to_scene = Eigen::Quaterniond(r.real(i, 8), r.real(i, 9), r.real(i, 10), r.real(i, 11));
  return s;
}

void bind_scene(pg::Params& p, const Scene& s) {
  p.add(s.name).add(s.up.x()).add(s.up.y()).add(s.up.z());
  if (s.reference_view)
    p.add(reference_view_to_json(*s.reference_view));
  else
    p.add_null();
  p.add(s.source).add(s.config_json);
  const Eigen::Quaterniond& q = s.world_to_scene;
  p.add(q.w()).add(q.x()).add(q.y()).add(q.z());
}

const char* const kNodeColumns =
    "id, scene_id, external_id, role, label, score, cx, cy, cz, min_x, min_y, min_z, max_x, max_y, max_z, "
    "obb, point_count, observation_count, first_frame, last_frame, status, existence, tentative";

Node node(const pg::Result& r, int i) {
  Node n;
  n.id = r.int64(i, 0);
  n.scene_id = r.int64(i, 1);
  n.external_id = r.text(i, 2);
  const std::int64_t role = r.int64(i, 3);
  if (role < 0 || role > 2) throw std::runtime_error("node role " + std::to_string(role) + " is out of range");
  n.role = static_cast<Role>(role);
  n.label = r.text(i, 4);
  n.score = r.real(i, 5);
  n.centroid = {r.real(i, 6), r.real(i, 7), r.real(i, 8)};
  n.box.min = {r.real(i, 9), r.real(i, 10), r.real(i, 11)};
  n.box.max = {r.real(i, 12), r.real(i, 13), r.real(i, 14)};
  if (!r.is_null(i, 15)) {
    const std::vector<std::uint8_t> blob = r.blob(i, 15);
    n.oriented_box = obb_codec::decode(blob.data(), blob.size());
  }
  n.point_count = r.int64(i, 16);
  n.observation_count = r.int64(i, 17);
  n.first_frame = r.int64(i, 18);
  n.last_frame = r.int64(i, 19);
  n.status = r.int64(i, 20) == 0 ? NodeStatus::Active : NodeStatus::Retired;
  if (!r.is_null(i, 21)) n.existence = r.real(i, 21);
  n.tentative = r.int64(i, 22) != 0;
  return n;
}

void bind_node(pg::Params& p, const Node& n) {
  p.add(n.scene_id).add(n.external_id).add(static_cast<int>(n.role)).add(n.label).add(n.score);
  for (int k = 0; k < 3; ++k) p.add(n.centroid[k]);
  for (int k = 0; k < 3; ++k) p.add(n.box.min[k]);
  for (int k = 0; k < 3; ++k) p.add(n.box.max[k]);
  if (n.oriented_box) {
    const std::array<double, 10> v = obb_codec::encode(*n.oriented_box);
    p.add_blob(v.data(), obb_codec::kBytes);
  } else {
    p.add_null();
  }
  p.add(n.point_count).add(n.observation_count).add(n.first_frame).add(n.last_frame);
  p.add(static_cast<int>(n.status));
  if (n.existence)
    p.add(*n.existence);
  else
    p.add_null();
  p.add(n.tentative ? 1 : 0);
}

const char* const kEdgeColumns =
    "id, scene_id, child_id, parent_id, kind, relation, posterior, log_odds, decision, status";

Edge edge(const pg::Result& r, int i) {
  Edge e;
  e.id = r.int64(i, 0);
  e.scene_id = r.int64(i, 1);
  e.child_id = r.int64(i, 2);
  e.parent_id = r.int64(i, 3);
  e.kind = r.int64(i, 4) == 0 ? EdgeKind::Part : EdgeKind::Remote;
  e.relation = r.text(i, 5);
  e.posterior = r.real(i, 6);
  e.log_odds = r.real(i, 7);
  e.decision = r.real(i, 8);
  e.status = r.int64(i, 9) == 0 ? EdgeStatus::Provisional : EdgeStatus::Confirmed;
  return e;
}

const char* const kCandidateColumns = "c.child_id, c.parent_id, c.probability, c.log_odds, c.observations, c.decision";

Candidate candidate(const pg::Result& r, int i) {
  Candidate c;
  c.child_id = r.int64(i, 0);
  c.parent_id = parent_at(r, i, 1);
  c.probability = r.real(i, 2);
  c.log_odds = r.real(i, 3);
  c.observations = r.int64(i, 4);
  c.decision = r.real(i, 5);
  return c;
}

const char* const kSnapshotColumns = "h.child_id, h.frame, h.parent_id, h.probability, h.log_odds";

CandidateSnapshot snapshot(const pg::Result& r, int i) {
  CandidateSnapshot s;
  s.child_id = r.int64(i, 0);
  s.frame = r.int64(i, 1);
  s.parent_id = parent_at(r, i, 2);
  s.probability = r.real(i, 3);
  s.log_odds = r.real(i, 4);
  return s;
}

const char* const kObservationColumns =
    "o.node_id, o.frame, o.x0, o.y0, o.x1, o.y1, o.score, o.cam_x, o.cam_y, o.cam_z, o.dir_x, o.dir_y, o.dir_z";

Observation observation(const pg::Result& r, int i) {
  Observation o;
  o.node_id = r.int64(i, 0);
  o.frame = r.int64(i, 1);
  o.box2d = {r.real(i, 2), r.real(i, 3), r.real(i, 4), r.real(i, 5)};
  o.score = r.real(i, 6);
  o.camera_position = {r.real(i, 7), r.real(i, 8), r.real(i, 9)};
  o.view_direction = {r.real(i, 10), r.real(i, 11), r.real(i, 12)};
  return o;
}

}  // namespace fsg::pg_rows
