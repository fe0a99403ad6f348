// Checks that a camera-to-world matrix is a rigid transform of a plausible size.
#pragma once

#include <Eigen/Core>

#include <string>

namespace fsg {

// Tolerance on |R^T R - I| (max entry), |det R - 1| and the bottom row: loose
// enough for poses printed with 7 digits, tight enough to catch scale or shear.
constexpr double kPoseTolerance = 1e-3;
// Largest translation component accepted (m): 10,000 km. Beyond it, sums of
// points overflow long before anything useful is computed (a translation of
// 1e308 made ingest fail on an infinite centroid).
constexpr double kMaxPoseTranslation = 1e7;

// Empty when rigid, else the reason ("has a non-finite entry", "is not rigid: ...").
std::string pose_problem(const Eigen::Matrix4d& m);

}  // namespace fsg
