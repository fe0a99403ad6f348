#include "engine/lifting.h"
#include "tests/engine/masks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

namespace fsg {
namespace {

CameraIntrinsics small_camera() {
  CameraIntrinsics K;
  K.width = 10;
  K.height = 10;
  K.fx = K.fy = 10;
  K.cx = K.cy = 5;
  return K;
}

using fsg::test::block;

TEST(Lifting, DropsInvalidDepthAndTheBackgroundLayer) {
  Frame f;
  f.depth = DepthImage(10, 10, 1.0f);
  for (int y = 3; y <= 6; ++y) f.depth.at(6, y) = 3.0f;  // the mask bleeds onto a wall 2 m behind
  f.depth.at(3, 3) = 0.0f;                               // invalid
  const LiftedMask l = lift_mask(block(3, 3, 4, 4), f, small_camera(), LiftingConfig{});
  ASSERT_TRUE(l.ok) << l.reason;
  EXPECT_EQ(l.sampled_pixels, 16);
  EXPECT_EQ(l.valid_pixels, 15);
  EXPECT_EQ(l.points.size(), 11u);
  // Per-axis lower medians of the 11 kept pixels: x = (u - 5) / 10 with
  // u = 3 (3 px), 4 (4 px), 5 (4 px) -> -0.1; y with v = 3 (2 px), 4, 5, 6 (3 px each) -> 0.
  EXPECT_NEAR(l.centroid.x(), -0.1, 1e-6);
  EXPECT_NEAR(l.centroid.y(), 0.0, 1e-6);
  EXPECT_NEAR(l.centroid.z(), 1.0, 1e-6);
  EXPECT_NEAR(l.box.min.x(), -0.2, 1e-6);
  EXPECT_NEAR(l.box.max.x(), 0.0, 1e-6);
}

TEST(Lifting, KeepsTheCentreLayerEvenWhenTheBackgroundIsLarger) {
  Frame f;
  f.depth = DepthImage(10, 10, 2.0f);  // mostly background
  for (int y = 3; y <= 6; ++y)
    for (int x = 3; x <= 6; ++x) f.depth.at(x, y) = 0.5f;  // 16 px in front, 48 px of wall
  // The central window (half the 8x8 box: u, v in 3..6) is all foreground.
  const LiftedMask l = lift_mask(block(1, 1, 8, 8), f, small_camera(), LiftingConfig{});
  ASSERT_TRUE(l.ok);
  EXPECT_EQ(l.points.size(), 16u);
  EXPECT_NEAR(l.centroid.z(), 0.5, 1e-6);
}

TEST(Lifting, RejectsMasksWithoutValidDepth) {
  Frame f;
  f.depth = DepthImage(10, 10, 12.0f);  // beyond max_depth
  const LiftedMask l = lift_mask(block(3, 3, 2, 2), f, small_camera(), LiftingConfig{});
  EXPECT_FALSE(l.ok);
  EXPECT_EQ(l.reason, "too few valid depth pixels (0)");
}

TEST(Lifting, TinyFarMaskStillLifts) {
  Frame f;
  f.depth = DepthImage(10, 10, 8.0f);
  const LiftedMask l = lift_mask(block(5, 5, 2, 2), f, small_camera(), LiftingConfig{});
  ASSERT_TRUE(l.ok);
  EXPECT_EQ(l.points.size(), 4u);
  EXPECT_EQ(l.stride, 1);
  // pixel (5,5) at 8 m is the optical axis
  EXPECT_NEAR(l.box.min.x(), 0.0, 1e-6);
  EXPECT_NEAR(l.box.max.x(), 0.8, 1e-6);
}

TEST(Lifting, LargeMasksAreSampledOnAGrid) {
  Frame f;
  f.depth = DepthImage(100, 100, 1.0f);
  CameraIntrinsics K = small_camera();
  K.width = K.height = 100;
  LiftingConfig c;
  c.max_samples = 100;
  const LiftedMask l = lift_mask(block(0, 0, 100, 100), f, K, c);
  ASSERT_TRUE(l.ok);
  EXPECT_EQ(l.stride, 10);  // ceil(sqrt(10000 / 100))
  EXPECT_EQ(l.points.size(), 100u);
}

TEST(Lifting, PosesTheCameraPointsIntoTheWorld) {
  Frame f;
  f.depth = DepthImage(10, 10, 2.0f);
  f.camera_to_world(0, 3) = 1.0;  // camera 1 m along +x
  const LiftedMask l = lift_mask(block(5, 5, 1, 3), f, small_camera(), LiftingConfig{});
  ASSERT_TRUE(l.ok);
  EXPECT_NEAR(l.centroid.x(), 1.0, 1e-6);
  EXPECT_NEAR(l.centroid.y(), 0.2, 1e-6);  // v = 6 -> (6 - 5) * 2 / 10
}

TEST(Lifting, HsvHistogramOfPureRed) {
  const auto h = hsv_histogram({Rgb{255, 0, 0}, Rgb{255, 0, 0}}, 12);
  ASSERT_EQ(h.size(), 1728u);
  EXPECT_FLOAT_EQ(h[(0 * 12 + 11) * 12 + 11], 1.0f);  // H 0, S 255, V 255
  // blue: H = 240 deg -> 120 in OpenCV units -> bin 8
  const auto b = hsv_histogram({Rgb{0, 0, 255}}, 12);
  EXPECT_FLOAT_EQ(b[(8 * 12 + 11) * 12 + 11], 1.0f);
  // two different colours, one each: each bin 1 / sqrt(2)
  const auto two = hsv_histogram({Rgb{255, 0, 0}, Rgb{0, 0, 255}}, 12);
  EXPECT_NEAR(two[(0 * 12 + 11) * 12 + 11], 0.70710678, 1e-6);
}

}  // namespace
}  // namespace fsg

namespace fsg {
namespace {

TEST(Lifting, ASurfaceSeenAtAGrazingAngleIsOneLayer) {
  // A floor seen at a grazing angle: each image row 5 cm farther than the one
  // above (more than depth_gap = 4 cm). The rows are one surface: with
  // f = 10 and stride 1 a surface slanted 80 degrees steps z / 10 * tan(80)
  // = 0.57 z per row, so no gap splits it; a mask on a wall 2 m behind does split.
  Frame f;
  f.depth = DepthImage(10, 10, 0.0f);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) f.depth.at(x, y) = static_cast<float>(1.0 + 0.05 * y);
  CameraIntrinsics K;
  K.width = K.height = 10;
  K.fx = K.fy = 10;
  K.cx = K.cy = 5;
  const LiftedMask l = lift_mask(test::block(0, 0, 10, 10), f, K, LiftingConfig{});
  ASSERT_TRUE(l.ok);
  EXPECT_EQ(l.points.size(), 100u);
  LiftingConfig paper;
  paper.max_slant_degrees = 0;  // the reference's fixed 4 cm gap
  EXPECT_EQ(lift_mask(test::block(0, 0, 10, 10), f, K, paper).points.size(), 10u);
  for (int x = 0; x < 10; ++x) f.depth.at(x, 9) = 4.0f;  // the last row: a wall far behind
  EXPECT_EQ(lift_mask(test::block(0, 0, 10, 10), f, K, LiftingConfig{}).points.size(), 90u);
}

// median_point by selection per axis on a copy, as it was defined.
Eigen::Vector3d median_by_nth_element(const std::vector<Eigen::Vector3f>& pts) {
  Eigen::Vector3d m;
  std::vector<float> axis(pts.size());
  const std::size_t mid = (pts.size() - 1) / 2;
  for (int a = 0; a < 3; ++a) {
    for (std::size_t i = 0; i < pts.size(); ++i) axis[i] = pts[i][a];
    std::nth_element(axis.begin(), axis.begin() + static_cast<std::ptrdiff_t>(mid), axis.end());
    m[a] = axis[mid];
  }
  return m;
}

// Bit for bit: the sign of a zero and NaN's payload included.
void expect_same_bits(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const std::string& what) {
  for (int k = 0; k < 3; ++k) {
    std::uint64_t x, y;
    std::memcpy(&x, &a[k], sizeof x);
    std::memcpy(&y, &b[k], sizeof y);
    EXPECT_EQ(x, y) << what << ", axis " << k << ": " << a[k] << " against " << b[k];
  }
}

TEST(Lifting, MedianPointIsTheNthElementOfEachAxis) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> wide(-50.f, 50.f), narrow(1.25f, 1.2502f);
  std::uniform_int_distribution<int> few(-3, 3);
  for (std::size_t n : {1u, 2u, 63u, 64u, 65u, 400u, 1001u, 8000u}) {
    std::vector<Eigen::Vector3f> pts(n);
    for (auto& p : pts) p = Eigen::Vector3f(wide(rng), narrow(rng), float(few(rng)) * 0.5f);  // z: many ties
    expect_same_bits(median_point(pts), median_by_nth_element(pts), "n = " + std::to_string(n));
  }
  // Negative values, a zero median with both signs of zero present, and a NaN.
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 101; ++i) pts.emplace_back(-1.f - 0.01f * float(i), i % 2 ? 0.0f : -0.0f, float(i));
  pts[7].z() = std::numeric_limits<float>::quiet_NaN();
  expect_same_bits(median_point(pts), median_by_nth_element(pts), "signed zeros and a NaN");
  EXPECT_FLOAT_EQ(float(median_point(pts).x()), -1.5f);
}

}  // namespace
}  // namespace fsg
