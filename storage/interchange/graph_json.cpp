#include "storage/interchange/graph_json.h"

#include "storage/scene_frame.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace fsg {
namespace {

using json = nlohmann::json;

// ---- writing --------------------------------------------------------------------

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json node_json(const Node& n) {
  json j = {{"id", n.id},
            {"external_id", n.external_id},
            {"role", to_string(n.role)},
            {"label", n.label},
            {"score", n.score},
            {"centroid", vec(n.centroid)},
            {"box_min", vec(n.box.min)},
            {"box_max", vec(n.box.max)},
            {"point_count", n.point_count},
            {"observation_count", n.observation_count},
            {"first_frame", n.first_frame},
            {"last_frame", n.last_frame},
            {"status", to_string(n.status)}};
  if (n.oriented_box) {
    const OrientedBox& b = *n.oriented_box;
    j["oriented_box"] = {{"center", vec(b.center)},
                         {"half_extents", vec(b.half_extents)},
                         {"rotation_wxyz", {b.rotation.w(), b.rotation.x(), b.rotation.y(), b.rotation.z()}}};
  }
  if (n.existence) j["existence"] = *n.existence;
  if (n.tentative) j["tentative"] = true;
  return j;
}

json parent_json(NodeId id) { return id == kNoNode ? json(nullptr) : json(id); }

json scene_json(const SceneGraph& g, bool with_geometry, GeometryFrame frame, const Eigen::Quaterniond& world_to_scene) {
  const Scene& s = g.scene;
  json j = {{"name", s.name}, {"up", vec(s.up)}, {"source", s.source}, {"config", s.config_json}};
  // Written only when it says something, so files of scenes without a
  // rotation read and write back byte for byte as before.
  if (world_to_scene.coeffs() != Eigen::Quaterniond::Identity().coeffs())
    j["world_to_scene_wxyz"] = {world_to_scene.w(), world_to_scene.x(), world_to_scene.y(), world_to_scene.z()};
  if (frame == GeometryFrame::World) j["frame"] = "world";
  if (s.reference_view) {
    const ReferenceView& v = *s.reference_view;
    if (v.kind == ReferenceView::Kind::CameraPose) {
      json m = json::array();
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m.push_back(v.camera_to_world(r, c));
      j["reference_view"] = {{"kind", "camera_pose"}, {"camera_to_world", m}};
    } else {
      j["reference_view"] = {{"kind", "direction"}, {"direction", vec(v.direction)}};
    }
  }
  std::map<NodeId, const PointCloud*> clouds;
  if (with_geometry)
    for (const auto& [id, cloud] : g.geometry) clouds[id] = &cloud;
  json nodes = json::array();
  for (const Node& n : g.nodes) {
    json jn = node_json(n);
    auto it = clouds.find(n.id);
    if (it != clouds.end()) {
      json xyz = json::array(), rgb = json::array();
      for (const auto& p : it->second->xyz)
        for (int k = 0; k < 3; ++k) xyz.push_back(p[k]);
      for (const auto& c : it->second->rgb)
        for (std::size_t k = 0; k < 3; ++k) rgb.push_back(c[k]);
      jn["points"] = {{"xyz", xyz}, {"rgb", rgb}};
    }
    nodes.push_back(std::move(jn));
  }
  j["nodes"] = nodes;
  json edges = json::array();
  for (const Edge& e : g.edges)
    edges.push_back({{"child", e.child_id},
                     {"parent", e.parent_id},
                     {"kind", to_string(e.kind)},
                     {"relation", e.relation},
                     {"posterior", e.posterior},
                     {"log_odds", e.log_odds},
                     {"decision", e.decision},
                     {"status", to_string(e.status)}});
  j["edges"] = edges;
  json cands = json::array();
  for (const Candidate& c : g.candidates)
    cands.push_back({{"child", c.child_id},
                     {"parent", parent_json(c.parent_id)},
                     {"probability", c.probability},
                     {"log_odds", c.log_odds},
                     {"observations", c.observations},
                     {"decision", c.decision}});
  j["candidates"] = cands;
  json hist = json::array();
  for (const CandidateSnapshot& h : g.candidate_history)
    hist.push_back({{"child", h.child_id},
                    {"frame", h.frame},
                    {"parent", parent_json(h.parent_id)},
                    {"probability", h.probability},
                    {"log_odds", h.log_odds}});
  j["candidate_history"] = hist;
  json obs = json::array();
  for (const Observation& o : g.observations)
    obs.push_back({{"node", o.node_id},
                   {"frame", o.frame},
                   {"box2d", {o.box2d[0], o.box2d[1], o.box2d[2], o.box2d[3]}},
                   {"score", o.score},
                   {"camera_position", vec(o.camera_position)},
                   {"view_direction", vec(o.view_direction)}});
  j["observations"] = obs;
  return j;
}

// ---- reading: every access names its JSON path in errors -------------------------

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw FormatError(source_ + ": " + path + ": " + what);
  }
  const json& member(const json& obj, const std::string& path, const char* key) const {
    if (!obj.is_object()) fail(path, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) fail(path, std::string("missing \"") + key + "\"");
    return *it;
  }
  const json* optional(const json& obj, const char* key) const {
    auto it = obj.find(key);
    return it == obj.end() || it->is_null() ? nullptr : &*it;
  }
  double number(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(path, "expected a finite number");
    return d;
  }
  std::int64_t integer(const json& v, const std::string& path) const {
    if (!v.is_number_integer()) fail(path, "expected an integer");
    return v.get<std::int64_t>();
  }
  std::string text(const json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, "expected a string");
    return v.get<std::string>();
  }
  const json& array(const json& v, const std::string& path) const {
    if (!v.is_array()) fail(path, "expected an array");
    return v;
  }
  Eigen::Vector3d vec3(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 3) fail(path, "expected an array of 3 numbers");
    return {number(v[0], path + "[0]"), number(v[1], path + "[1]"), number(v[2], path + "[2]")};
  }
  double num_at(const json& o, const std::string& p, const char* k) const { return number(member(o, p, k), p + "." + k); }
  std::int64_t int_at(const json& o, const std::string& p, const char* k) const {
    return integer(member(o, p, k), p + "." + k);
  }
  std::string text_at(const json& o, const std::string& p, const char* k) const {
    return text(member(o, p, k), p + "." + k);
  }
  Eigen::Vector3d vec_at(const json& o, const std::string& p, const char* k) const {
    return vec3(member(o, p, k), p + "." + k);
  }
  NodeId parent_at(const json& o, const std::string& p, const char* k) const {
    const json& v = member(o, p, k);
    return v.is_null() ? kNoNode : integer(v, p + "." + k);
  }

 private:
  std::string source_;
};

Node read_node(const Reader& r, const json& j, const std::string& p) {
  Node n;
  n.id = r.int_at(j, p, "id");
  if (n.id <= 0) r.fail(p + ".id", "node ids must be positive");
  if (const json* v = r.optional(j, "external_id")) n.external_id = r.text(*v, p + ".external_id");
  const std::string role = r.text_at(j, p, "role");
  auto parsed = parse_role(role);
  if (!parsed) r.fail(p + ".role", "unknown role '" + role + "' (expected object, carrier or unit)");
  n.role = *parsed;
  n.label = r.text_at(j, p, "label");
  if (const json* v = r.optional(j, "score")) n.score = r.number(*v, p + ".score");
  n.box.min = r.vec_at(j, p, "box_min");
  n.box.max = r.vec_at(j, p, "box_max");
  if (n.box.is_empty()) r.fail(p, "box_min exceeds box_max");
  n.centroid = r.optional(j, "centroid") ? r.vec_at(j, p, "centroid") : n.box.center();
  if (const json* v = r.optional(j, "oriented_box")) {
    OrientedBox b;
    b.center = r.vec_at(*v, p + ".oriented_box", "center");
    b.half_extents = r.vec_at(*v, p + ".oriented_box", "half_extents");
    const json& q = r.member(*v, p + ".oriented_box", "rotation_wxyz");
    if (!q.is_array() || q.size() != 4) r.fail(p + ".oriented_box.rotation_wxyz", "expected 4 numbers");
    b.rotation = Eigen::Quaterniond(r.number(q[0], p), r.number(q[1], p), r.number(q[2], p), r.number(q[3], p));
    n.oriented_box = b;
  }
  if (const json* v = r.optional(j, "point_count")) n.point_count = r.integer(*v, p + ".point_count");
  if (const json* v = r.optional(j, "observation_count")) n.observation_count = r.integer(*v, p + ".observation_count");
  if (const json* v = r.optional(j, "first_frame")) n.first_frame = r.integer(*v, p + ".first_frame");
  if (const json* v = r.optional(j, "last_frame")) n.last_frame = r.integer(*v, p + ".last_frame");
  if (const json* v = r.optional(j, "status")) {
    auto s = parse_node_status(r.text(*v, p + ".status"));
    if (!s) r.fail(p + ".status", "unknown node status (expected active or retired)");
    n.status = *s;
  }
  if (const json* v = r.optional(j, "existence")) {
    n.existence = r.number(*v, p + ".existence");
    if (!(*n.existence >= 0 && *n.existence <= 1)) r.fail(p + ".existence", "expected a probability in [0, 1]");
  }
  if (const json* v = r.optional(j, "tentative")) {
    if (!v->is_boolean()) r.fail(p + ".tentative", "expected true or false");
    n.tentative = v->get<bool>();
  }
  return n;
}

PointCloud read_points(const Reader& r, const json& j, const std::string& p) {
  PointCloud c;
  const json& xyz = r.array(r.member(j, p, "xyz"), p + ".xyz");
  if (xyz.size() % 3 != 0) r.fail(p + ".xyz", "length is not a multiple of 3");
  for (std::size_t i = 0; i < xyz.size(); i += 3)
    c.xyz.emplace_back(static_cast<float>(r.number(xyz[i], p + ".xyz")), static_cast<float>(r.number(xyz[i + 1], p + ".xyz")),
                       static_cast<float>(r.number(xyz[i + 2], p + ".xyz")));
  if (const json* rgb = r.optional(j, "rgb")) {
    r.array(*rgb, p + ".rgb");
    if (!rgb->empty() && rgb->size() != xyz.size()) r.fail(p + ".rgb", "needs one colour per point");
    for (std::size_t i = 0; i < rgb->size(); i += 3) {
      std::array<std::uint8_t, 3> col{};
      for (std::size_t k = 0; k < 3; ++k) {
        const std::int64_t v = r.integer((*rgb)[i + k], p + ".rgb");
        if (v < 0 || v > 255) r.fail(p + ".rgb", "colour components must be 0..255");
        col[k] = static_cast<std::uint8_t>(v);
      }
      c.rgb.push_back(col);
    }
  }
  return c;
}

SceneGraph read_scene(const Reader& r, const json& j, const std::string& p) {
  SceneGraph g;
  g.scene.name = r.text_at(j, p, "name");
  if (g.scene.name.empty()) r.fail(p + ".name", "must not be empty");
  if (r.optional(j, "up")) g.scene.up = r.vec_at(j, p, "up");
  if (g.scene.up.norm() < 1e-9) r.fail(p + ".up", "must not be the zero vector");
  if (const json* v = r.optional(j, "source")) g.scene.source = r.text(*v, p + ".source");
  if (const json* v = r.optional(j, "config")) g.scene.config_json = r.text(*v, p + ".config");
  if (const json* v = r.optional(j, "reference_view")) {
    const std::string vp = p + ".reference_view";
    ReferenceView view;
    const std::string kind = r.text_at(*v, vp, "kind");
    if (kind == "camera_pose") {
      view.kind = ReferenceView::Kind::CameraPose;
      const json& m = r.member(*v, vp, "camera_to_world");
      if (!m.is_array() || m.size() != 16) r.fail(vp + ".camera_to_world", "expected 16 numbers (row-major 4x4)");
      for (int i = 0; i < 16; ++i) view.camera_to_world(i / 4, i % 4) = r.number(m[static_cast<std::size_t>(i)], vp);
    } else if (kind == "direction") {
      view.direction = r.vec_at(*v, vp, "direction");
      if (view.direction.norm() < 1e-9) r.fail(vp + ".direction", "must not be the zero vector");
    } else {
      r.fail(vp + ".kind", "unknown kind '" + kind + "' (expected camera_pose or direction)");
    }
    g.scene.reference_view = view;
  }
  Eigen::Quaterniond world_to_scene = Eigen::Quaterniond::Identity();
  if (const json* q = r.optional(j, "world_to_scene_wxyz")) {
    const std::string qp = p + ".world_to_scene_wxyz";
    if (!q->is_array() || q->size() != 4) r.fail(qp, "expected 4 numbers (w x y z)");
    world_to_scene = Eigen::Quaterniond(r.number((*q)[0], qp), r.number((*q)[1], qp), r.number((*q)[2], qp),
                                        r.number((*q)[3], qp));
    // Kept as written (exact round trip); rotations normalise their own copy.
    if (std::abs(world_to_scene.norm() - 1.0) > 1e-6) r.fail(qp, "is not a unit quaternion");
  }
  bool world_frame = false;
  if (const json* f = r.optional(j, "frame")) {
    const std::string frame = r.text(*f, p + ".frame");
    if (frame != "scene" && frame != "world") r.fail(p + ".frame", "unknown frame '" + frame + "' (expected scene or world)");
    world_frame = frame == "world";
  }
  std::set<NodeId> ids;
  const json& nodes = r.array(r.member(j, p, "nodes"), p + ".nodes");
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string np = p + ".nodes[" + std::to_string(i) + "]";
    Node n = read_node(r, nodes[i], np);
    if (!ids.insert(n.id).second) r.fail(np + ".id", "duplicate node id " + std::to_string(n.id));
    if (const json* pts = r.optional(nodes[i], "points")) g.geometry.emplace_back(n.id, read_points(r, *pts, np + ".points"));
    g.nodes.push_back(std::move(n));
  }
  auto known = [&](NodeId id, const std::string& path) {
    if (id != kNoNode && !ids.count(id)) r.fail(path, "refers to unknown node " + std::to_string(id));
    return id;
  };
  if (const json* edges = r.optional(j, "edges")) {
    r.array(*edges, p + ".edges");
    for (std::size_t i = 0; i < edges->size(); ++i) {
      const std::string ep = p + ".edges[" + std::to_string(i) + "]";
      const json& e = (*edges)[i];
      Edge edge;
      edge.child_id = known(r.int_at(e, ep, "child"), ep + ".child");
      edge.parent_id = known(r.int_at(e, ep, "parent"), ep + ".parent");
      if (edge.child_id == edge.parent_id) r.fail(ep, "a node cannot be its own parent");
      if (const json* v = r.optional(e, "kind")) {
        auto k = parse_edge_kind(r.text(*v, ep + ".kind"));
        if (!k) r.fail(ep + ".kind", "unknown edge kind (expected part or remote)");
        edge.kind = *k;
      }
      if (const json* v = r.optional(e, "relation")) edge.relation = r.text(*v, ep + ".relation");
      if (const json* v = r.optional(e, "posterior")) edge.posterior = r.number(*v, ep + ".posterior");
      if (edge.posterior < 0.0 || edge.posterior > 1.0) r.fail(ep + ".posterior", "must lie in [0, 1]");
      if (const json* v = r.optional(e, "log_odds")) edge.log_odds = r.number(*v, ep + ".log_odds");
      if (const json* v = r.optional(e, "decision")) edge.decision = r.number(*v, ep + ".decision");
      if (const json* v = r.optional(e, "status")) {
        auto s = parse_edge_status(r.text(*v, ep + ".status"));
        if (!s) r.fail(ep + ".status", "unknown edge status (expected confirmed or provisional)");
        edge.status = *s;
      }
      g.edges.push_back(edge);
    }
  }
  if (const json* cands = r.optional(j, "candidates")) {
    r.array(*cands, p + ".candidates");
    for (std::size_t i = 0; i < cands->size(); ++i) {
      const std::string cp = p + ".candidates[" + std::to_string(i) + "]";
      const json& c = (*cands)[i];
      Candidate cand;
      cand.child_id = known(r.int_at(c, cp, "child"), cp + ".child");
      cand.parent_id = known(r.parent_at(c, cp, "parent"), cp + ".parent");
      cand.probability = r.num_at(c, cp, "probability");
      if (const json* v = r.optional(c, "log_odds")) cand.log_odds = r.number(*v, cp + ".log_odds");
      if (const json* v = r.optional(c, "observations")) cand.observations = r.integer(*v, cp + ".observations");
      if (const json* v = r.optional(c, "decision")) cand.decision = r.number(*v, cp + ".decision");
      g.candidates.push_back(cand);
    }
  }
  if (const json* hist = r.optional(j, "candidate_history")) {
    r.array(*hist, p + ".candidate_history");
    for (std::size_t i = 0; i < hist->size(); ++i) {
      const std::string hp = p + ".candidate_history[" + std::to_string(i) + "]";
      const json& h = (*hist)[i];
      CandidateSnapshot s;
      s.child_id = known(r.int_at(h, hp, "child"), hp + ".child");
      s.frame = r.int_at(h, hp, "frame");
      s.parent_id = known(r.parent_at(h, hp, "parent"), hp + ".parent");
      s.probability = r.num_at(h, hp, "probability");
      if (const json* v = r.optional(h, "log_odds")) s.log_odds = r.number(*v, hp + ".log_odds");
      g.candidate_history.push_back(s);
    }
  }
  if (const json* obs = r.optional(j, "observations")) {
    r.array(*obs, p + ".observations");
    for (std::size_t i = 0; i < obs->size(); ++i) {
      const std::string op = p + ".observations[" + std::to_string(i) + "]";
      const json& o = (*obs)[i];
      Observation ob;
      ob.node_id = known(r.int_at(o, op, "node"), op + ".node");
      ob.frame = r.int_at(o, op, "frame");
      const json& b = r.member(o, op, "box2d");
      if (!b.is_array() || b.size() != 4) r.fail(op + ".box2d", "expected 4 numbers (x0 y0 x1 y1)");
      for (std::size_t k = 0; k < 4; ++k) ob.box2d[static_cast<Eigen::Index>(k)] = r.number(b[k], op + ".box2d");
      ob.score = r.num_at(o, op, "score");
      if (r.optional(o, "camera_position")) ob.camera_position = r.vec_at(o, op, "camera_position");
      if (r.optional(o, "view_direction")) ob.view_direction = r.vec_at(o, op, "view_direction");
      g.observations.push_back(ob);
    }
  }
  // Geometry written in the sequence's world frame comes back to the scene frame.
  if (world_frame) rotate_scene_graph(g, world_to_scene);
  g.scene.world_to_scene = world_to_scene;
  return g;
}

}  // namespace

std::string write_graph_json(const std::vector<SceneGraph>& graphs, bool with_geometry, GeometryFrame frame) {
  json doc = {{"format", kGraphFormatName}, {"version", kGraphFormatVersion}};
  json scenes = json::array();
  for (const SceneGraph& g : graphs) {
    if (frame == GeometryFrame::Scene) {
      scenes.push_back(scene_json(g, with_geometry, frame, g.scene.world_to_scene));
      continue;
    }
    SceneGraph world = g;
    scene_to_world(world);
    scenes.push_back(scene_json(world, with_geometry, frame, g.scene.world_to_scene));
  }
  doc["scenes"] = scenes;
  return doc.dump(1) + "\n";
}

std::vector<SceneGraph> read_graph_json(const std::string& text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw FormatError(source + ": not valid JSON: " + e.what());
  }
  const Reader r(source);
  if (!doc.is_object()) r.fail("(top level)", "expected an object");
  const std::string format = r.text_at(doc, "(top level)", "format");
  if (format != kGraphFormatName)
    r.fail("format", "is '" + format + "', expected '" + kGraphFormatName + "'");
  const std::int64_t version = r.int_at(doc, "(top level)", "version");
  if (version > kGraphFormatVersion || version < 1)
    r.fail("version", std::to_string(version) + " is not supported (this fsg reads version " +
                          std::to_string(kGraphFormatVersion) + ")");
  std::vector<SceneGraph> out;
  const json& scenes = r.array(r.member(doc, "(top level)", "scenes"), "scenes");
  for (std::size_t i = 0; i < scenes.size(); ++i) out.push_back(read_scene(r, scenes[i], "scenes[" + std::to_string(i) + "]"));
  return out;
}

std::vector<SceneGraph> read_graph_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError("cannot read '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return read_graph_json(ss.str(), path);
}

}  // namespace fsg
