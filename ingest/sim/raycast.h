// Ray casting of a SimScene: a bounding-volume hierarchy over the primitives'
// boxes, exact ray-box and ray-cylinder hits, Lambert shading with texture noise.
#pragma once

#include "ingest/sim/sim_scene.h"

#include <cstdint>
#include <vector>

namespace fsg::sim {

struct Hit {
  double t{0};               // along the unnormalised camera ray: the z-depth
  int primitive{-1};
  Eigen::Vector3d normal{Eigen::Vector3d::Zero()};
};

class Bvh {
 public:
  explicit Bvh(const std::vector<Primitive>& primitives);
  // Nearest hit with t in (t_min, t_max); false when nothing is hit.
  bool intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_min, double t_max, Hit& hit) const;

 private:
  struct NodeBox {
    Eigen::Vector3d lo, hi;
    int left{-1}, right{-1};  // children; leaves have left = -1
    int first{0}, count{0};   // leaf range in order_
  };
  int build(int first, int count);
  const std::vector<Primitive>& prims_;
  std::vector<int> order_;
  std::vector<NodeBox> nodes_;
};

// Ray-primitive hit (exposed for tests).
bool intersect_primitive(const Primitive& p, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_min,
                         double t_max, Hit& hit);
// Distance from a point to the primitive's surface (for tests).
double distance_to_surface(const Primitive& p, const Eigen::Vector3d& x);

struct RenderBuffers {
  RgbImage rgb;
  DepthImage depth;               // exact z-depth in metres, 0 = nothing hit
  Image<std::int32_t> instance;   // SimScene instance index, -1 background or nothing
  Image<std::int32_t> primitive;  // primitive index, -1 nothing
  Image<float> incidence;         // |cos| between ray and surface normal
};

// Renders one view. `noise_seed` drives the sensor noise of the colour image;
// `threads` > 1 splits rows (output does not depend on it).
RenderBuffers render(const SimScene& scene, const Bvh& bvh, const CameraIntrinsics& k,
                     const Eigen::Matrix4d& camera_to_world, std::uint64_t noise_seed, int threads = 1);

}  // namespace fsg::sim
