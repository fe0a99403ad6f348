#include "engine/visibility.h"

#include "engine/lifting.h"

#include <algorithm>
#include <cmath>

namespace fsg {

namespace {

double percentile(std::vector<double>& x, double q) {
  const auto k = static_cast<std::size_t>(std::floor(q * double(x.size() - 1) + 0.5));
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(k), x.end());
  return x[k];
}

}  // namespace

bool box_may_be_in_view(const Box3& box, const Frame& frame, const CameraIntrinsics& K) {
  return box_may_be_in_view(box, Eigen::Matrix4d(frame.camera_to_world.inverse()), K);
}

bool box_may_be_in_view(const Box3& box, const Eigen::Matrix4d& w2c, const CameraIntrinsics& K) {
  if (box.is_empty()) return false;
  bool any_front = false, left = true, right = true, top = true, bottom = true;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d w((i & 1) ? box.max.x() : box.min.x(), (i & 2) ? box.max.y() : box.min.y(),
                            (i & 4) ? box.max.z() : box.min.z());
    const Eigen::Vector3d p = w2c.topLeftCorner<3, 3>() * w + w2c.topRightCorner<3, 1>();
    if (p.z() <= 1e-6) {  // behind: it can be on any side, so no side excludes the box
      left = right = top = bottom = false;
      continue;
    }
    any_front = true;
    const double u = K.fx * p.x() / p.z() + K.cx, v = K.fy * p.y() / p.z() + K.cy;
    left = left && u < 0;
    right = right && u >= K.width;
    top = top && v < 0;
    bottom = bottom && v >= K.height;
  }
  return any_front && !(left || right || top || bottom);
}

NodeView view_node(const std::vector<Eigen::Vector3f>& points, const Frame& frame, const CameraIntrinsics& K,
                   const AssociationConfig& c, double voxel) {
  return view_node(points, frame, Eigen::Matrix4d(frame.camera_to_world.inverse()), K, c, voxel);
}

NodeView view_node(const std::vector<Eigen::Vector3f>& points, const Frame& frame, const Eigen::Matrix4d& w2c,
                   const CameraIntrinsics& K, const AssociationConfig& c, double voxel) {
  NodeView out;
  if (points.empty()) return out;
  const Eigen::Matrix3d R = w2c.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = w2c.topRightCorner<3, 1>();
  const std::size_t step = std::max<std::size_t>(1, points.size() / std::max(1, c.projection_max_points));
  std::vector<double> us, vs, cu, cv, cz;
  const double pixel_area = K.fx * K.fy * voxel * voxel * double(step);
  std::vector<Eigen::Vector3f> seen;
  const bool have_depth = !frame.depth.empty();
  for (std::size_t i = 0; i < points.size(); i += step) {
    ++out.sampled;
    const Eigen::Vector3d p = R * points[i].cast<double>() + t;
    if (p.z() <= 1e-6) continue;
    const double u = K.fx * p.x() / p.z() + K.cx, v = K.fy * p.y() / p.z() + K.cy;
    if (!(u >= 0 && v >= 0 && u < K.width && v < K.height)) continue;
    ++out.in_image;
    bool confirmed = false;
    if (have_depth) {
      const int x = static_cast<int>(u), y = static_cast<int>(v);
      if (x < frame.depth.width && y < frame.depth.height) {
        const float d = frame.depth.at(x, y);
        const bool valid = std::isfinite(d) && d > 0;
        if (valid && d < p.z() - c.projection_depth_tolerance) continue;  // occluded
        confirmed = valid && std::abs(double(d) - p.z()) <= c.projection_depth_tolerance;
      }
    }
    ++out.unoccluded;
    us.push_back(u);
    vs.push_back(v);
    seen.push_back(points[i]);
    if (confirmed) {
      ++out.confirmed;
      cu.push_back(u);
      cv.push_back(v);
      cz.push_back(p.z());
      out.confirmed_area += pixel_area / (p.z() * p.z());
    }
  }
  if (out.confirmed > 0) {
    out.confirmed_depth = percentile(cz, 0.5);
    // The surface estimate overcounts a cloud thickened by depth noise, the
    // box overcounts thin slanted shapes: the smaller of the two.
    const double w = percentile(cu, c.projection_high_percentile) - percentile(cu, c.projection_low_percentile);
    const double h = percentile(cv, c.projection_high_percentile) - percentile(cv, c.projection_low_percentile);
    out.confirmed_area = std::min(out.confirmed_area, w * h);
  }
  if (static_cast<int>(us.size()) < c.projection_min_points) return out;
  out.visible_median = median_point(seen);
  out.box = Eigen::Vector4d(percentile(us, c.projection_low_percentile), percentile(vs, c.projection_low_percentile),
                            percentile(us, c.projection_high_percentile), percentile(vs, c.projection_high_percentile));
  return out;
}

}  // namespace fsg
