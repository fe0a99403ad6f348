// Checks of a camera that every reader (fsg-sequence, 7-Scenes, Python
// IngestSession) applies, so that `fsg validate` and ingest refuse the same
// things: a camera-to-world matrix is a rigid transform of a plausible size,
// the intrinsics and the depth scale lie in ranges that keep lifted points finite.
#pragma once

#include "engine/frame.h"

#include <Eigen/Core>

#include <optional>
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

// Focal lengths in pixels: under a pixel (or absurdly long) sends lifted points to infinity.
constexpr double kMinFocalLength = 1.0, kMaxFocalLength = 1e7;
// Raw depth units per metre: 1e-2 (a unit of 100 m) to 1e6 (a micrometre).
// 1e-300 made every depth reading infinite.
constexpr double kMinDepthScale = 1e-2, kMaxDepthScale = 1e6;

// The first out-of-range value of `k` (width and height already checked):
// fx, fy in [1, 1e7] pixels; the principal point inside the image
// (0 <= cx <= width, 0 <= cy <= height: cx 1e9 on a 640-pixel image put every
// point far outside the view).
struct IntrinsicsProblem {
  std::string key;   // "fx", "fy", "cx" or "cy"
  std::string what;  // "1e+09 is outside [0, 640] pixels (the principal point must lie in the image)"
};
std::optional<IntrinsicsProblem> intrinsics_problem(const CameraIntrinsics& k);

// Empty when depth_scale lies in [kMinDepthScale, kMaxDepthScale], else why not.
std::string depth_scale_problem(double depth_scale);

}  // namespace fsg
