// The store benchmark's workload, shared by bench_store.cpp (SQLite) and
// bench_store_backends.cpp (the same rows on a PostgreSQL server), so both
// insert and query exactly the same nodes.
#pragma once

#include "engine/graph.h"

#include <chrono>
#include <cstdint>
#include <random>
#include <vector>

namespace fsg::bench {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Nodes scattered through a 100 m x 100 m x 3 m "building", 5-60 cm in size,
// about what a large multi-room map holds.
inline Node random_node(std::mt19937_64& rng, SceneId scene, std::int64_t i) {
  std::uniform_real_distribution<double> xy(0.0, 100.0), z(0.0, 3.0), size(0.05, 0.6);
  Node n;
  n.scene_id = scene;
  n.label = i % 3 == 0 ? "cabinet" : i % 3 == 1 ? "drawer" : "handle";
  n.role = static_cast<Role>(i % 3);
  const Eigen::Vector3d lo(xy(rng), xy(rng), z(rng));
  n.box = {lo, lo + Eigen::Vector3d(size(rng), size(rng), size(rng))};
  n.centroid = n.box.center();
  return n;
}

inline PointCloud random_points(std::mt19937_64& rng, const Box3& b, int count) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PointCloud pc;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d p = b.min + (b.max - b.min).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    pc.xyz.push_back(p.cast<float>());
    pc.rgb.push_back({static_cast<std::uint8_t>(i), 128, 64});
  }
  return pc;
}

// Nodes first..end-1 into `nodes` and, with points > 0, a cloud for each into
// `clouds`: drawn node then its points, the order both benchmarks' rows share.
inline void random_batch(std::mt19937_64& rng, SceneId scene, std::int64_t first, std::int64_t end, int points,
                         std::vector<Node>& nodes, std::vector<PointCloud>& clouds) {
  for (std::int64_t i = first; i < end; ++i) {
    nodes.push_back(random_node(rng, scene, i));
    if (points > 0) clouds.push_back(random_points(rng, nodes.back().box, points));
  }
}

}  // namespace fsg::bench
