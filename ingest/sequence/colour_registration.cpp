#include "ingest/sequence/colour_registration.h"

#include <algorithm>
#include <cmath>

namespace fsg {

RgbImage register_kinect_colour(const RgbImage& colour, const DepthImage& depth, const CameraIntrinsics& k,
                                const KinectColourModel& model) {
  RgbImage out(depth.width, depth.height, Rgb{0, 0, 0});
  if (colour.empty()) return out;
  std::vector<float> valid;
  valid.reserve(depth.pixels.size());
  for (float d : depth.pixels)
    if (d > 0) valid.push_back(d);
  float fallback = 2.0f;  // metres; only when the frame has no depth at all
  if (!valid.empty()) {
    std::nth_element(valid.begin(), valid.begin() + static_cast<long>(valid.size() / 2), valid.end());
    fallback = valid[valid.size() / 2];
  }
  for (int y = 0; y < depth.height; ++y) {
    for (int x = 0; x < depth.width; ++x) {
      const double d = depth.at(x, y) > 0 ? depth.at(x, y) : fallback;
      const Eigen::Vector3d p((x - k.cx) / k.fx * d, (y - k.cy) / k.fy * d, d);
      const Eigen::Vector3d q = p - model.offset;
      if (q.z() <= 1e-6) continue;
      const int u = static_cast<int>(std::lround(model.f * q.x() / q.z() + model.cx));
      const int v = static_cast<int>(std::lround(model.f * q.y() / q.z() + model.cy));
      if (u < 0 || v < 0 || u >= colour.width || v >= colour.height) continue;
      out.at(x, y) = colour.at(u, v);
    }
  }
  return out;
}

}  // namespace fsg
