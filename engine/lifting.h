// Lifting a detection mask to 3D points in world coordinates, robust to real
// depth (docs/method.md, "Lifting"):
//  - invalid depth (0, non-finite, outside [min_depth, max_depth]) is skipped;
//  - large masks are sampled on a regular pixel grid (at most max_samples);
//  - background bleeding: the valid depths are sorted and split into layers at
//    gaps larger than depth_gap; the layer holding the median depth of the
//    mask's central window is kept (the largest layer when the centre has no
//    valid depth);
//  - tiny far masks: every pixel is used (stride 1) and 3 points suffice.
// The colour histogram (HSV 12x12x12, L2-normalised) is taken over the same
// sampled mask pixels when the frame has colour of the depth image's size.
#pragma once

#include "engine/config.h"
#include "engine/frame.h"

#include <string>
#include <vector>

namespace fsg {

struct LiftedMask {
  bool ok{false};
  std::string reason;                  // why not ok
  std::vector<Eigen::Vector3f> points; // world
  std::vector<Rgb> colors;             // same length as points, or empty
  Eigen::Vector3d centroid{Eigen::Vector3d::Zero()};  // per-axis median
  Box3 box;
  std::vector<float> histogram;        // empty without colour
  int sampled_pixels{0};               // mask pixels looked at
  int valid_pixels{0};                 // of those, with valid depth
  int stride{1};
};

LiftedMask lift_mask(const Mask& mask, const Frame& frame, const CameraIntrinsics& K, const LiftingConfig& config);

// HSV histogram (OpenCV conventions: H in [0, 180), S and V in [0, 255]) of
// the given colours, bins^3 entries, L2-normalised (all zero when empty).
std::vector<float> hsv_histogram(const std::vector<Rgb>& colors, int bins);

// Per-axis median of the points (the lower median for even counts).
Eigen::Vector3d median_point(const std::vector<Eigen::Vector3f>& points);

}  // namespace fsg
