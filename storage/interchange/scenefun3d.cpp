#include "storage/interchange/scenefun3d.h"

#include "storage/interchange/graph_json.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fsg {
namespace {

using json = nlohmann::json;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

Eigen::Vector3d vec3(const json& v, const std::string& where) {
  if (!v.is_array() || v.size() != 3) throw FormatError(where + ": expected an array of 3 numbers");
  Eigen::Vector3d out;
  for (int k = 0; k < 3; ++k) {
    const json& x = v[static_cast<std::size_t>(k)];
    if (!x.is_number() || !std::isfinite(x.get<double>())) throw FormatError(where + ": expected finite numbers");
    out[k] = x.get<double>();
  }
  return out;
}

const json& field(const json& obj, const char* key, const std::string& where) {
  if (!obj.is_object()) throw FormatError(where + ": expected an object");
  auto it = obj.find(key);
  if (it == obj.end()) throw FormatError(where + ": missing \"" + key + "\"");
  return *it;
}

std::string text_field(const json& obj, const char* key, const std::string& where) {
  const json& v = field(obj, key, where);
  if (!v.is_string()) throw FormatError(where + "." + key + ": expected a string");
  return v.get<std::string>();
}

}  // namespace

bool is_remote_relation(const std::string& child_label, const std::string& relation) {
  const std::string rel = lower(relation);
  // Relations that act at a distance in the benchmark's vocabulary. "control
  // the water flow" (a faucet on its sink) is a part relation.
  if (rel == "control" || rel.rfind("control, turn on", 0) == 0 || rel.find("provide power") != std::string::npos)
    return true;
  // Devices that operate something they are not part of, whatever the text says.
  const std::string label = lower(child_label);
  for (const char* device : {"switch", "remote", "outlet", "power strip"})
    if (label.find(device) != std::string::npos) return true;
  return false;
}

SceneGraph read_scenefun3d_text(const std::string& text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw FormatError(source + ": not valid JSON: " + e.what());
  }
  SceneGraph g;
  std::string scene_id;
  if (doc.is_object() && doc.contains("scene_id") && doc["scene_id"].is_string()) scene_id = doc["scene_id"];
  if (scene_id.empty()) scene_id = std::filesystem::path(source).stem().string();
  g.scene.name = scene_id;
  g.scene.up = {0.0, 0.0, 1.0};
  g.scene.source = "scenefun3d:" + scene_id;
  // Plan view of the scan, as the dataset's annotators saw it: looking along +y, +z up.
  ReferenceView view;
  view.kind = ReferenceView::Kind::Direction;
  view.direction = {0.0, 1.0, 0.0};
  g.scene.reference_view = view;

  std::map<std::string, NodeId> by_uuid;
  const json& nodes = field(doc, "node_list", source);
  if (!nodes.is_array()) throw FormatError(source + ": node_list: expected an array");
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string where = source + ": node_list[" + std::to_string(i) + "]";
    const json& n = nodes[i];
    Node node;
    node.id = static_cast<NodeId>(i + 1);
    node.external_id = text_field(n, "node_id", where);
    node.label = text_field(n, "label", where);
    const json& part_like = field(n, "is_functional_part_like", where);
    if (!part_like.is_boolean()) throw FormatError(where + ".is_functional_part_like: expected true or false");
    node.role = part_like.get<bool>() ? Role::Unit : Role::Object;
    const json& geom = field(n, "geometry", where);
    node.box.min = vec3(field(geom, "bbox_min", where + ".geometry"), where + ".geometry.bbox_min");
    node.box.max = vec3(field(geom, "bbox_max", where + ".geometry"), where + ".geometry.bbox_max");
    if (node.box.is_empty()) throw FormatError(where + ".geometry: bbox_min exceeds bbox_max");
    node.centroid = geom.contains("bbox_center") ? vec3(geom["bbox_center"], where + ".geometry.bbox_center")
                                                 : node.box.center();
    node.score = 1.0;
    if (!by_uuid.emplace(node.external_id, node.id).second)
      throw FormatError(where + ".node_id: duplicate id " + node.external_id);
    g.nodes.push_back(node);
  }
  if (doc.contains("functional_relations")) {
    const json& rels = doc["functional_relations"];
    if (!rels.is_array()) throw FormatError(source + ": functional_relations: expected an array");
    for (std::size_t i = 0; i < rels.size(); ++i) {
      const std::string where = source + ": functional_relations[" + std::to_string(i) + "]";
      const std::string child = text_field(rels[i], "first_node_id", where);
      const std::string parent = text_field(rels[i], "second_node_id", where);
      auto c = by_uuid.find(child), p = by_uuid.find(parent);
      if (c == by_uuid.end()) throw FormatError(where + ".first_node_id: unknown node " + child);
      if (p == by_uuid.end()) throw FormatError(where + ".second_node_id: unknown node " + parent);
      if (c->second == p->second) throw FormatError(where + ": a node cannot be its own parent");
      Edge e;
      e.child_id = c->second;
      e.parent_id = p->second;
      e.relation = rels[i].contains("relation") && rels[i]["relation"].is_string() ? rels[i]["relation"].get<std::string>() : "";
      e.kind = is_remote_relation(g.nodes[static_cast<std::size_t>(e.child_id - 1)].label, e.relation) ? EdgeKind::Remote
                                                                                                   : EdgeKind::Part;
      e.posterior = 1.0;
      e.log_odds = 0.0;
      e.decision = 0.0;
      e.status = EdgeStatus::Confirmed;
      g.edges.push_back(e);
    }
  }
  return g;
}

SceneGraph read_scenefun3d_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError("cannot read '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return read_scenefun3d_text(ss.str(), path);
}

}  // namespace fsg
