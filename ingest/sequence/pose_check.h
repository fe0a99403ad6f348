// Checks that a camera-to-world matrix is a rigid transform.
#pragma once

#include <Eigen/Core>

#include <string>

namespace fsg {

// Tolerance on |R^T R - I| (max entry), |det R - 1| and the bottom row: loose
// enough for poses printed with 7 digits, tight enough to catch scale or shear.
constexpr double kPoseTolerance = 1e-3;

// Empty when rigid, else the reason ("has a non-finite entry", "is not rigid: ...").
std::string pose_problem(const Eigen::Matrix4d& m);

}  // namespace fsg
