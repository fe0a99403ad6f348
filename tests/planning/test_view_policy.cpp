// The look policy's decisions (engine/views/view_planner.*, docs/planning.md,
// "Where to look") on geometry built here: the chain's carrier and object
// kept in the image at the chosen distance, fragments and overlapping
// neighbours that cannot hide a target, and why each refused pose was refused.
#include "engine/views/view_planner.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace fsg {
namespace {

Box3 box(Eigen::Vector3d lo, Eigen::Vector3d hi) { return Box3::from_min_max(lo, hi); }

constexpr double kTanHalf = 240.0 / 525.0;  // the smaller half field of view of a 640 x 480, f = 525 px camera

// The distance at which a box's bounding sphere fills 80% of the smaller half field of view.
double fit_distance(const Box3& b) { return 0.5 * b.diagonal() / (kTanHalf * 0.8); }

bool corners_in_view(const ProposedView& v, const Box3& b) {
  const Eigen::Vector3d axis = (v.look_at - v.position).normalized();
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? b.max.x() : b.min.x(), (c & 2) ? b.max.y() : b.min.y(),
                                 (c & 4) ? b.max.z() : b.min.z());
    if (std::acos(std::clamp(axis.dot((corner - v.position).normalized()), -1.0, 1.0)) >= std::atan(kTanHalf))
      return false;
  }
  return true;
}

// A cabinet against a wall (+y), front facing -y; its top drawer and a knob of
// `knob_width` m on the drawer's front.
struct Cabinet {
  explicit Cabinet(double knob_width)
      : knob{20, box({0.5 - knob_width / 2, -0.05, 0.68}, {0.5 + knob_width / 2, -0.02, 0.72}), {0, -1, 0}} {}
  ViewTarget knob;
  ViewObstacle cabinet{3, box({0, 0, 0}, {1, 0.6, 0.9})};
  ViewObstacle drawer{10, box({0.02, -0.02, 0.55}, {0.98, 0.0, 0.85})};
  ViewObstacle wall{1, box({-2, 0.6, 0}, {3, 0.7, 2.5})};
  ViewPlannerInput input() const {
    ViewPlannerInput in;
    in.targets = {knob};
    in.obstacles = {cabinet, drawer, wall, {20, knob.box}};
    in.context = {{drawer}, {cabinet}};
    return in;
  }
};

TEST(ViewPolicy, KeepsTheCarrierAndObjectInViewWhereADistanceResolvesTheKnob) {
  // A 10 cm knob spans 20 px up to 525 x 0.10 / 20 = 2.625 m; knob, drawer and
  // cabinet (1 x 0.65 x 0.9 m) fit the image from 2.043 m: all three kept.
  Cabinet big(0.10);
  ViewPlan plan = plan_views(big.input());
  ASSERT_TRUE(plan.best) << plan.reason;
  Box3 all = big.knob.box;
  all.extend(big.drawer.box);
  all.extend(big.cabinet.box);
  EXPECT_NEAR(fit_distance(all), 2.0428, 1e-4);
  EXPECT_DOUBLE_EQ(plan.best->distance, fit_distance(all));  // the nearest such distance wins ties
  EXPECT_EQ(plan.best->look_at, all.center());
  EXPECT_EQ(plan.best->in_view, (std::vector<NodeId>{10, 3}));
  for (const ProposedView& v : plan.feasible) {
    ASSERT_TRUE(corners_in_view(v, big.cabinet.box)) << v.position.transpose();
    ASSERT_TRUE(corners_in_view(v, big.drawer.box)) << v.position.transpose();
    ASSERT_TRUE(corners_in_view(v, big.knob.box)) << v.position.transpose();
    ASSERT_GE(v.distance, fit_distance(all) - 1e-12);
    ASSERT_LE(v.distance, 525.0 * 0.10 / 20 + 1e-12);
  }

  // A 6 cm knob is resolved only up to 1.575 m: the cabinet is dropped, the
  // drawer kept (knob and drawer fit from 1.377 m).
  Cabinet mid(0.06);
  plan = plan_views(mid.input());
  ASSERT_TRUE(plan.best) << plan.reason;
  Box3 knob_and_drawer = mid.knob.box;
  knob_and_drawer.extend(mid.drawer.box);
  EXPECT_NEAR(fit_distance(knob_and_drawer), 1.3768, 1e-4);
  EXPECT_DOUBLE_EQ(plan.best->distance, fit_distance(knob_and_drawer));
  EXPECT_EQ(plan.best->in_view, std::vector<NodeId>{10});
  for (const ProposedView& v : plan.feasible) ASSERT_TRUE(corners_in_view(v, mid.drawer.box)) << v.position.transpose();

  // A 3 cm knob (up to 0.7875 m) alone: the sensor's nearest 0.4 m, looking at the knob.
  Cabinet small(0.03);
  plan = plan_views(small.input());
  ASSERT_TRUE(plan.best) << plan.reason;
  EXPECT_DOUBLE_EQ(plan.best->distance, 0.4);
  EXPECT_TRUE(plan.best->in_view.empty());
  EXPECT_EQ(plan.best->look_at, small.knob.box.center());
}

TEST(ViewPolicy, FallsBackToLessContextWhenNoPoseKeepsItAll) {
  // The cabinet in an alcove: walls 1.1 m in front and 0.5 m to either side.
  // Every pose 2.04 m or more from the centre of knob, drawer and cabinet is
  // in a wall (level to 40 degrees up: over 1.5 m out) or above 2 m (60
  // degrees); from 1.377 m, 60 degrees up, knob and drawer are seen.
  Cabinet big(0.10);
  ViewPlannerInput in = big.input();
  in.obstacles.push_back({40, box({-3, -3, 0}, {4, -1.1, 2.5})});
  in.obstacles.push_back({41, box({-3, -3, 0}, {-0.5, 0.6, 2.5})});
  in.obstacles.push_back({42, box({1.5, -3, 0}, {4, 0.6, 2.5})});
  const ViewPlan plan = plan_views(in);
  ASSERT_TRUE(plan.best) << plan.reason;
  EXPECT_EQ(plan.best->in_view, std::vector<NodeId>{10});
  Box3 knob_and_drawer = big.knob.box;
  knob_and_drawer.extend(big.drawer.box);
  EXPECT_DOUBLE_EQ(plan.best->distance, fit_distance(knob_and_drawer));
  EXPECT_NEAR(plan.best->position.z() - plan.best->look_at.z(), fit_distance(knob_and_drawer) * std::sin(M_PI / 3), 1e-9);
}

TEST(ViewPolicy, NeverInsideGeometryNorLookingAwayInRandomRoomsWithCarriers) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const ViewPlannerSettings s;
  int planned = 0, with_carrier = 0;
  for (int room = 0; room < 20; ++room) {
    ViewPlannerInput in;
    const std::vector<Box3> furniture = test::random_room_boxes(rng, 20);
    for (int i = 0; i < 20; ++i) in.obstacles.push_back({100 + i, furniture[static_cast<std::size_t>(i)]});
    // A 0.5 x 0.02 x 0.3 m carrier facing -y with an 8 cm unit on its front.
    const Eigen::Vector3d lo(4 * u(rng), 4 * u(rng), 0.3 + u(rng));
    const ViewObstacle carrier{2, box(lo, lo + Eigen::Vector3d(0.5, 0.02, 0.3))};
    const Eigen::Vector3d c = carrier.box.center();
    const ViewTarget t{1, box(c + Eigen::Vector3d(-0.04, -0.04, -0.02), c + Eigen::Vector3d(0.04, -0.01, 0.02)), {0, -1, 0}};
    in.targets = {t};
    in.obstacles.push_back({1, t.box});
    in.obstacles.push_back(carrier);
    in.context = {{carrier}};
    const ViewPlan plan = plan_views(in, s);
    if (!plan.best) {
      EXPECT_EQ(plan.reason.rfind("no feasible pose: of ", 0), 0u) << plan.reason;
      continue;
    }
    ++planned;
    for (const ProposedView& v : plan.feasible) {
      for (const ViewObstacle& o : in.obstacles)
        ASSERT_FALSE(Box3::from_min_max(o.box.min.array() - s.clearance, o.box.max.array() + s.clearance).contains(v.position))
            << "room " << room << ": inside obstacle " << o.id;
      ASSERT_TRUE(corners_in_view(v, t.box)) << "room " << room << ": the target outside the field of view";
      // Looking at it, not away: the target's centre within 10 degrees of the view axis here
      // (the look-at is the centre of the unit and its carrier, 4-5 cm apart, >= 0.4 m away).
      const Eigen::Vector3d axis = (v.look_at - v.position).normalized();
      ASSERT_GT(axis.dot((t.box.center() - v.position).normalized()), std::cos(10.0 * M_PI / 180)) << "room " << room;
      ASSERT_GT(v.front_alignment, 0.0);
      ASSERT_GT(Eigen::Vector3d(v.position - v.look_at).dot(Eigen::Vector3d(0, -1, 0)), 0.0);  // never from behind
      if (!v.in_view.empty()) {
        ASSERT_TRUE(corners_in_view(v, carrier.box)) << "room " << room << ": the carrier cut";
      }
    }
    with_carrier += plan.best->in_view == std::vector<NodeId>{2};
  }
  EXPECT_GE(planned, 10);
  EXPECT_GE(with_carrier, planned / 2);  // the 8 cm unit is resolved at the carrier's 0.83 m
}

// A second detection of the knob, a slab over the left half of its front, is
// a fragment of it (all its volume inside the knob): it hides nothing. Were it
// an occluder it would cut the lines of sight to 3 of the 9 sample points
// from the front (visible 0.67 < 0.75): no head-on view.
TEST(ViewPolicy, AFragmentOfTheTargetDoesNotHideIt) {
  Cabinet k(0.10);
  ViewPlannerInput in = k.input();
  in.context.clear();
  const ViewObstacle fragment{21, box({0.45, -0.05, 0.68}, {0.505, -0.045, 0.72})};
  in.obstacles.push_back(fragment);
  const ViewPlan plan = plan_views(in);
  ASSERT_TRUE(plan.best) << plan.reason;
  EXPECT_NEAR(plan.best->front_alignment, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(plan.best->visible_fraction, 1.0);
  // The same slab reaching 3 cm beyond the knob's side is less than half inside: an occluder.
  in.obstacles.back().box = box({0.40, -0.06, 0.68}, {0.505, -0.045, 0.72});
  const ViewPlan cut = plan_views(in);
  for (const ProposedView& v : cut.feasible) EXPECT_FALSE(v.front_alignment > 0.999 && v.visible_fraction == 1.0);
}

TEST(ViewPolicy, ABoxHoldingASamplePointDoesNotHideIt) {
  const Box3 b = box({0, 0, 0}, {1, 1, 1});
  EXPECT_TRUE(box_hides_point({-1, 0.5, 0.5}, {2, 0.5, 0.5}, b));    // in between
  EXPECT_FALSE(box_hides_point({-1, 0.5, 0.5}, {0.5, 0.5, 0.5}, b));  // the point inside the box
  EXPECT_FALSE(box_hides_point({-1, 2.0, 0.5}, {2, 2.0, 0.5}, b));    // beside
  // The neighbouring (bottom) drawer's box reaches 2 cm over the knob's lower
  // edge: the knob's lower sample points lie inside it, and every front view
  // would otherwise see only 4 of 9 points (0.44 < 0.75).
  Cabinet k(0.10);
  ViewPlannerInput in = k.input();
  in.context.clear();
  in.obstacles.push_back({11, box({0.02, -0.06, 0.15}, {0.98, 0.0, 0.70})});
  const ViewPlan plan = plan_views(in);
  ASSERT_TRUE(plan.best) << plan.reason;
  EXPECT_GT(plan.best->front_alignment, 0.9);
}

TEST(ViewPolicy, SaysWhichTestRefusedEachPose) {
  // Four poses, level, 0.4 m away: +x and -x edge-on, +y behind, -y head on but behind a kettle.
  ViewPlannerSettings s;
  s.azimuth_steps = 4;
  s.elevations_deg = {0};
  s.distance_steps = 1;
  // The knob alone before a wall (which sets the floor at 0), no cabinet around it.
  Cabinet k(0.10);
  ViewPlannerInput in;
  in.targets = {k.knob};
  in.obstacles = {k.wall, {20, k.knob.box}, {7, box({0.3, -0.26, 0.6}, {0.7, -0.22, 0.8})}};
  ViewPlan plan = plan_views(in, s);
  EXPECT_FALSE(plan.best);
  EXPECT_EQ(plan.reason,
            "no feasible pose: of 4 sampled poses 0 are outside the allowed heights, 0 outside the mapped extent, "
            "0 inside stored geometry, 3 behind or edge-on to the targets' front, 1 occluded");
  EXPECT_EQ(plan.rejected.sampled, 4u);
  EXPECT_EQ(plan.rejected.behind, 3u);
  EXPECT_EQ(plan.rejected.occluded, 1u);
  // The kettle further out: the head-on pose (0.435 m in front) is inside it, grown by 0.15 m.
  in.obstacles.back().box = box({0.3, -0.5, 0.6}, {0.7, -0.3, 0.8});
  plan = plan_views(in, s);
  EXPECT_EQ(plan.rejected.inside, 1u);
  EXPECT_EQ(plan.rejected.occluded, 0u);
  // Cameras must be 1-2 m above the floor (the wall's foot): the knob's 0.70 m is too low.
  s.min_height = 1.0;
  plan = plan_views(in, s);
  EXPECT_EQ(plan.rejected.height, 4u);
  EXPECT_NE(plan.reason.find("of 4 sampled poses 4 are outside the allowed heights"), std::string::npos) << plan.reason;
  // A mapped extent that ends 0.3 m in front of the knob (the cameras never
  // stood further out): the head-on pose, 0.435 m out, is beyond it, and so
  // is nothing else (the side poses lie within x -2..3, the rear one within
  // the wall's y); counted before the boxes are.
  s.min_height = 0.3;
  in.mapped_extent = box({-2, -0.335, 0}, {3, 0.7, 2.5});
  plan = plan_views(in, s);
  EXPECT_EQ(plan.rejected.unmapped, 1u);
  EXPECT_EQ(plan.rejected.inside, 0u);
  EXPECT_EQ(plan.rejected.behind, 3u);
  EXPECT_NE(plan.reason.find("1 outside the mapped extent, 0 inside stored geometry"), std::string::npos) << plan.reason;
  // 0.1 m further out it holds the pose again (which is then inside the kettle).
  in.mapped_extent.min.y() = -0.436;
  plan = plan_views(in, s);
  EXPECT_EQ(plan.rejected.unmapped, 0u);
  EXPECT_EQ(plan.rejected.inside, 1u);
}

// Walls are not stored: a room's free space ends where what the map knows
// ends. Unbounded, the best view of knob, drawer and cabinet stands head on
// 2.04 m out (y -1.77); with the mapped extent ending at y = -1, no feasible
// pose stands beyond it: at 40 degrees up the 1.565 m horizontal reach from
// the centre (y 0.275) leaves y >= -1 only 36 degrees or more off the front
// (cos <= 1.275 / 1.565), so the best view is turned (front alignment 0.81),
// the cabinet still in view.
TEST(ViewPolicy, NeverBeyondTheMappedExtent) {
  Cabinet big(0.10);
  ViewPlannerInput in = big.input();
  const ViewPlan free = plan_views(in);
  ASSERT_TRUE(free.best) << free.reason;
  EXPECT_NEAR(free.best->front_alignment, 1.0, 1e-9);
  EXPECT_LT(free.best->position.y(), -1.7);
  EXPECT_EQ(free.rejected.unmapped, 0u);
  in.mapped_extent = box({-2, -1.0, 0}, {3, 0.7, 2.5});
  const ViewPlan plan = plan_views(in);
  ASSERT_TRUE(plan.best) << plan.reason;
  for (const ProposedView& v : plan.feasible) {
    ASSERT_GE(v.position.y(), -1.0) << v.position.transpose();
    ASSERT_GE(v.position.x(), -2.0) << v.position.transpose();
    ASSERT_LE(v.position.x(), 3.0) << v.position.transpose();
  }
  EXPECT_GT(plan.rejected.unmapped, 0u);
  EXPECT_EQ(plan.best->in_view, (std::vector<NodeId>{10, 3}));
  EXPECT_LE(plan.best->front_alignment, 1.275 / 1.565 + 1e-9);
  EXPECT_GT(plan.best->front_alignment, 0.7);
}

// The resolution bound takes the target's own size where look knows one (its
// detections' 2D boxes back-projected) and the box's where that is larger
// than the box: a knob whose fused box is 18 cm wide (a bled mask's carrier
// points) but whose detections say 4 cm is resolved only up to 525 x 0.04 /
// 20 = 1.05 m, so the drawer (1.377 m) cannot stay in view; by its box alone
// it could, and the cabinet too (up to 3 m: 2.043 m).
TEST(ViewPolicy, ResolvesTheTargetByItsOwnSizeNotItsBloatedBox) {
  Cabinet k(0.18);
  ViewPlannerInput in = k.input();
  ViewPlan plan = plan_views(in);
  ASSERT_TRUE(plan.best) << plan.reason;
  EXPECT_EQ(plan.best->in_view, (std::vector<NodeId>{10, 3}));
  in.targets[0].size = 0.04;
  EXPECT_DOUBLE_EQ(resolution_size(in.targets[0]), 0.04);
  const auto [near, far] = view_distance_range(0.04, in.targets[0].box, ViewPlannerSettings{});
  EXPECT_DOUBLE_EQ(far, 1.05);
  EXPECT_DOUBLE_EQ(near, std::max(0.4, fit_distance(in.targets[0].box)));
  plan = plan_views(in);
  ASSERT_TRUE(plan.best) << plan.reason;
  EXPECT_TRUE(plan.best->in_view.empty());
  EXPECT_EQ(plan.best->look_at, k.knob.box.center());
  for (const ProposedView& v : plan.feasible) ASSERT_LE(v.distance, 1.05 + 1e-12);
  // A size larger than the box does not loosen the bound: the box's 18 cm rules.
  in.targets[0].size = 0.5;
  EXPECT_DOUBLE_EQ(resolution_size(in.targets[0]), 0.18);
  plan = plan_views(in);
  ASSERT_TRUE(plan.best) << plan.reason;
  EXPECT_EQ(plan.best->in_view, (std::vector<NodeId>{10, 3}));
}

// Every target must be resolved, not their union: two targets, a 10 cm knob
// and a 3 cm one 40 cm apart, are resolved up to the 3 cm knob's 0.7875 m
// (their union's 0.23 m side would allow up to 3 m and keep the drawer at
// 1.377 m), from the sensor's nearest 0.4 m (the two fit from 0.37 m).
TEST(ViewPolicy, EveryTargetIsResolvedByTheSmallestOne) {
  Cabinet k(0.10);
  ViewPlannerInput in = k.input();
  const ViewTarget small{21, box({0.285, -0.05, 0.685}, {0.315, -0.02, 0.715}), {0, -1, 0}};
  in.targets.push_back(small);
  in.obstacles.push_back({21, small.box});
  const ViewPlan plan = plan_views(in);
  ASSERT_TRUE(plan.best) << plan.reason;
  EXPECT_TRUE(plan.best->in_view.empty());
  Box3 both = k.knob.box;
  both.extend(small.box);
  EXPECT_DOUBLE_EQ(plan.best->distance, std::max(0.4, fit_distance(both)));  // the sensor's nearest
  for (const ProposedView& v : plan.feasible) {
    ASSERT_LE(v.distance, 525.0 * 0.03 / 20 + 1e-12);
    ASSERT_TRUE(corners_in_view(v, small.box)) << v.position.transpose();
    ASSERT_TRUE(corners_in_view(v, k.knob.box)) << v.position.transpose();
  }
}


// The camera that will take the view sets the pixels a unit must span: a
// 320 x 240 camera at f = 262.5 px (the simulator's; the same field of view
// as the default 640 x 480 at 525) resolves a 9 cm handle's 20 px up to
// 1.18125 m, not 2.3625 m. Built so that the cabinet is exactly twice the
// drawer in every dimension (dyadic numbers, so the doubling is exact): the
// default camera keeps both in the image, from the cabinet's fit distance
// 1.674 m; the half-resolution one cannot (the cabinet fits from 1.674 m,
// the handle is resolved up to 1.181 m) and keeps the drawer alone, from
// exactly half as far.
TEST(ViewPolicy, AHalfResolutionCameraHalvesTheProposedDistance) {
  const ViewTarget handle{20, box({0.455, -0.125, 0.6}, {0.545, -0.1, 0.65}), {0, -1, 0}};
  const ViewObstacle drawer{10, box({0.25, -0.125, 0.5}, {0.75, 0.125, 0.75})};
  const ViewObstacle cabinet{3, box({0, -0.25, 0.375}, {1, 0.25, 0.875})};
  ViewPlannerInput in;
  in.targets = {handle};
  in.obstacles = {cabinet, drawer, {20, handle.box}};
  in.context = {{drawer}, {cabinet}};
  ViewPlannerSettings half;
  half.image_width = 320;
  half.image_height = 240;
  half.focal_px = 262.5;
  EXPECT_DOUBLE_EQ(view_distance_range(handle.box, ViewPlannerSettings{}).second, 2.3625);
  EXPECT_DOUBLE_EQ(view_distance_range(handle.box, half).second, 1.18125);
  const ViewPlan full_plan = plan_views(in);
  ASSERT_TRUE(full_plan.best) << full_plan.reason;
  EXPECT_EQ(full_plan.best->in_view, (std::vector<NodeId>{10, 3}));
  EXPECT_DOUBLE_EQ(full_plan.best->distance, fit_distance(cabinet.box));
  EXPECT_NEAR(full_plan.best->distance, 1.674456, 1e-6);
  const ViewPlan half_plan = plan_views(in, half);
  ASSERT_TRUE(half_plan.best) << half_plan.reason;
  EXPECT_EQ(half_plan.best->in_view, (std::vector<NodeId>{10}));
  EXPECT_DOUBLE_EQ(half_plan.best->distance, full_plan.best->distance / 2);
  for (const ProposedView& v : half_plan.feasible) ASSERT_LE(v.distance, 1.18125 + 1e-12);
  // The drawer and the cabinet share a centre: the same look-at point, and
  // the same direction (the scores do not depend on the distance), half as far.
  EXPECT_EQ(half_plan.best->look_at, full_plan.best->look_at);
  EXPECT_TRUE((half_plan.best->position - half_plan.best->look_at)
                  .isApprox((full_plan.best->position - full_plan.best->look_at) / 2, 1e-12))
      << half_plan.best->position.transpose() << " vs " << full_plan.best->position.transpose();
}

// A 1.2 cm knob spans the 20 px asked for only up to 525 x 0.012 / 20 =
// 0.315 m, nearer than the sensor's 0.4 m: with its drawer no distance
// works, so the drawer is dropped and the knob alone is viewed from 0.4 m,
// the nearest the sensor returns depth, never nearer.
TEST(ViewPolicy, ATargetResolvedOnlyNearerThanTheSensorIsViewedFromTheSensorsNearest) {
  const ViewTarget knob{20, box({0.494, -0.137, 0.619}, {0.506, -0.125, 0.631}), {0, -1, 0}};
  const ViewObstacle drawer{10, box({0.25, -0.125, 0.5}, {0.75, 0.125, 0.75})};
  ViewPlannerInput in;
  in.targets = {knob};
  in.obstacles = {drawer, {20, knob.box}};
  in.context = {{drawer}};
  EXPECT_NEAR(view_distance_range(knob.box, ViewPlannerSettings{}).second, 0.315, 1e-12);
  const ViewPlan plan = plan_views(in);
  ASSERT_TRUE(plan.best) << plan.reason;
  EXPECT_TRUE(plan.best->in_view.empty());
  EXPECT_DOUBLE_EQ(plan.best->distance, 0.4);
  for (const ProposedView& v : plan.feasible) EXPECT_DOUBLE_EQ(v.distance, 0.4);
  EXPECT_TRUE(plan.best->look_at.isApprox(knob.box.center(), 1e-12));
  // Only a target that fits in view at the sensor's nearest gets it: a 3 m
  // run needs 4.1 m to fit (DistanceRangeByHand), so a 1 cm size still
  // leaves it without a view.
  ViewPlannerInput run;
  run.targets = {{30, box({0, 0, 0}, {3.0, 0.01, 0.01}), {0, -1, 0}}};
  run.targets[0].size = 0.01;
  const ViewPlan none = plan_views(run);
  EXPECT_FALSE(none.best);
  EXPECT_NE(none.reason.find("no distance both fits the targets in view"), std::string::npos) << none.reason;
}

}  // namespace
}  // namespace fsg
