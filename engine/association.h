// Stage 2: multi-cue node association (docs/method.md, "Stage 2").
//   S = w_iou IoU(b_n, Π_t(P_v)) + w_geo K(|x_n - μ_v|) + w_app cos(h_n, H_v) + w_sem J(c_n, c_v)
// gated by |x_n - μ_v| < τ_d = max(floor, min(τ_d_max, 0.5 d_v)), IoU > 0,
// S >= τ_ass, then a maximum-weight one-to-one matching on the gated pairs.
#pragma once

#include "engine/config.h"
#include "engine/frame.h"

#include <optional>
#include <vector>

namespace fsg {

struct ScoreTerms {
  double iou{0.0};    // 2D IoU of the detection box and the node's projected box
  double dist{0.0};   // m, |x_n - μ_v|
  double cos{0.0};    // histogram cosine
  double sem{0.0};    // label similarity J
};

double gaussian_kernel(double d, double sigma);
double association_score(const ScoreTerms& t, const AssociationConfig& c);
// τ_d for a node whose box diagonal is `diagonal`.
double distance_gate(double diagonal, const AssociationConfig& c);

enum class GateResult { Pass, TooFar, NoOverlap, LowScore };
GateResult gate(const ScoreTerms& t, double score, double node_diagonal, const AssociationConfig& c);

// IoU of two pixel boxes x0 y0 x1 y1 (0 when either is degenerate).
double box_iou(const Eigen::Vector4d& a, const Eigen::Vector4d& b);
double cosine(const std::vector<float>& a, const std::vector<float>& b);  // 0 when either is empty or zero

// Π_t(P_v): projected box of the points in a frame. Points behind the camera
// or outside the image are dropped, and so are points occluded in the frame's
// depth (depth valid and more than `tolerance` in front of the point); a pixel
// without valid depth cannot occlude. Box = low/high percentiles of u and v.
// Empty when fewer than projection_min_points survive. `visible_median`, when
// given, receives the per-axis median of the surviving points (world).
std::optional<Eigen::Vector4d> projected_box(const std::vector<Eigen::Vector3f>& points, const Frame& frame,
                                             const CameraIntrinsics& K, const AssociationConfig& c,
                                             Eigen::Vector3d* visible_median = nullptr);

// True when the box comes within `margin` pixels of the image border (a truncated view).
bool touches_border(const Eigen::Vector4d& box, const CameraIntrinsics& K, double margin);

struct WeightedPair {
  int row{0};
  int col{0};
  double weight{0.0};  // > 0
};
// Maximum-weight one-to-one matching (unmatched allowed) over the listed pairs
// (Hungarian algorithm on the compacted rows/columns). Returns match[row] = col or -1.
std::vector<int> max_weight_matching(int rows, int cols, const std::vector<WeightedPair>& pairs);

}  // namespace fsg
