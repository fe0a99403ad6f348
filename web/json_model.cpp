#include "web/json_model.h"

#include "engine/role_colours.h"

namespace fsg::web {
namespace {

nlohmann::json parent_json(NodeId parent) { return parent == kNoNode ? nlohmann::json(nullptr) : nlohmann::json(parent); }

}  // namespace

nlohmann::json vec3_json(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

nlohmann::json scene_json(const Scene& s) {
  nlohmann::json view = nullptr;
  if (s.reference_view)
    view = {{"kind", s.reference_view->kind == ReferenceView::Kind::CameraPose ? "camera_pose" : "direction"},
            {"direction", vec3_json(s.reference_view->view_direction())}};
  return {{"id", s.id}, {"name", s.name}, {"up", vec3_json(s.up)}, {"source", s.source}, {"reference_view", view}};
}

nlohmann::json node_json(const Node& n) {
  nlohmann::json oriented = nullptr;
  if (n.oriented_box) {
    const Eigen::Quaterniond& q = n.oriented_box->rotation;
    oriented = {{"center", vec3_json(n.oriented_box->center)},
                {"half_extents", vec3_json(n.oriented_box->half_extents)},
                {"rotation_xyzw", {q.x(), q.y(), q.z(), q.w()}}};
  }
  return {{"id", n.id},
          {"external_id", n.external_id},
          {"label", n.label},
          {"role", to_string(n.role)},
          {"score", n.score},
          {"centroid", vec3_json(n.centroid)},
          {"box", {{"min", vec3_json(n.box.min)}, {"max", vec3_json(n.box.max)}}},
          {"oriented_box", oriented},
          {"point_count", n.point_count},
          {"observation_count", n.observation_count},
          {"first_frame", n.first_frame},
          {"last_frame", n.last_frame},
          {"status", to_string(n.status)},
          {"existence", n.existence ? nlohmann::json(*n.existence) : nlohmann::json(nullptr)},
          {"tentative", n.tentative}};
}

nlohmann::json edge_json(const Edge& e) {
  return {{"id", e.id},
          {"child", e.child_id},
          {"parent", e.parent_id},
          {"kind", to_string(e.kind)},
          {"relation", e.relation},
          {"posterior", e.posterior},
          {"log_odds", e.log_odds},
          {"decision", e.decision},
          {"status", to_string(e.status)}};
}

nlohmann::json candidate_json(const Candidate& c) {
  return {{"parent", parent_json(c.parent_id)},
          {"probability", c.probability},
          {"log_odds", c.log_odds},
          {"observations", c.observations},
          {"decision", c.decision}};
}

nlohmann::json snapshot_json(const CandidateSnapshot& s) {
  return {{"frame", s.frame}, {"parent", parent_json(s.parent_id)}, {"probability", s.probability}, {"log_odds", s.log_odds}};
}

nlohmann::json observation_json(const Observation& o) {
  return {{"frame", o.frame},
          {"score", o.score},
          {"box2d", {o.box2d[0], o.box2d[1], o.box2d[2], o.box2d[3]}},
          {"camera_position", vec3_json(o.camera_position)},
          {"view_direction", vec3_json(o.view_direction)}};
}

nlohmann::json role_colours_json() {
  nlohmann::json out = nlohmann::json::object();
  for (Role r : {Role::Object, Role::Carrier, Role::Unit}) out[to_string(r)] = role_colour_hex(r);
  return out;
}

}  // namespace fsg::web
