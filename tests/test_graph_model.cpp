#include "engine/graph.h"

#include <gtest/gtest.h>

using namespace fsg;

namespace {
Box3 box(double x0, double y0, double z0, double x1, double y1, double z1) { return {{x0, y0, z0}, {x1, y1, z1}}; }
}  // namespace

TEST(Box3, TouchingBoxesOverlapAndHaveZeroGap) {
  const Box3 a = box(0, 0, 0, 1, 1, 1), b = box(1, 0, 0, 2, 1, 1);
  EXPECT_TRUE(boxes_overlap(a, b));
  EXPECT_EQ(box_gap(a, b), 0.0);
  EXPECT_EQ(iou(a, b), 0.0);  // zero-volume intersection
}

TEST(Box3, GapIsEuclideanBetweenFaces) {
  const Box3 a = box(0, 0, 0, 1, 1, 1), b = box(4, 5, 0, 5, 6, 1);
  EXPECT_FALSE(boxes_overlap(a, b));
  EXPECT_DOUBLE_EQ(box_gap(a, b), 5.0);  // (3, 4, 0)
}

TEST(Box3, IouOfHalfOverlappingCubes) {
  const Box3 a = box(0, 0, 0, 2, 2, 2), b = box(1, 0, 0, 3, 2, 2);
  EXPECT_DOUBLE_EQ(iou(a, b), 4.0 / 12.0);
  EXPECT_DOUBLE_EQ(iou(a, a), 1.0);
}

TEST(Box3, EmptyBoxesNeverOverlapAndExtendWorks) {
  Box3 e;
  EXPECT_TRUE(e.is_empty());
  EXPECT_FALSE(boxes_overlap(e, box(0, 0, 0, 1, 1, 1)));
  e.extend(Eigen::Vector3d(1, 2, 3));
  e.extend(Eigen::Vector3d(-1, 5, 0));
  EXPECT_EQ(e, box(-1, 2, 0, 1, 5, 3));
  EXPECT_DOUBLE_EQ(e.volume(), 2 * 3 * 3);
}

TEST(GraphNames, LevelPairsAndParsing) {
  EXPECT_EQ(level_pair(Role::Object, Role::Carrier), "O-C");
  EXPECT_EQ(level_pair(Role::Object, Role::Unit), "O-U");
  EXPECT_EQ(level_pair(Role::Carrier, Role::Unit), "C-U");
  EXPECT_EQ(parse_role("Carrier"), Role::Carrier);
  EXPECT_EQ(parse_role("u"), Role::Unit);
  EXPECT_FALSE(parse_role("handle"));
  EXPECT_EQ(parse_edge_kind("remote"), EdgeKind::Remote);
  EXPECT_EQ(parse_edge_status("provisional"), EdgeStatus::Provisional);
  EXPECT_STREQ(to_string(Role::Unit), "unit");
}

TEST(ReferenceView, CameraPoseLooksAlongItsZAxis) {
  ReferenceView v;
  v.kind = ReferenceView::Kind::CameraPose;
  v.camera_to_world.block<3, 3>(0, 0) << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // camera z -> world +y
  EXPECT_TRUE(v.view_direction().isApprox(Eigen::Vector3d(0, 1, 0)));
}
