#include "storage/interchange/scenefun3d.h"

#include "storage/interchange/graph_json.h"

#include "io/json_reader.h"
#include "io/file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <tuple>

namespace fsg {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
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

namespace {

SceneGraph read_scenefun3d_document(const std::string& text, const std::string& source) {
  const io::Document doc = io::Document::parse(text, source);
  const io::Value root = doc.root();
  root.object();
  SceneGraph g;
  std::string scene_id;
  if (auto v = root.get("scene_id")) scene_id = v->text();
  if (scene_id.empty()) scene_id = std::filesystem::path(source).stem().string();
  g.scene.name = scene_id;
  g.scene.up = {0.0, 0.0, 1.0};
  g.scene.source = "scenefun3d:" + scene_id;
  // Plan view of the scan, as the dataset's annotators saw it: looking along +y, +z up.
  ReferenceView view;
  view.kind = ReferenceView::Kind::Direction;
  view.direction = {0.0, 1.0, 0.0};
  g.scene.reference_view = view;

  std::map<std::string, std::pair<NodeId, std::size_t>> by_uuid;  // node_id -> (node, index in node_list)
  const io::Value nodes = root.at("node_list");
  nodes.array();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const io::Value n = nodes[i];
    Node node;
    node.id = static_cast<NodeId>(i + 1);
    const io::Value uuid = n.at("node_id");
    node.external_id = uuid.nonempty_text();
    node.label = n.at("label").text();
    node.role = n.at("is_functional_part_like").boolean() ? Role::Unit : Role::Object;
    const io::Value geom = n.at("geometry");
    node.box.min = geom.at("bbox_min").vec3();
    node.box.max = geom.at("bbox_max").vec3();
    if (node.box.is_empty()) geom.fail("bbox_min exceeds bbox_max");
    node.centroid = geom.get("bbox_center") ? geom.at("bbox_center").vec3() : node.box.center();
    node.score = 1.0;
    if (!by_uuid.emplace(node.external_id, std::pair{node.id, i}).second)
      uuid.fail("duplicate id " + node.external_id + " (also node_list[" +
                std::to_string(by_uuid[node.external_id].second) + "])");
    g.nodes.push_back(node);
  }
  if (auto rels = root.get("functional_relations")) {
    rels->array();
    std::map<std::tuple<NodeId, NodeId, EdgeKind>, std::size_t> seen;
    for (std::size_t i = 0; i < rels->size(); ++i) {
      const io::Value r = (*rels)[i];
      const io::Value cj = r.at("first_node_id"), pj = r.at("second_node_id");
      const std::string child = cj.text(), parent = pj.text();
      auto c = by_uuid.find(child), p = by_uuid.find(parent);
      if (c == by_uuid.end()) cj.fail("unknown node " + child);
      if (p == by_uuid.end()) pj.fail("unknown node " + parent);
      if (c->second.first == p->second.first) r.fail("a node cannot be its own parent");
      Edge e;
      e.child_id = c->second.first;
      e.parent_id = p->second.first;
      if (auto rel = r.get("relation"); rel && rel->is_string()) e.relation = rel->text();
      e.kind = is_remote_relation(g.nodes[static_cast<std::size_t>(e.child_id - 1)].label, e.relation) ? EdgeKind::Remote
                                                                                                   : EdgeKind::Part;
      if (!seen.emplace(std::tuple{e.child_id, e.parent_id, e.kind}, i).second)
        r.fail("duplicate relation " + child + " -> " + parent + " (also functional_relations[" +
               std::to_string(seen[{e.child_id, e.parent_id, e.kind}]) + "])");
      e.posterior = 1.0;
      e.log_odds = 0.0;
      e.decision = 0.0;
      e.status = EdgeStatus::Confirmed;
      g.edges.push_back(e);
    }
  }
  if (auto cycle = find_parent_cycle(g.nodes, g.edges)) {
    std::string loop;
    for (NodeId n : cycle->nodes) loop += (loop.empty() ? "" : " -> ") + g.nodes[static_cast<std::size_t>(n - 1)].external_id;
    (*root.get("functional_relations"))[cycle->closing_edge].fail("closes a cycle of relations (" + loop + ")");
  }
  return g;
}

}  // namespace

SceneGraph read_scenefun3d_text(const std::string& text, const std::string& source) {
  try {
    return read_scenefun3d_document(text, source);
  } catch (const io::InputError& e) {
    throw FormatError(e.what());
  }
}

SceneGraph read_scenefun3d_file(const std::string& path) {
  std::string text;
  try {
    text = io::read_file(path);
  } catch (const io::InputError& e) {
    throw FormatError(e.what());
  }
  return read_scenefun3d_text(text, path);
}

}  // namespace fsg
