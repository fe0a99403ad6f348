#include "storage/interchange/exporters.h"

#include "engine/role_colours.h"

#include <map>
#include <sstream>

namespace fsg {

std::string export_ply(const SceneGraph& g) {
  std::map<NodeId, const PointCloud*> clouds;
  for (const auto& [id, cloud] : g.geometry) clouds[id] = &cloud;
  std::ostringstream body;
  body.precision(9);
  std::size_t count = 0;
  for (const Node& n : g.nodes) {
    const RoleColour c = role_colour(n.role);
    auto emit = [&](double x, double y, double z) {
      body << x << ' ' << y << ' ' << z << ' ' << int(c.r) << ' ' << int(c.g) << ' ' << int(c.b) << ' ' << n.id
           << '\n';
      ++count;
    };
    auto it = clouds.find(n.id);
    if (it != clouds.end() && !it->second->xyz.empty()) {
      for (const auto& p : it->second->xyz) emit(p.x(), p.y(), p.z());
    } else if (n.oriented_box) {  // the exact box (e.g. a scene box exported in the world frame)
      const OrientedBox& b = *n.oriented_box;
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d s(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
        const Eigen::Vector3d p = b.center + b.rotation * s.cwiseProduct(b.half_extents);
        emit(p.x(), p.y(), p.z());
      }
    } else {
      for (int corner = 0; corner < 8; ++corner)
        emit(corner & 1 ? n.box.max.x() : n.box.min.x(), corner & 2 ? n.box.max.y() : n.box.min.y(),
             corner & 4 ? n.box.max.z() : n.box.min.z());
    }
  }
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\ncomment fsg scene " << g.scene.name << " (objects blue, carriers orange, units green)\n"
      << "element vertex " << count << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty int node\nend_header\n"
      << body.str();
  return out.str();
}

}  // namespace fsg
