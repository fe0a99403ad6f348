#include "mcp/scene_vocabulary.h"

#include "query/edge_rule.h"
#include "storage/node_counts.h"

#include <cctype>
#include <map>
#include <tuple>

namespace fsg::mcp {

using nlohmann::json;

std::string label_term(const std::string& label) {
  bool plain = !label.empty() && !std::isdigit(static_cast<unsigned char>(label[0]));
  for (unsigned char c : label) plain = plain && (std::isalnum(c) || c == '_');
  return plain ? label : fsgql_string(label);
}

std::string fsgql_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

json scene_vocabulary(const Store& store, const Scene& scene) {
  const SceneGraph g = store.read_scene_graph(scene.id, false);
  const NodeCounts counts = node_counts(store, scene.id);

  std::map<NodeId, const Node*> active;  // what a query answers by default
  std::map<std::pair<int, std::string>, std::pair<std::size_t, std::size_t>> labels;  // (role, label) -> (active, tentative)
  std::size_t by_role[3] = {0, 0, 0};
  for (const Node& n : g.nodes) {
    if (n.status == NodeStatus::Retired) continue;
    auto& c = labels[{static_cast<int>(n.role), n.label}];
    if (n.tentative) {
      ++c.second;
      continue;
    }
    ++c.first;
    ++by_role[static_cast<int>(n.role)];
    active[n.id] = &n;
  }

  struct Link {
    std::size_t edges{0};
    std::map<std::string, std::size_t> relations;
  };
  std::map<std::tuple<int, std::string, std::string>, Link> links;  // (kind, child, parent)
  std::size_t below_rule = 0;
  for (const Edge& e : g.edges) {
    const auto ch = active.find(e.child_id), pa = active.find(e.parent_id);
    if (ch == active.end() || pa == active.end()) continue;
    if (!ql::edge_passes(e, ql::ast::EdgeFilter{})) {
      ++below_rule;
      continue;
    }
    Link& l = links[{static_cast<int>(e.kind), ch->second->label, pa->second->label}];
    ++l.edges;
    if (!e.relation.empty()) ++l.relations[e.relation];
  }

  json jl = json::array();
  for (const auto& [key, c] : labels) {
    json j = {{"label", key.second}, {"role", to_string(static_cast<Role>(key.first))}, {"nodes", c.first}};
    if (c.second) j["tentative"] = c.second;
    jl.push_back(std::move(j));
  }
  json jk = json::array();
  for (const auto& [key, l] : links) {
    const auto& [kind, child, parent] = key;
    const bool remote = kind == static_cast<int>(EdgeKind::Remote);
    json rel = json::array();
    for (const auto& [text, n] : l.relations) rel.push_back({{"text", text}, {"edges", n}});
    jk.push_back({{"query", label_term(child) + (remote ? " <-[remote] " : " <- ") + label_term(parent)},
                  {"child", child},
                  {"parent", parent},
                  {"kind", remote ? "remote" : "part"},
                  {"edges", l.edges},
                  {"relations", std::move(rel)}});
  }
  return {{"scene", scene.name},
          {"id", scene.id},
          {"source", scene.source},
          {"nodes",
           {{"active", counts.active}, {"tentative", counts.tentative}, {"retired", counts.retired},
            {"object", by_role[0]}, {"carrier", by_role[1]}, {"unit", by_role[2]}}},
          {"labels", std::move(jl)},
          {"links", std::move(jk)},
          {"edges_below_default_rule", below_rule}};
}

}  // namespace fsg::mcp
