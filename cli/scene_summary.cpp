#include "cli/scene_summary.h"
#include "storage/node_counts.h"

#include "query/edge_rule.h"

#include <cctype>
#include <map>
#include <set>
#include <sstream>

namespace fsg::cli {
namespace {

// A label as an FSGQL term: quoted when it is not one plain word.
std::string term(const std::string& label) {
  bool plain = !label.empty();
  for (unsigned char c : label) plain = plain && (std::isalnum(c) || c == '_');
  return plain ? label : "\"" + label + "\"";
}

struct Census {
  std::map<NodeId, const Node*> active;  // active and tentative: what a query may see
  std::size_t tentative{0}, retired{0};
  std::map<std::pair<int, std::string>, std::size_t> labels;  // (role, label) -> nodes
};

Census census(const SceneGraph& g) {
  Census c;
  for (const Node& n : g.nodes) {
    if (n.status == NodeStatus::Retired) {
      ++c.retired;
      continue;
    }
    c.active[n.id] = &n;
    if (n.tentative) ++c.tentative;
    ++c.labels[{static_cast<int>(n.role), n.label}];
  }
  return c;
}

}  // namespace

ql::TextTable label_table(const Store& store, const Scene& scene) {
  const Census c = census(store.read_scene_graph(scene.id, false));
  ql::TextTable t{{"label", "role", "nodes"}, {}};
  for (const auto& [key, count] : c.labels)
    t.rows.push_back({key.second, to_string(static_cast<Role>(key.first)), std::to_string(count)});
  return t;
}

std::string describe_scene(const Store& store, const Scene& scene) {
  const SceneGraph g = store.read_scene_graph(scene.id, false);
  const Census c = census(g);
  std::size_t by_role[3] = {0, 0, 0};
  for (const auto& [id, n] : c.active) ++by_role[static_cast<int>(n->role)];

  // Links between labels over the edges a query sees by default.
  std::map<std::tuple<std::string, std::string, int>, std::size_t> links;  // (child, parent, kind) -> edges
  std::size_t part = 0, remote = 0, below_rule = 0;
  for (const Edge& e : g.edges) {
    auto ch = c.active.find(e.child_id), pa = c.active.find(e.parent_id);
    if (ch == c.active.end() || pa == c.active.end()) continue;
    (e.kind == EdgeKind::Remote ? remote : part) += 1;
    if (!ql::edge_passes(e, ql::ast::EdgeFilter{})) {  // the query language's default edge rule
      ++below_rule;
      continue;
    }
    ++links[{ch->second->label, pa->second->label, static_cast<int>(e.kind)}];
  }

  std::ostringstream o;
  // Counts worded as `fsg stats` words them; roles, labels and links below are of the active and tentative nodes.
  const std::size_t active = c.active.size() - c.tentative;
  o << "scene '" << scene.name << "': " << c.active.size() + c.retired << " nodes ("
    << node_counts_text({static_cast<std::int64_t>(c.active.size() + c.retired), static_cast<std::int64_t>(active),
                         static_cast<std::int64_t>(c.tentative), static_cast<std::int64_t>(c.retired)})
    << "; " << by_role[0] << " objects, " << by_role[1] << " carriers, " << by_role[2] << " units), " << part + remote
    << " edges (" << part << " part, " << remote << " remote)";
  o << "\nlabels (nodes):\n";
  for (int role = 0; role < 3; ++role) {
    std::string line;
    for (const auto& [key, count] : c.labels)
      if (key.first == role) line += (line.empty() ? "" : ", ") + key.second + " " + std::to_string(count);
    const std::string name = to_string(static_cast<Role>(role));
    o << "  " << name << std::string(9 - name.size(), ' ') << (line.empty() ? "(none)" : line) << "\n";
  }
  o << "links (child <- parent, as queries; edges):\n";
  ql::TextTable t{{"link", "edges"}, {}};
  for (const auto& [key, count] : links) {
    const auto& [child, parent, kind] = key;
    t.rows.push_back({term(child) + (kind == static_cast<int>(EdgeKind::Remote) ? " <-[remote] " : " <- ") + term(parent),
                      std::to_string(count)});
  }
  if (t.rows.empty()) o << "  (none)\n";
  std::istringstream lines(ql::render_table(t, ql::OutputMode::Table, false));
  for (std::string line; std::getline(lines, line);) o << "  " << line << "\n";
  if (below_rule)
    o << "  (" << below_rule << " more edges are below the default edge rule: confirmed or p >= 0.5; see them with <-[any])\n";
  return o.str();
}

}  // namespace fsg::cli
