#include "ingest/sim/trajectory.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fsg::sim {

Eigen::Matrix4d look_at(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - position).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();  // looking straight up or down
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);  // points down for a level camera
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 0) = x;
  m.block<3, 1>(0, 1) = y;
  m.block<3, 1>(0, 2) = z;
  m.block<3, 1>(0, 3) = position;
  return m;
}

namespace {

Eigen::Vector3d catmull_rom(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                            const Eigen::Vector3d& p3, double t) {
  const double t2 = t * t, t3 = t2 * t;
  return 0.5 * ((2 * p1) + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t2 + (-p0 + 3 * p1 - 3 * p2 + p3) * t3);
}

}  // namespace

std::vector<Eigen::Matrix4d> trajectory(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& keys,
                                        int frames) {
  if (keys.size() < 2) throw std::invalid_argument("a trajectory needs at least 2 keyframes");
  std::vector<Eigen::Matrix4d> poses;
  const int n = static_cast<int>(keys.size());
  auto key = [&](int i, bool target) { return target ? keys[static_cast<std::size_t>(std::clamp(i, 0, n - 1))].second
                                                     : keys[static_cast<std::size_t>(std::clamp(i, 0, n - 1))].first; };
  for (int f = 0; f < frames; ++f) {
    const double u = frames == 1 ? 0.0 : static_cast<double>(f) * (n - 1) / (frames - 1);
    const int seg = std::min(static_cast<int>(std::floor(u)), n - 2);
    const double t = u - seg;
    const Eigen::Vector3d pos = catmull_rom(key(seg - 1, false), key(seg, false), key(seg + 1, false), key(seg + 2, false), t);
    const Eigen::Vector3d tgt = catmull_rom(key(seg - 1, true), key(seg, true), key(seg + 1, true), key(seg + 2, true), t);
    poses.push_back(look_at(pos, tgt));
  }
  return poses;
}

}  // namespace fsg::sim
