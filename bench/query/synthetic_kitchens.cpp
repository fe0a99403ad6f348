#include "bench/query/synthetic_kitchens.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace fsg::bench {

SceneGraph synthetic_kitchens(std::int64_t target_nodes, std::int64_t fixed_kettles) {
  SceneGraph g;
  g.scene.name = "synthetic";
  g.scene.reference_view = ReferenceView{};
  const std::int64_t cells = std::max<std::int64_t>(1, target_nodes / 11);
  const std::int64_t side = static_cast<std::int64_t>(std::ceil(std::sqrt(static_cast<double>(cells))));
  const std::int64_t kettle_every = fixed_kettles > 0 ? std::max<std::int64_t>(1, cells / fixed_kettles) : 200;
  const std::int64_t kettle_cells = fixed_kettles > 0 ? fixed_kettles : cells;
  NodeId id = 1;
  auto add = [&](const std::string& label, Role role, Eigen::Vector3d lo, Eigen::Vector3d hi) {
    Node n;
    n.id = id++;
    n.label = label;
    n.role = role;
    n.box = Box3::from_min_max(lo, hi);
    n.centroid = n.box.center();
    g.nodes.push_back(n);
    return n.id;
  };
  auto edge = [&](NodeId c, NodeId p) {
    Edge e;
    e.child_id = c, e.parent_id = p, e.posterior = 0.9;
    g.edges.push_back(e);
  };
  for (std::int64_t c = 0; c < cells; ++c) {
    const double x = 2.0 * static_cast<double>(c % side), y = 2.0 * static_cast<double>(c / side);
    const NodeId cab = add("cabinet", Role::Object, {x, y + 1.4, 0}, {x + 1.2, y + 2.0, 0.9});
    for (int r = 0; r < 4; ++r) {
      const double z0 = 0.05 + 0.21 * r;
      const NodeId d = add("drawer", Role::Carrier, {x + 0.02, y + 1.38, z0}, {x + 1.18, y + 1.42, z0 + 0.2});
      edge(d, cab);
      edge(add("handle", Role::Unit, {x + 0.5, y + 1.35, z0 + 0.09}, {x + 0.7, y + 1.38, z0 + 0.11}), d);
    }
    add("chair", Role::Object, {x + 0.2, y + 0.2, 0}, {x + 0.7, y + 0.7, 1.0});
    add("lamp", Role::Object, {x + 1.5, y + 0.2, 0}, {x + 1.8, y + 0.5, 1.6});
    if (c % kettle_every == 0 && c / kettle_every < kettle_cells) add("kettle", Role::Object, {x + 0.3, y + 0.9, 0}, {x + 0.5, y + 1.1, 0.25});
  }
  return g;
}

}  // namespace fsg::bench
