// Graphviz DOT of a scene graph, laid out to be read on a screen.
//
// Every object is a cluster holding the parts under it (each part goes to the
// cluster of its most probable part parent), drawn top-down: object, carriers,
// units. A scene has tens of objects, and side by side they make one very wide
// strip; so the clusters are packed into rows whose width is chosen from the
// estimated area for a picture about 1.6 times as wide as tall, and each row is
// pinned below the previous one by an invisible chain of rank anchors
// (newrank=true lets rank=same reach into clusters). Remote edges and second
// parents do not constrain the layout.
#include "storage/interchange/exporters.h"

#include "engine/role_colours.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace fsg {
namespace {

// Estimates in points for Helvetica 10 (what the DOT asks for).
constexpr double kCharWidth = 5.8;
constexpr double kMinNodeWidth = 54.0;  // Graphviz's default 0.75 in
constexpr double kNodeGap = 18.0;       // nodesep 0.25 in
constexpr double kLevelHeight = 100.0;  // a node, an edge label and the rank gaps
constexpr double kTargetAspect = 1.6;   // width : height of the whole picture

// DOT string literal: escape quotes and backslashes, keep it on one line.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n' || c == '\r') {
      out += ' ';
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string edge_label(const Edge& e) {
  std::ostringstream label;
  label.precision(2);
  label << e.relation << (e.relation.empty() ? "" : " ") << "p=" << std::fixed << e.posterior;
  return label.str();
}

double node_width(const Node& n) {
  const std::size_t chars = std::max(n.label.size(), std::string(to_string(n.role)).size() + 2 + std::to_string(n.id).size());
  return std::max(kMinNodeWidth, static_cast<double>(chars) * kCharWidth + 16.0) + kNodeGap;
}

// One cluster: a root (an object, or a part without a part parent) and the
// parts under it, by level.
struct Block {
  NodeId root{kNoNode};
  std::vector<std::vector<NodeId>> levels;
  double width{0};
  std::size_t size() const {
    std::size_t n = 0;
    for (const auto& l : levels) n += l.size();
    return n;
  }
};

class DotWriter {
 public:
  explicit DotWriter(const SceneGraph& g) : g_(g) {
    for (const Node& n : g.nodes) nodes_[n.id] = &n;
    // Each node's tree parent: its most probable part edge (ties: the lower parent id).
    for (const Edge& e : g.edges) {
      if (e.kind != EdgeKind::Part || !nodes_.count(e.parent_id) || !nodes_.count(e.child_id)) continue;
      auto it = tree_edge_.find(e.child_id);
      if (it == tree_edge_.end() || e.posterior > it->second->posterior ||
          (e.posterior == it->second->posterior && e.parent_id < it->second->parent_id))
        tree_edge_[e.child_id] = &e;
    }
    for (const auto& [child, e] : tree_edge_) children_[e->parent_id].push_back(child);
    for (auto& [parent, kids] : children_) std::sort(kids.begin(), kids.end());
  }

  std::string write() {
    make_blocks();
    std::ostringstream out;
    out << "digraph " << quoted(g_.scene.name) << " {\n"
        << "  rankdir=TB;\n  newrank=true;\n  compound=true;\n  nodesep=0.25;\n  ranksep=0.35;\n"
        << "  node [fontname=\"Helvetica\", fontsize=10];\n  edge [fontname=\"Helvetica\", fontsize=8];\n";
    const auto rows = pack_rows();
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (std::size_t b : rows[r]) write_block(out, blocks_[b]);
    write_rows(out, rows);
    for (const Edge& e : g_.edges) {
      if (!nodes_.count(e.parent_id) || !nodes_.count(e.child_id)) continue;
      const bool tree = tree_edge_.count(e.child_id) && tree_edge_.at(e.child_id) == &e;
      out << "  n" << e.parent_id << " -> n" << e.child_id << " [label=" << quoted(edge_label(e));
      if (e.kind == EdgeKind::Remote) out << ", style=dashed";
      if (e.status == EdgeStatus::Provisional) out << ", color=gray";
      if (!tree) out << ", constraint=false";
      out << "];\n";
    }
    out << "}\n";
    return out.str();
  }

 private:
  void make_blocks() {
    std::set<NodeId> placed;
    auto add_tree = [&](NodeId root) {
      Block b;
      b.root = root;
      std::vector<NodeId> level{root};
      while (!level.empty()) {
        std::vector<NodeId> next;
        double w = 0;
        for (NodeId id : level) {
          placed.insert(id);
          w += node_width(*nodes_.at(id));
          auto it = children_.find(id);
          if (it == children_.end()) continue;
          for (NodeId c : it->second)
            if (!placed.count(c)) next.push_back(c);
        }
        b.width = std::max(b.width, w + 16.0);
        b.levels.push_back(level);
        level = next;
      }
      blocks_.push_back(std::move(b));
    };
    // Roots first (objects, then parts nobody claims), then what a parent cycle left over.
    for (const Node& n : g_.nodes)
      if (!tree_edge_.count(n.id) && n.role == Role::Object) add_tree(n.id);
    for (const Node& n : g_.nodes)
      if (!tree_edge_.count(n.id) && n.role != Role::Object) add_tree(n.id);
    for (const Node& n : g_.nodes)
      if (!placed.count(n.id)) add_tree(n.id);
    // Big clusters first: rows fill better (first fit decreasing), and the eye starts there.
    std::stable_sort(blocks_.begin(), blocks_.end(), [](const Block& a, const Block& b) { return a.size() > b.size(); });
  }

  // Rows of block indices, each at most `limit` wide.
  std::vector<std::vector<std::size_t>> pack_rows() const {
    double area = 0, widest = 0;
    for (const Block& b : blocks_) {
      area += b.width * kLevelHeight * static_cast<double>(b.levels.size());
      widest = std::max(widest, b.width);
    }
    const double limit = std::max(widest, std::sqrt(area * kTargetAspect));
    std::vector<std::vector<std::size_t>> rows;
    std::vector<double> used;
    for (std::size_t i = 0; i < blocks_.size(); ++i) {
      std::size_t r = 0;
      while (r < rows.size() && used[r] + blocks_[i].width > limit) ++r;
      if (r == rows.size()) rows.emplace_back(), used.push_back(0);
      rows[r].push_back(i);
      used[r] += blocks_[i].width;
    }
    return rows;
  }

  void write_node(std::ostringstream& out, const Node& n) const {
    const char* shape = n.role == Role::Object ? "box" : n.role == Role::Carrier ? "box, style=rounded" : "ellipse";
    const std::string colour = role_colour_hex(n.role);  // the viewer's too (engine/role_colours.h)
    // Two lines: the label, then role and id (\n is DOT's line break, kept unescaped).
    const std::string first = quoted(n.label), second = quoted(std::string(to_string(n.role)) + " #" + std::to_string(n.id));
    out << "    n" << n.id << " [label=" << first.substr(0, first.size() - 1) << "\\n" << second.substr(1)
        << ", shape=" << shape << ", color=\"" << colour << "\"];\n";
  }

  void write_block(std::ostringstream& out, const Block& b) const {
    const Node& root = *nodes_.at(b.root);
    const bool object = root.role == Role::Object;
    // The object node names its cluster; parts without an object get a dashed, labelled one.
    out << "  subgraph cluster_" << b.root << " {\n    color=\"" << (object ? "#9DB3E8" : "#BBBBBB") << "\";\n"
        << (object ? "" : "    label=\"(no object)\";\n    fontname=\"Helvetica\";\n    fontsize=9;\n    style=dashed;\n");
    for (const auto& level : b.levels)
      for (NodeId id : level) write_node(out, *nodes_.at(id));
    out << "  }\n";
  }

  // Row k's roots share the rank of anchor k; anchor k+1 sits as many ranks
  // lower as row k is deep (its tree levels, each with an edge-label rank).
  void write_rows(std::ostringstream& out, const std::vector<std::vector<std::size_t>>& rows) const {
    if (rows.size() < 2) return;
    out << "  node [shape=point, style=invis, width=0, height=0, label=\"\"];\n";
    for (std::size_t r = 0; r < rows.size(); ++r) {
      out << "  row" << r << ";\n  { rank=same; row" << r << ";";
      for (std::size_t b : rows[r]) out << " n" << blocks_[b].root << ";";
      out << " }\n";
    }
    for (std::size_t r = 0; r + 1 < rows.size(); ++r) {
      std::size_t depth = 1;
      for (std::size_t b : rows[r]) depth = std::max(depth, blocks_[b].levels.size());
      out << "  row" << r << " -> row" << r + 1 << " [style=invis, minlen=" << depth << "];\n";
    }
  }

  const SceneGraph& g_;
  std::map<NodeId, const Node*> nodes_;
  std::map<NodeId, const Edge*> tree_edge_;
  std::map<NodeId, std::vector<NodeId>> children_;
  std::vector<Block> blocks_;
};

}  // namespace

std::string export_dot(const SceneGraph& g) { return DotWriter(g).write(); }

}  // namespace fsg
