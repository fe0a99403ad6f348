// The renderer: exact hits, and depth that agrees with the pose and the geometry.
#include "ingest/sim/raycast.h"
#include "ingest/sim/scenes.h"
#include "ingest/sim/trajectory.h"

#include <gtest/gtest.h>

namespace fsg::sim {
namespace {

TEST(Raycast, BoxAndCylinderHitsAreExact) {
  Primitive box;
  box.center = Eigen::Vector3d(0, 0, 0);
  box.half = Eigen::Vector3d(0.5, 0.5, 0.5);
  Hit h;
  ASSERT_TRUE(intersect_primitive(box, {0.1, 0.2, -5}, {0, 0, 1}, 1e-6, 100, h));
  EXPECT_DOUBLE_EQ(h.t, 4.5);
  EXPECT_EQ(h.normal, Eigen::Vector3d(0, 0, -1));
  EXPECT_FALSE(intersect_primitive(box, {0.6, 0, -5}, {0, 0, 1}, 1e-6, 100, h));
  Primitive cyl;
  cyl.shape = Primitive::Shape::Cylinder;
  cyl.axis = 2;
  cyl.center = Eigen::Vector3d(0, 0, 1);
  cyl.half = Eigen::Vector3d(0.25, 0.25, 0.5);  // radius 0.25, height 1
  ASSERT_TRUE(intersect_primitive(cyl, {-3, 0, 1.2}, {1, 0, 0}, 1e-6, 100, h));  // side
  EXPECT_DOUBLE_EQ(h.t, 2.75);
  EXPECT_NEAR(h.normal.x(), -1.0, 1e-12);
  ASSERT_TRUE(intersect_primitive(cyl, {0.1, 0, 4}, {0, 0, -1}, 1e-6, 100, h));  // top cap
  EXPECT_DOUBLE_EQ(h.t, 2.5);
  EXPECT_EQ(h.normal, Eigen::Vector3d(0, 0, 1));
  EXPECT_FALSE(intersect_primitive(cyl, {-3, 0, 1.6}, {1, 0, 0}, 1e-6, 100, h));  // above it
  EXPECT_NEAR(distance_to_surface(cyl, {0.75, 0, 1}), 0.5, 1e-12);
  EXPECT_NEAR(distance_to_surface(box, {0, 0, 0.4}), 0.1, 1e-12);  // inside: distance to the nearest face
}

TEST(Raycast, LookAtGivesOpenCvAxes) {
  const Eigen::Matrix4d m = look_at({0, 0, 1}, {1, 0, 1});  // looking along +x, level
  EXPECT_TRUE((m.block<3, 1>(0, 2).isApprox(Eigen::Vector3d(1, 0, 0))));   // z forward
  EXPECT_TRUE((m.block<3, 1>(0, 0).isApprox(Eigen::Vector3d(0, -1, 0))));  // x right
  EXPECT_TRUE((m.block<3, 1>(0, 1).isApprox(Eigen::Vector3d(0, 0, -1))));  // y down
}

// Every rendered depth pixel, back-projected with the intrinsics and the pose,
// lies on the surface of the primitive the instance buffer names.
TEST(Raycast, BackProjectedDepthLandsOnTheSurface) {
  for (const std::string& kind : scene_kinds()) {
    const SimScene scene = make_scene(kind, 7);
    const Bvh bvh(scene.primitives);
    const CameraIntrinsics k{160, 120, 131.25, 131.25, 79.5, 59.5};
    const auto poses = trajectory(scene.keyframes, 3);
    for (const auto& pose : poses) {
      const RenderBuffers rb = render(scene, bvh, k, pose, 1, 2);
      int hits = 0;
      double worst = 0;
      for (int y = 0; y < k.height; ++y)
        for (int x = 0; x < k.width; ++x) {
          const int p = rb.primitive.at(x, y);
          if (p < 0) continue;
          const double z = rb.depth.at(x, y);
          const Eigen::Vector3d cam((x - k.cx) / k.fx * z, (y - k.cy) / k.fy * z, z);
          const Eigen::Vector3d w = pose.topLeftCorner<3, 3>() * cam + pose.topRightCorner<3, 1>();
          worst = std::max(worst, std::abs(distance_to_surface(scene.primitives[static_cast<std::size_t>(p)], w)));
          ++hits;
        }
      EXPECT_EQ(hits, k.width * k.height) << kind << ": a closed room has no empty pixels";
      EXPECT_LT(worst, 1e-3) << kind;
    }
  }
}

TEST(Raycast, ThreadsDoNotChangeTheImage) {
  const SimScene scene = make_scene("tabletop", 3);
  const Bvh bvh(scene.primitives);
  const CameraIntrinsics k{96, 72, 80, 80, 47.5, 35.5};
  const auto pose = trajectory(scene.keyframes, 2)[1];
  const RenderBuffers a = render(scene, bvh, k, pose, 9, 1), b = render(scene, bvh, k, pose, 9, 2);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.instance, b.instance);
}

}  // namespace
}  // namespace fsg::sim
