#include "storage/interchange/graph_json.h"

#include "engine/pose_check.h"
#include "io/file.h"
#include "io/json_reader.h"
#include "storage/scene_frame.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <tuple>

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
  std::map<NodeId, const LabelVotes*> votes;
  for (const auto& [id, v] : g.label_votes) votes[id] = &v;
  json nodes = json::array();
  for (const Node& n : g.nodes) {
    json jn = node_json(n);
    if (auto v = votes.find(n.id); v != votes.end() && !v->second->empty()) {
      json jv = json::object();
      for (const auto& [label, weight] : *v->second) jv[label] = weight;
      jn["label_votes"] = std::move(jv);
    }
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

// ---- reading: every value through the io layer, so errors name file and JSON path ----

using io::Value;

// An integer count: [0, 2^62] (a negative point_count means nothing).
std::int64_t count_of(const Value& v) { return v.integer(0, std::int64_t(1) << 62); }
FrameIndex frame_of(const Value& v) { return v.integer(kNoFrame, std::int64_t(1) << 62); }

double in_unit_interval(const Value& v) {
  const double d = v.number();
  if (d < 0.0 || d > 1.0) v.fail(io::format_number(d) + " is outside [0, 1]");
  return d;
}

// A w x y z rotation, kept as written (exact round trip): [0, 0, 0, 0] or a
// scaled quaternion is not a rotation.
Eigen::Quaterniond unit_quaternion(const Value& q) {
  q.array(4);
  const Eigen::Quaterniond r(q[0].number(), q[1].number(), q[2].number(), q[3].number());
  if (std::abs(r.norm() - 1.0) > 1e-6) q.fail("is not a unit quaternion (norm " + io::format_number(r.norm()) + ")");
  return r;
}

bool finite_volume(const Eigen::Vector3d& size) { return size.allFinite() && std::isfinite(size.prod()); }

Node read_node(const Value& j) {
  Node n;
  n.id = j.at("id").integer(1, std::numeric_limits<std::int64_t>::max());
  if (auto v = j.get("external_id")) n.external_id = v->text();
  const Value role = j.at("role");
  auto parsed = parse_role(role.text());
  if (!parsed) role.fail("unknown role '" + role.text() + "' (expected object, carrier or unit)");
  n.role = *parsed;
  n.label = j.at("label").nonempty_text();  // as the detections reader: a node is found by its label
  if (auto v = j.get("score")) n.score = in_unit_interval(*v);
  n.box.min = j.at("box_min").vec3();
  n.box.max = j.at("box_max").vec3();
  if (n.box.is_empty()) j.fail("box_min exceeds box_max");
  // +-1e308 corners are finite, but the box's size and volume are not: every
  // overlap and containment test would compute with infinities.
  if (!finite_volume(n.box.max - n.box.min))
    j.at("box_max").fail("the box from box_min to box_max has an infinite size or volume");
  n.centroid = j.get("centroid") ? j.at("centroid").vec3() : n.box.center();
  if (auto v = j.get("oriented_box")) {
    OrientedBox b;
    b.center = v->at("center").vec3();
    const Value he = v->at("half_extents");
    b.half_extents = he.vec3();
    if ((b.half_extents.array() < 0).any()) he.fail("half extents must not be negative");
    if (!finite_volume(2.0 * b.half_extents)) he.fail("the box has an infinite size or volume");
    b.rotation = unit_quaternion(v->at("rotation_wxyz"));
    n.oriented_box = b;
  }
  if (auto v = j.get("point_count")) n.point_count = count_of(*v);
  if (auto v = j.get("observation_count")) n.observation_count = count_of(*v);
  if (auto v = j.get("first_frame")) n.first_frame = frame_of(*v);
  if (auto v = j.get("last_frame")) n.last_frame = frame_of(*v);
  if (auto v = j.get("status")) {
    auto s = parse_node_status(v->text());
    if (!s) v->fail("unknown node status (expected active or retired)");
    n.status = *s;
  }
  if (auto v = j.get("existence")) n.existence = in_unit_interval(*v);
  if (auto v = j.get("tentative")) n.tentative = v->boolean();
  return n;
}

// Points are stored as 32-bit floats: a coordinate beyond float32 would be
// stored as inf and exported as null, breaking the export -> import round trip.
float float32_of(const Value& v) {
  const double d = v.number();
  if (std::abs(d) > std::numeric_limits<float>::max())
    v.fail(io::format_number(d) + " is beyond the float32 range points are stored in (|x| <= 3.4e+38)");
  return static_cast<float>(d);
}

PointCloud read_points(const Value& j) {
  PointCloud c;
  const Value xyz = j.at("xyz");
  xyz.array();
  if (xyz.size() % 3 != 0) xyz.fail("length is not a multiple of 3");
  for (std::size_t i = 0; i < xyz.size(); i += 3)
    c.xyz.emplace_back(float32_of(xyz[i]), float32_of(xyz[i + 1]), float32_of(xyz[i + 2]));
  if (auto rgb = j.get("rgb")) {
    rgb->array();
    if (rgb->size() != 0 && rgb->size() != xyz.size()) rgb->fail("needs one colour per point");
    for (std::size_t i = 0; i < rgb->size(); i += 3) {
      std::array<std::uint8_t, 3> col{};
      for (std::size_t k = 0; k < 3; ++k) col[k] = static_cast<std::uint8_t>((*rgb)[i + k].integer(0, 255));
      c.rgb.push_back(col);
    }
  }
  return c;
}

// {"label": weight, ...}: each label non-empty, each weight finite and above 0.
LabelVotes read_label_votes(const Value& j) {
  LabelVotes votes;
  j.for_each_member([&](const std::string& label, const Value& v) {
    if (label.empty()) j.fail("a label vote has an empty label");
    const double weight = v.number();
    if (weight <= 0) v.fail("a label vote must be above 0 (got " + io::format_number(weight) + ")");
    votes[label] = weight;
  });
  return votes;
}

ReferenceView read_reference_view(const Value& v) {
  ReferenceView view;
  const Value kind = v.at("kind");
  const std::string k = kind.text();
  if (k == "camera_pose") {
    view.kind = ReferenceView::Kind::CameraPose;
    const Value m = v.at("camera_to_world");
    if (!m.is_array() || m.size() != 16) m.fail("expected 16 numbers (row-major 4x4)");
    for (int i = 0; i < 16; ++i) view.camera_to_world(i / 4, i % 4) = m[static_cast<std::size_t>(i)].number();
    if (const std::string why = pose_problem(view.camera_to_world); !why.empty()) m.fail(why);
  } else if (k == "direction") {
    const Value d = v.at("direction");
    view.direction = d.vec3();
    if (view.direction.norm() < 1e-9) d.fail("must not be the zero vector");
  } else {
    kind.fail("unknown kind '" + k + "' (expected camera_pose or direction)");
  }
  return view;
}

SceneGraph read_scene(const Value& j) {
  SceneGraph g;
  g.scene.name = j.at("name").nonempty_text();
  if (auto up = j.get("up")) {
    g.scene.up = up->vec3();
    if (g.scene.up.norm() < 1e-9) up->fail("must not be the zero vector");
  }
  if (auto v = j.get("source")) g.scene.source = v->text();
  if (auto v = j.get("config")) g.scene.config_json = v->text();
  if (auto v = j.get("reference_view")) g.scene.reference_view = read_reference_view(*v);
  Eigen::Quaterniond world_to_scene = Eigen::Quaterniond::Identity();
  if (auto q = j.get("world_to_scene_wxyz")) world_to_scene = unit_quaternion(*q);
  bool world_frame = false;
  if (auto f = j.get("frame")) {
    const std::string frame = f->text();
    if (frame != "scene" && frame != "world") f->fail("unknown frame '" + frame + "' (expected scene or world)");
    world_frame = frame == "world";
  }
  std::map<NodeId, std::size_t> ids;
  std::map<std::string, std::size_t> external_ids;
  const Value nodes = j.at("nodes");
  nodes.array();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Value nj = nodes[i];
    Node n = read_node(nj);
    if (!ids.emplace(n.id, i).second)
      nj.at("id").fail("duplicate node id " + std::to_string(n.id) + " (also nodes[" + std::to_string(ids[n.id]) + "])");
    if (!n.external_id.empty() && !external_ids.emplace(n.external_id, i).second)
      nj.at("external_id").fail("duplicate external id '" + n.external_id + "' (also nodes[" +
                                std::to_string(external_ids[n.external_id]) + "])");
    if (auto pts = nj.get("points")) g.geometry.emplace_back(n.id, read_points(*pts));
    if (auto v = nj.get("label_votes")) {
      LabelVotes votes = read_label_votes(*v);
      if (!votes.empty()) g.label_votes.emplace_back(n.id, std::move(votes));
    }
    g.nodes.push_back(std::move(n));
  }
  auto known = [&](const Value& v, bool nullable) -> NodeId {
    if (nullable && v.is_null()) return kNoNode;
    const NodeId id = v.integer();
    if (!ids.count(id)) v.fail("refers to unknown node " + std::to_string(id));
    return id;
  };
  if (auto edges = j.get("edges")) {
    edges->array();
    std::map<std::tuple<NodeId, NodeId, EdgeKind>, std::size_t> seen;
    for (std::size_t i = 0; i < edges->size(); ++i) {
      const Value e = (*edges)[i];
      Edge edge;
      edge.child_id = known(e.at("child"), false);
      edge.parent_id = known(e.at("parent"), false);
      if (edge.child_id == edge.parent_id) e.fail("a node cannot be its own parent");
      if (auto v = e.get("kind")) {
        auto k = parse_edge_kind(v->text());
        if (!k) v->fail("unknown edge kind (expected part or remote)");
        edge.kind = *k;
      }
      if (auto v = e.get("relation")) edge.relation = v->text();
      if (auto v = e.get("posterior")) edge.posterior = in_unit_interval(*v);
      if (auto v = e.get("log_odds")) edge.log_odds = v->number();
      if (auto v = e.get("decision")) edge.decision = v->number();
      if (auto v = e.get("status")) {
        auto s = parse_edge_status(v->text());
        if (!s) v->fail("unknown edge status (expected confirmed or provisional)");
        edge.status = *s;
      }
      if (!seen.emplace(std::tuple{edge.child_id, edge.parent_id, edge.kind}, i).second)
        e.fail(std::string("duplicate ") + to_string(edge.kind) + " edge " + std::to_string(edge.child_id) + " -> " +
               std::to_string(edge.parent_id) + " (also edges[" +
               std::to_string(seen[{edge.child_id, edge.parent_id, edge.kind}]) + "])");
      g.edges.push_back(edge);
    }
    if (auto cycle = find_parent_cycle(g.nodes, g.edges))
      (*edges)[cycle->closing_edge].fail("closes a cycle of parent edges (" + to_string(*cycle) + ")");
  }
  if (auto cands = j.get("candidates")) {
    cands->array();
    std::map<std::pair<NodeId, NodeId>, std::size_t> seen;
    for (std::size_t i = 0; i < cands->size(); ++i) {
      const Value c = (*cands)[i];
      Candidate cand;
      cand.child_id = known(c.at("child"), false);
      cand.parent_id = known(c.at("parent"), true);
      cand.probability = in_unit_interval(c.at("probability"));
      if (auto v = c.get("log_odds")) cand.log_odds = v->number();
      if (auto v = c.get("observations")) cand.observations = count_of(*v);
      if (auto v = c.get("decision")) cand.decision = v->number();
      if (!seen.emplace(std::pair{cand.child_id, cand.parent_id}, i).second)
        c.fail("duplicate candidate (child " + std::to_string(cand.child_id) + ", parent " +
               (cand.parent_id == kNoNode ? std::string("null") : std::to_string(cand.parent_id)) + "; also candidates[" +
               std::to_string(seen[{cand.child_id, cand.parent_id}]) + "])");
      g.candidates.push_back(cand);
    }
  }
  if (auto hist = j.get("candidate_history")) {
    hist->array();
    for (std::size_t i = 0; i < hist->size(); ++i) {
      const Value h = (*hist)[i];
      CandidateSnapshot s;
      s.child_id = known(h.at("child"), false);
      s.frame = frame_of(h.at("frame"));
      s.parent_id = known(h.at("parent"), true);
      s.probability = in_unit_interval(h.at("probability"));
      if (auto v = h.get("log_odds")) s.log_odds = v->number();
      g.candidate_history.push_back(s);
    }
  }
  if (auto obs = j.get("observations")) {
    obs->array();
    for (std::size_t i = 0; i < obs->size(); ++i) {
      const Value o = (*obs)[i];
      Observation ob;
      ob.node_id = known(o.at("node"), false);
      ob.frame = frame_of(o.at("frame"));
      const Value b = o.at("box2d");
      if (!b.is_array() || b.size() != 4) b.fail("expected 4 numbers (x0 y0 x1 y1)");
      for (std::size_t k = 0; k < 4; ++k) ob.box2d[static_cast<Eigen::Index>(k)] = b[k].number();
      ob.score = in_unit_interval(o.at("score"));
      if (auto v = o.get("camera_position")) ob.camera_position = v->vec3();
      if (auto v = o.get("view_direction")) ob.view_direction = v->vec3();
      g.observations.push_back(ob);
    }
  }
  // Geometry written in the sequence's world frame comes back to the scene frame.
  if (world_frame) rotate_scene_graph(g, world_to_scene);
  g.scene.world_to_scene = world_to_scene;
  return g;
}

std::vector<SceneGraph> read_graph_document(const std::string& text, const std::string& source) {
  const io::Document doc = io::Document::parse(text, source);
  const Value root = doc.root();
  root.object();
  const Value format = root.at("format");
  if (format.text() != kGraphFormatName)
    format.fail("is '" + format.text() + "', expected '" + kGraphFormatName + "'");
  const Value version = root.at("version");
  const std::int64_t v = version.integer();
  if (v > kGraphFormatVersion || v < 1)
    version.fail(std::to_string(v) + " is not supported (this fsg reads version " +
                 std::to_string(kGraphFormatVersion) + ")");
  std::vector<SceneGraph> out;
  std::map<std::string, std::size_t> names;
  const Value scenes = root.at("scenes");
  scenes.array();
  if (scenes.size() == 0) scenes.fail("is empty: the document holds no scene to import");
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    out.push_back(read_scene(scenes[i]));
    if (!names.emplace(out.back().scene.name, i).second)
      scenes[i].at("name").fail("duplicate scene name '" + out.back().scene.name + "' (also scenes[" +
                                std::to_string(names[out.back().scene.name]) + "])");
  }
  return out;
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
  try {
    return read_graph_document(text, source);
  } catch (const io::InputError& e) {
    throw FormatError(e.what());
  }
}

std::vector<SceneGraph> read_graph_json_file(const std::string& path) {
  std::string text;
  try {
    text = io::read_file(path);
  } catch (const io::InputError& e) {
    throw FormatError(e.what());
  }
  return read_graph_json(text, path);
}

}  // namespace fsg
