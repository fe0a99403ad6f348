#include "engine/association.h"
#include "engine/visibility.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fsg {
namespace {

TEST(Association, ScoreOfACraftedPair) {
  ScoreTerms t;
  t.iou = 0.5;
  t.dist = 0.04;  // K = exp(-0.04^2 / (2 0.08^2)) = exp(-0.125) = 0.8824969
  t.cos = 0.8;
  t.sem = 0.6;
  const AssociationConfig c;
  EXPECT_NEAR(gaussian_kernel(0.04, 0.08), 0.8824969026, 1e-9);
  // 0.5 * 0.5 + (0.5 / 3) (0.8824969 + 0.8 + 0.6) = 0.25 + 0.3804162
  EXPECT_NEAR(association_score(t, c), 0.6304161504, 1e-9);
}

TEST(Association, DistanceGateIsScaleAdaptiveWithAFloor) {
  const AssociationConfig c;
  EXPECT_DOUBLE_EQ(distance_gate(1.0, c), 0.15);   // min(0.15, 0.5)
  EXPECT_DOUBLE_EQ(distance_gate(0.2, c), 0.10);   // min(0.15, 0.1)
  EXPECT_DOUBLE_EQ(distance_gate(0.04, c), 0.03);  // 0.02 floored
}

TEST(Association, EachGate) {
  const AssociationConfig c;
  ScoreTerms t{0.4, 0.05, 0.5, 0.5};
  EXPECT_EQ(gate(t, 0.6, 0.2, c), GateResult::Pass);
  t.dist = 0.10;  // not < tau_d = 0.10
  EXPECT_EQ(gate(t, 0.6, 0.2, c), GateResult::TooFar);
  t.dist = 0.05;
  t.iou = 0.0;
  EXPECT_EQ(gate(t, 0.6, 0.2, c), GateResult::NoOverlap);
  t.iou = 0.4;
  EXPECT_EQ(gate(t, 0.449, 0.2, c), GateResult::LowScore);
  EXPECT_EQ(gate(t, 0.45, 0.2, c), GateResult::Pass);  // S >= tau_ass
}

TEST(Association, BoxIouAndCosine) {
  EXPECT_DOUBLE_EQ(box_iou({0, 0, 10, 10}, {5, 0, 15, 10}), 50.0 / 150.0);
  EXPECT_DOUBLE_EQ(box_iou({0, 0, 10, 10}, {10, 0, 15, 10}), 0.0);  // touching
  EXPECT_DOUBLE_EQ(box_iou({0, 0, 0, 10}, {0, 0, 10, 10}), 0.0);
  EXPECT_NEAR(cosine({1, 0}, {1, 1}), 1 / std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(cosine({}, {}), 0.0);
  EXPECT_DOUBLE_EQ(cosine({0, 0}, {1, 1}), 0.0);
}

TEST(Matching, OptimalWhereGreedyIsNot) {
  // Greedy takes (0,0) = 0.9 and leaves row 1 unmatched (total 0.9);
  // the optimum is (0,1) + (1,0) = 1.5.
  const auto m = max_weight_matching(2, 2, {{0, 0, 0.9}, {0, 1, 0.8}, {1, 0, 0.7}});
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], 1);
  EXPECT_EQ(m[1], 0);
}

TEST(Matching, UnmatchedRowsAndSparseColumns) {
  const auto m = max_weight_matching(3, 5, {{2, 4, 0.5}});
  EXPECT_EQ(m, (std::vector<int>{-1, -1, 4}));
  // Two rows want one column: the heavier wins, the other stays unmatched.
  const auto m2 = max_weight_matching(2, 1, {{0, 0, 0.5}, {1, 0, 0.6}});
  EXPECT_EQ(m2, (std::vector<int>{-1, 0}));
  EXPECT_EQ(max_weight_matching(2, 2, {}), (std::vector<int>{-1, -1}));
}

TEST(Matching, AgreesWithBruteForceOnA4x4) {
  // weights w[r][c] (0 = no pair)
  const double w[4][4] = {{0.5, 0.9, 0, 0.6}, {0.8, 0.85, 0.7, 0}, {0, 0.95, 0.5, 0}, {0.6, 0, 0.55, 0.45}};
  std::vector<WeightedPair> pairs;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      if (w[r][c] > 0) pairs.push_back({r, c, w[r][c]});
  const auto m = max_weight_matching(4, 4, pairs);
  double got = 0;
  for (int r = 0; r < 4; ++r)
    if (m[r] >= 0) got += w[r][m[r]];
  // brute force over all permutations (a zero entry = unmatched)
  int perm[4] = {0, 1, 2, 3};
  double best = 0;
  do {
    double s = 0;
    for (int r = 0; r < 4; ++r) s += w[r][perm[r]];
    best = std::max(best, s);
  } while (std::next_permutation(perm, perm + 4));
  EXPECT_NEAR(got, best, 1e-12);
  EXPECT_NEAR(best, 0.6 + 0.8 + 0.95 + 0.55, 1e-12);
}

TEST(Association, ProjectedBoxWithDepthTest) {
  CameraIntrinsics K;
  K.width = K.height = 100;
  K.fx = K.fy = 100;
  K.cx = K.cy = 50;
  Frame f;
  f.depth = DepthImage(100, 100, 0.0f);  // no depth: nothing occludes
  const std::vector<Eigen::Vector3f> pts = {{0, 0, 1}, {0.1f, 0, 1}, {0, 0.1f, 1}, {0.1f, 0.1f, 1}};
  AssociationConfig c;
  auto b = projected_box(pts, f, K, c);
  ASSERT_TRUE(b);
  EXPECT_NEAR((*b)[0], 50, 1e-4);
  EXPECT_NEAR((*b)[1], 50, 1e-4);
  EXPECT_NEAR((*b)[2], 60, 1e-4);
  EXPECT_NEAR((*b)[3], 60, 1e-4);
  Eigen::Vector3d vis;
  ASSERT_TRUE(projected_box(pts, f, K, c, &vis));
  EXPECT_NEAR(vis.x(), 0.0, 1e-6);  // lower median of {0, 0.1, 0, 0.1}
  EXPECT_NEAR(vis.z(), 1.0, 1e-6);
  EXPECT_TRUE(touches_border({0, 10, 20, 20}, K, 2.0));
  EXPECT_TRUE(touches_border({10, 10, 99, 20}, K, 2.0));
  EXPECT_FALSE(touches_border({3, 3, 97, 97}, K, 2.0));
  // Depth 0.95 at the points is within the 0.08 m tolerance: still visible.
  f.depth = DepthImage(100, 100, 0.95f);
  EXPECT_TRUE(projected_box(pts, f, K, c));
  // Something at 0.5 m in front of two of them: 2 points left, fewer than 3.
  f.depth.at(59, 50) = f.depth.at(60, 50) = f.depth.at(59, 59) = f.depth.at(60, 60) = 0.5f;
  EXPECT_FALSE(projected_box(pts, f, K, c));
  // Behind the camera: nothing.
  EXPECT_FALSE(projected_box({{0, 0, -1}, {0, 0, -1}, {0, 0, -1}}, Frame{}, K, c));
}

}  // namespace
}  // namespace fsg

namespace fsg {
namespace {

TEST(Visibility, NodeViewCountsConfirmedPointsAndTheirArea) {
  // 10 x 10 points, 1 cm apart, on a plane 1 m in front of a 100-pixel camera
  // (f = 100): each point stands for 1 cm^2 of surface = 1 pixel at 1 m.
  CameraIntrinsics K;
  K.width = K.height = 100;
  K.fx = K.fy = 100;
  K.cx = K.cy = 50;
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) pts.emplace_back(0.01f * i, 0.01f * j, 1.0f);
  Frame f;
  f.depth = DepthImage(100, 100, 1.0f);
  AssociationConfig c;
  NodeView v = view_node(pts, f, K, c, 0.01);
  EXPECT_EQ(v.sampled, 100);
  EXPECT_EQ(v.in_image, 100);
  EXPECT_EQ(v.unoccluded, 100);
  EXPECT_EQ(v.confirmed, 100);
  EXPECT_DOUBLE_EQ(v.visible_fraction(), 1.0);
  EXPECT_NEAR(v.confirmed_depth, 1.0, 1e-6);
  // The smaller of the surface estimate (100 x 1 px) and the percentile box (about 9 x 9 px).
  EXPECT_NEAR(v.confirmed_area, 81.0, 1e-3);
  // Without depth the points are not hidden, but nothing confirms them.
  f.depth = DepthImage(100, 100, 0.0f);
  v = view_node(pts, f, K, c, 0.01);
  EXPECT_EQ(v.unoccluded, 100);
  EXPECT_EQ(v.confirmed, 0);
  EXPECT_EQ(v.confirmed_area, 0.0);
  // A surface 0.5 m in front hides them all.
  f.depth = DepthImage(100, 100, 0.5f);
  v = view_node(pts, f, K, c, 0.01);
  EXPECT_EQ(v.unoccluded, 0);
  EXPECT_FALSE(v.box);
  // Outside the view, by the cheap box test too.
  Frame behind;
  behind.camera_to_world.topRightCorner<3, 1>() = Eigen::Vector3d(0, 0, 2);  // the points are behind it
  EXPECT_FALSE(box_may_be_in_view(Box3::from_min_max({0, 0, 1}, {0.1, 0.1, 1}), behind, K));
  EXPECT_TRUE(box_may_be_in_view(Box3::from_min_max({0, 0, 1}, {0.1, 0.1, 1}), f, K));
  EXPECT_FALSE(box_may_be_in_view(Box3::from_min_max({5, 0, 1}, {6, 0.1, 1}), f, K));  // beyond the right side
}

}  // namespace
}  // namespace fsg
