#include "ingest/sim/scene_from_graph.h"

#include "ingest/sim/rng.h"
#include "ingest/sim/scene_parts.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <stdexcept>

namespace fsg::sim {
namespace {

// The detector's word for a ground-truth label: its first alternative, lower case
// ("chest of drawers / dresser" -> "chest of drawers").
std::string canonical_of(const std::string& label) {
  std::string c = label.substr(0, label.find(" / "));
  for (char& ch : c) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  while (!c.empty() && c.back() == ' ') c.pop_back();
  return c.empty() ? label : c;
}

// A unit whose centre lies inside its parent's box is moved out through the
// nearest face (not the bottom), so that 70% of its depth (at least 1 cm)
// stands in front of it: a knob annotated in the front panel is seen there.
Box3 push_out(Box3 unit, const Box3& parent) {
  const Eigen::Vector3d c = unit.center();
  if (!parent.contains(c)) return unit;
  int axis = 0;
  bool max_side = true;
  double best = 1e9;
  for (int a = 0; a < 3; ++a)
    for (bool hi : {false, true}) {
      if (a == 2 && !hi) continue;
      const double d = hi ? parent.max[a] - c[a] : c[a] - parent.min[a];
      if (d < best) best = d, axis = a, max_side = hi;
    }
  const double depth = std::max(0.01, unit.max[axis] - unit.min[axis]);
  if (max_side) {
    unit.min[axis] = parent.max[axis] - 0.3 * depth;
    unit.max[axis] = unit.min[axis] + depth;
  } else {
    unit.max[axis] = parent.min[axis] + 0.3 * depth;
    unit.min[axis] = unit.max[axis] - depth;
  }
  return unit;
}

}  // namespace

SimScene scene_from_graph(const SceneGraph& g, std::uint64_t seed) {
  if (g.nodes.empty()) throw std::invalid_argument("--from-graph: the graph '" + g.scene.name + "' has no nodes");
  SimScene s;
  s.kind = "graph";
  s.seed = seed;
  Rng rng(mix64(seed, 0x67726170ULL));
  Box3 all;
  for (const Node& n : g.nodes) all.extend(n.box);
  const double margin = 0.6;
  // The room starts at the origin, floor at the lowest box.
  const Eigen::Vector3d shift(margin - all.min.x(), margin - all.min.y(), -all.min.z());
  const Eigen::Vector3d room(all.max.x() - all.min.x() + 2 * margin, all.max.y() - all.min.y() + 2 * margin,
                             std::max(2.5, all.max.z() - all.min.z() + 0.2));
  SceneBuilder b(s);
  b.room(room, jitter(Rgb{215, 215, 220}, rng, 15), jitter(Rgb{150, 125, 95}, rng, 15));
  // One parent per node: its first part relation, else its first remote one.
  std::map<NodeId, const Edge*> parent;
  for (const Edge& e : g.edges)
    if (e.kind == EdgeKind::Part && !parent.count(e.child_id)) parent[e.child_id] = &e;
  for (const Edge& e : g.edges)
    if (!parent.count(e.child_id)) parent[e.child_id] = &e;
  std::map<NodeId, int> index;
  for (const Node& n : g.nodes) index[n.id] = static_cast<int>(index.size());
  // Instances in node order (parents may come later: set after).
  for (const Node& n : g.nodes) {
    const int i = b.instance(n.external_id.empty() ? "node-" + std::to_string(n.id) : n.external_id, canonical_of(n.label), n.role);
    s.instances[static_cast<std::size_t>(i)].truth_label = n.label;
  }
  for (const auto& [child, e] : parent) {
    SimInstance& in = s.instances[static_cast<std::size_t>(index[child])];
    in.parent = index[e->parent_id];
    in.kind = e->kind;
    in.relation = e->relation;
  }
  const Rgb furniture = jitter(Rgb{150, 110, 75}, rng, 25);
  for (const Node& n : g.nodes) {
    const int i = index[n.id];
    Box3 box = n.box;
    box.min += shift;
    box.max += shift;
    const SimInstance& in = s.instances[static_cast<std::size_t>(i)];
    if (in.role == Role::Unit && in.parent >= 0 && in.kind == EdgeKind::Part) {
      const Node& p = g.nodes[static_cast<std::size_t>(in.parent)];
      Box3 pb = p.box;
      pb.min += shift;
      pb.max += shift;
      box = push_out(box, pb);
    }
    const Rgb c = in.role == Role::Unit ? jitter(Rgb{60, 60, 65}, rng, 30) : jitter(furniture, rng, 40);
    b.box(i, box.min, box.max, c);
  }
  // Camera keyframes: up to 7 objects (largest first, then seeded), each seen
  // from 1.4-2.2 m towards the room centre at eye height, in order around the room.
  std::vector<int> objects;
  for (std::size_t i = 0; i < s.instances.size(); ++i)
    if (s.instances[i].role == Role::Object) objects.push_back(static_cast<int>(i));
  if (objects.empty())
    for (std::size_t i = 0; i < s.instances.size(); ++i) objects.push_back(static_cast<int>(i));
  for (std::size_t k = objects.size(); k > 1; --k)  // seeded shuffle
    std::swap(objects[k - 1], objects[static_cast<std::size_t>(rng.integer(0, static_cast<int>(k) - 1))]);
  objects.resize(std::min<std::size_t>(objects.size(), 7));
  const Eigen::Vector3d centre(0.5 * room.x(), 0.5 * room.y(), 0);
  std::vector<std::pair<double, std::pair<Eigen::Vector3d, Eigen::Vector3d>>> keys;
  for (int i : objects) {
    const Eigen::Vector3d t = s.subtree_box(i).center();
    Eigen::Vector3d away(centre.x() - t.x(), centre.y() - t.y(), 0);
    if (away.norm() < 1e-6) away = Eigen::Vector3d(1, 0, 0);
    away.normalize();
    const double turn = rng.uniform(-0.5, 0.5);  // radians off the line to the centre
    away = Eigen::Vector3d(std::cos(turn) * away.x() - std::sin(turn) * away.y(), std::sin(turn) * away.x() + std::cos(turn) * away.y(), 0);
    Eigen::Vector3d pos = t + rng.uniform(1.4, 2.2) * away;
    pos.x() = std::clamp(pos.x(), 0.3, room.x() - 0.3);
    pos.y() = std::clamp(pos.y(), 0.3, room.y() - 0.3);
    pos.z() = rng.uniform(1.3, 1.6);
    keys.push_back({std::atan2(t.y() - centre.y(), t.x() - centre.x()), {pos, t}});
  }
  std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& c) { return a.first < c.first; });
  for (const auto& k : keys) s.keyframes.push_back(k.second);
  if (s.keyframes.size() < 2) s.keyframes.push_back({s.keyframes[0].first + Eigen::Vector3d(0.3, 0.3, 0), s.keyframes[0].second});
  return s;
}

}  // namespace fsg::sim
