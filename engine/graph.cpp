#include "engine/graph.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <unordered_map>

namespace fsg {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

const char* to_string(Role r) {
  switch (r) {
    case Role::Object: return "object";
    case Role::Carrier: return "carrier";
    case Role::Unit: return "unit";
  }
  return "?";
}
const char* to_string(EdgeKind k) { return k == EdgeKind::Part ? "part" : "remote"; }
const char* to_string(EdgeStatus s) { return s == EdgeStatus::Confirmed ? "confirmed" : "provisional"; }
const char* to_string(NodeStatus s) { return s == NodeStatus::Active ? "active" : "retired"; }

std::optional<Role> parse_role(const std::string& text) {
  const std::string s = lower(text);
  if (s == "object" || s == "o") return Role::Object;
  if (s == "carrier" || s == "c") return Role::Carrier;
  if (s == "unit" || s == "u") return Role::Unit;
  return std::nullopt;
}
std::optional<EdgeKind> parse_edge_kind(const std::string& text) {
  const std::string s = lower(text);
  if (s == "part") return EdgeKind::Part;
  if (s == "remote") return EdgeKind::Remote;
  return std::nullopt;
}
std::optional<EdgeStatus> parse_edge_status(const std::string& text) {
  const std::string s = lower(text);
  if (s == "confirmed") return EdgeStatus::Confirmed;
  if (s == "provisional") return EdgeStatus::Provisional;
  return std::nullopt;
}
std::optional<NodeStatus> parse_node_status(const std::string& text) {
  const std::string s = lower(text);
  if (s == "active") return NodeStatus::Active;
  if (s == "retired") return NodeStatus::Retired;
  return std::nullopt;
}

std::string level_pair(Role parent, Role child) {
  auto letter = [](Role r) { return r == Role::Object ? 'O' : r == Role::Carrier ? 'C' : 'U'; };
  return std::string{letter(parent), '-', letter(child)};
}

double Box3::volume() const {
  const Eigen::Vector3d e = extent();
  return e.x() * e.y() * e.z();
}

void Box3::extend(const Eigen::Vector3d& p) {
  if (is_empty()) {
    min = max = p;
    return;
  }
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

void Box3::extend(const Box3& b) {
  if (b.is_empty()) return;
  extend(b.min);
  extend(b.max);
}

bool Box3::contains(const Eigen::Vector3d& p) const {
  return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
}

bool boxes_overlap(const Box3& a, const Box3& b) {
  if (a.is_empty() || b.is_empty()) return false;
  return (a.min.array() <= b.max.array()).all() && (b.min.array() <= a.max.array()).all();
}

Box3 intersection(const Box3& a, const Box3& b) { return {a.min.cwiseMax(b.min), a.max.cwiseMin(b.max)}; }

double iou(const Box3& a, const Box3& b) {
  const Box3 i = intersection(a, b);
  if (i.is_empty()) return 0.0;
  const double vi = i.volume();
  const double vu = a.volume() + b.volume() - vi;
  return vu > 0.0 ? vi / vu : 0.0;
}

double box_gap(const Box3& a, const Box3& b) {
  const Eigen::Vector3d gap =
      (a.min - b.max).cwiseMax(b.min - a.max).cwiseMax(Eigen::Vector3d::Zero());
  return gap.norm();
}

Eigen::Vector3d ReferenceView::view_direction() const {
  if (kind == Kind::Direction) return direction.normalized();
  // OpenCV camera axes: the camera looks along its +z.
  return camera_to_world.block<3, 1>(0, 2).normalized();
}

const Node* SceneGraph::find_node(NodeId id) const {
  for (const Node& n : nodes)
    if (n.id == id) return &n;
  return nullptr;
}

// Iterative depth-first search along parent edges: a chain of 10^6 nodes must
// not overflow the stack.
std::optional<ParentCycle> find_parent_cycle(const std::vector<Node>& nodes, const std::vector<Edge>& edges) {
  std::unordered_map<NodeId, std::vector<std::size_t>> up;  // child -> indexes of its edges
  for (std::size_t i = 0; i < edges.size(); ++i) up[edges[i].child_id].push_back(i);
  std::unordered_map<NodeId, int> state;  // absent: unvisited, 1: on the current path, 2: done
  struct Frame {
    NodeId node;
    std::size_t next;  // next edge of up[node] to follow
    std::size_t via;   // the edge that led here (unused for the root)
  };
  static const std::vector<std::size_t> none;
  for (const Node& root : nodes) {
    if (state.count(root.id)) continue;
    std::vector<Frame> stack{{root.id, 0, 0}};
    state[root.id] = 1;
    while (!stack.empty()) {
      Frame& f = stack.back();
      const auto it = up.find(f.node);
      const std::vector<std::size_t>& out = it == up.end() ? none : it->second;
      if (f.next == out.size()) {
        state[f.node] = 2;
        stack.pop_back();
        continue;
      }
      const std::size_t e = out[f.next++];
      const NodeId p = edges[e].parent_id;
      const auto st = state.find(p);
      if (st == state.end()) {
        state[p] = 1;
        stack.push_back({p, 0, e});
      } else if (st->second == 1) {
        // The cycle: p ... f.node along the stack, closed by e. Blame its edge
        // that comes last in the input (usually the one added by mistake).
        auto k = stack.begin();
        while (k->node != p) ++k;
        std::vector<std::size_t> cycle_edges;
        for (auto j = k + 1; j != stack.end(); ++j) cycle_edges.push_back(j->via);
        cycle_edges.push_back(e);
        const std::size_t blamed = *std::max_element(cycle_edges.begin(), cycle_edges.end());
        ParentCycle c;
        c.closing_edge = blamed;
        // Nodes from the blamed edge's child around to it again.
        std::vector<NodeId> ring;
        for (auto j = k; j != stack.end(); ++j) ring.push_back(j->node);
        const auto start = std::find(ring.begin(), ring.end(), edges[blamed].child_id) - ring.begin();
        for (std::size_t i = 0; i <= ring.size(); ++i)
          c.nodes.push_back(ring[(static_cast<std::size_t>(start) + i) % ring.size()]);
        return c;
      }
    }
  }
  return std::nullopt;
}

std::string to_string(const ParentCycle& c) {
  std::string s;
  for (NodeId n : c.nodes) s += (s.empty() ? "" : " -> ") + std::to_string(n);
  return s;
}

}  // namespace fsg
