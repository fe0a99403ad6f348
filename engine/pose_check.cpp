#include "engine/pose_check.h"

#include <Eigen/Dense>

#include <cmath>
#include <sstream>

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

}  // namespace fsg
