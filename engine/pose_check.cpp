#include "engine/pose_check.h"

#include "io/json_reader.h"

#include <Eigen/Dense>

#include <cmath>
#include <sstream>
#include <tuple>
#include <utility>

namespace fsg {

std::string pose_problem(const Eigen::Matrix4d& m) {
  if (!m.allFinite()) return "has a non-finite entry";
  std::ostringstream why;
  const Eigen::RowVector4d bottom = m.row(3);
  if ((bottom - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > kPoseTolerance) {
    why << "bottom row is not 0 0 0 1";
    return why.str();
  }
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const double ortho = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (ortho > kPoseTolerance) {
    why << "is not rigid: rotation part is not orthonormal (max |R^T R - I| = " << ortho << ")";
    return why.str();
  }
  const double det = r.determinant();
  if (std::abs(det - 1.0) > kPoseTolerance) {
    why << "is not rigid: rotation has determinant " << det;
    return why.str();
  }
  const double t = m.topRightCorner<3, 1>().cwiseAbs().maxCoeff();
  if (t > kMaxPoseTranslation) {
    why << "translation " << t << " m is beyond the " << kMaxPoseTranslation << " m this reader accepts";
    return why.str();
  }
  return {};
}

namespace {

std::string range_text(double lo, double hi) {
  return "[" + io::format_number(lo) + ", " + io::format_number(hi) + "]";
}

}  // namespace

std::optional<IntrinsicsProblem> intrinsics_problem(const CameraIntrinsics& k) {
  for (const auto& [key, v] : {std::pair<const char*, double>{"fx", k.fx}, {"fy", k.fy}})
    if (!(v >= kMinFocalLength && v <= kMaxFocalLength))
      return IntrinsicsProblem{key, io::format_number(v) + " is outside " + range_text(kMinFocalLength, kMaxFocalLength) +
                                        " pixels"};
  for (const auto& [key, v, size] :
       {std::tuple<const char*, double, int>{"cx", k.cx, k.width}, {"cy", k.cy, k.height}})
    if (!(v >= 0 && v <= size))
      return IntrinsicsProblem{key, io::format_number(v) + " is outside [0, " + std::to_string(size) +
                                        "] pixels (the principal point must lie in the image)"};
  return std::nullopt;
}

std::string depth_scale_problem(double s) {
  if (s >= kMinDepthScale && s <= kMaxDepthScale) return {};
  return io::format_number(s) + " is outside " + range_text(kMinDepthScale, kMaxDepthScale) + " raw units per metre";
}

}  // namespace fsg
