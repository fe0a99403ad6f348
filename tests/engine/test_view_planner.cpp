// Where to look next, on geometry built here: distances by hand, a handle on
// a cabinet against a wall, an occluder, random rooms (never a pose inside
// stored geometry, always the targets in view), and the no-view cases.
#include "engine/views/view_planner.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace fsg {
namespace {

Box3 box(Eigen::Vector3d lo, Eigen::Vector3d hi) { return Box3::from_min_max(lo, hi); }

TEST(ViewPlanner, SegmentBoxTest) {
  const Box3 b = box({0, 0, 0}, {1, 1, 1});
  EXPECT_TRUE(segment_hits_box({-1, 0.5, 0.5}, {2, 0.5, 0.5}, b));
  EXPECT_FALSE(segment_hits_box({-1, 0.5, 0.5}, {-0.1, 0.5, 0.5}, b));  // stops short
  EXPECT_FALSE(segment_hits_box({-1, 1.5, 0.5}, {2, 1.5, 0.5}, b));     // passes beside
  EXPECT_TRUE(segment_hits_box({-1, 1.0, 0.5}, {2, 1.0, 0.5}, b));      // grazes a face: closed box
  EXPECT_TRUE(segment_hits_box({0.5, 0.5, 0.5}, {0.6, 0.5, 0.5}, b));   // inside
  EXPECT_FALSE(segment_hits_box({0, 0, 0}, {1, 1, 1}, Box3{}));         // empty box
}

TEST(ViewPlanner, DistanceRangeByHand) {
  // A 2 x 10 x 2 cm handle: radius 0.0520 m fits from 0.0520 / (240/525 x 0.8) = 0.142 m,
  // so the sensor's 0.4 m governs; 10 cm spans 20 px up to 525 x 0.10 / 20 = 2.625 m.
  const auto [near, far] = view_distance_range(box({0, 0, 0}, {0.02, 0.10, 0.02}), {});
  EXPECT_DOUBLE_EQ(near, 0.4);
  EXPECT_DOUBLE_EQ(far, 2.625);
  // A 3 m cabinet run: the fit needs 0.5 x 3.0 / 0.3657 = 4.10 m, beyond the 3 m range.
  const auto [n2, f2] = view_distance_range(box({0, 0, 0}, {3.0, 0.01, 0.01}), {});
  EXPECT_NEAR(n2, 1.5000 / (240.0 / 525.0 * 0.8), 1e-3);
  EXPECT_DOUBLE_EQ(f2, 3.0);
  EXPECT_GT(n2, f2);
}

// A cabinet with its back to a wall (+y), front facing -y, a handle on its front.
struct Kitchen {
  ViewTarget handle{20, box({0.45, -0.03, 0.70}, {0.55, 0.0, 0.72}), {0, -1, 0}};
  ViewObstacle cabinet{3, box({0, 0, 0}, {1, 0.6, 0.9})};
  ViewObstacle drawer{10, box({0.02, -0.02, 0.55}, {0.98, 0.0, 0.85})};
  ViewObstacle wall{1, box({-2, 0.6, 0}, {3, 0.7, 2.5})};
  ViewPlannerInput input() const {
    ViewPlannerInput in;
    in.targets = {handle};
    in.obstacles = {cabinet, drawer, wall, {20, handle.box}};
    return in;
  }
};

bool inside_any(const Eigen::Vector3d& p, const ViewPlannerInput& in, double margin) {
  for (const ViewObstacle& o : in.obstacles)
    if (Box3::from_min_max(o.box.min.array() - margin, o.box.max.array() + margin).contains(p)) return true;
  return false;
}

TEST(ViewPlanner, FacesTheFrontFromANewDirection) {
  const Kitchen k;
  ViewPlannerInput in = k.input();
  // Never seen: straight on, as near as the sensor allows.
  ViewPlan plan = plan_views(in);
  ASSERT_TRUE(plan.best) << plan.reason;
  EXPECT_NEAR(plan.best->front_alignment, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(plan.best->distance, 0.4);
  EXPECT_EQ(plan.best->look_at, k.handle.box.center());
  EXPECT_LT(plan.best->position.y(), 0.0);
  // Seen head-on already: the best view turns away from that direction, still from the front.
  in.seen_from = {Eigen::Vector3d(0, 1, 0)};
  plan = plan_views(in);
  ASSERT_TRUE(plan.best);
  const Eigen::Vector3d view = (plan.best->look_at - plan.best->position).normalized();
  EXPECT_LT(view.dot(Eigen::Vector3d(0, 1, 0)), std::cos(20.0 * M_PI / 180));
  EXPECT_GT(plan.best->front_alignment, 0.0);
  EXPECT_GT(plan.best->novelty, 0.1);
  for (const ProposedView& v : plan.feasible) {
    EXPECT_FALSE(inside_any(v.position, in, ViewPlannerSettings{}.clearance));
    EXPECT_LT(v.position.y(), 0.6);  // never behind the wall
  }
}

TEST(ViewPlanner, AvoidsAnOccluder) {
  const Kitchen k;
  ViewPlannerInput in = k.input();
  const ViewObstacle kettle{7, box({0.35, -0.55, 0.55}, {0.65, -0.25, 0.85})};  // right in front of the handle
  in.obstacles.push_back(kettle);
  const ViewPlan plan = plan_views(in);
  ASSERT_TRUE(plan.best) << plan.reason;
  for (const ProposedView& v : plan.feasible) {
    EXPECT_FALSE(segment_hits_box(v.position, k.handle.box.center(), kettle.box)) << v.position.transpose();
    EXPECT_GE(v.visible_fraction, 0.75);
  }
  // The level head-on views are the ones the kettle blocks: none of them is offered
  // (head-on from above, looking over it, is).
  for (const ProposedView& v : plan.feasible)
    EXPECT_FALSE(v.front_alignment > 0.999 && std::abs(v.position.z() - v.look_at.z()) < 1e-9) << v.position.transpose();
  EXPECT_TRUE(std::any_of(plan.feasible.begin(), plan.feasible.end(),
                          [](const ProposedView& v) { return v.front_alignment > 0.999; }));
}

TEST(ViewPlanner, RandomRoomsNeverInsideGeometryAndAlwaysInView) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const ViewPlannerSettings s;
  const double half_fov = std::atan(std::min(s.image_width, s.image_height) / 2.0 / s.focal_px);
  int planned = 0;
  for (int room = 0; room < 20; ++room) {
    ViewPlannerInput in;
    const std::vector<Box3> furniture = test::random_room_boxes(rng, 25);
    for (int i = 0; i < 25; ++i) in.obstacles.push_back({100 + i, furniture[static_cast<std::size_t>(i)]});
    const Eigen::Vector3d lo(4 * u(rng), 4 * u(rng), 0.3 + u(rng));
    const ViewTarget t{1, box(lo, lo + Eigen::Vector3d(0.05, 0.08, 0.04)), Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, 0)};
    in.targets = {t};
    in.obstacles.push_back({1, t.box});
    const ViewPlan plan = plan_views(in, s);
    if (!plan.best) {
      EXPECT_FALSE(plan.reason.empty());
      continue;
    }
    ++planned;
    for (const ProposedView& v : plan.feasible) {
      ASSERT_FALSE(inside_any(v.position, in, s.clearance)) << "room " << room;
      const Eigen::Vector3d axis = (v.look_at - v.position).normalized();
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner((c & 1) ? t.box.max.x() : t.box.min.x(), (c & 2) ? t.box.max.y() : t.box.min.y(),
                                     (c & 4) ? t.box.max.z() : t.box.min.z());
        ASSERT_LT(std::acos(std::clamp(axis.dot((corner - v.position).normalized()), -1.0, 1.0)), half_fov)
            << "room " << room << ": a target corner outside the field of view";
      }
      ASSERT_GT(v.front_alignment, 0.0);
    }
  }
  EXPECT_GE(planned, 10);  // most random rooms leave a way to look
}

TEST(ViewPlanner, SaysWhyThereIsNoView) {
  const Kitchen k;
  ViewPlannerInput boxed_in = k.input();
  // Six slabs around the handle, none holding its centre: every line of sight is cut.
  const Box3 h = k.handle.box;
  const double g = 0.05, t = 0.02;
  const Eigen::Vector3d lo = h.min.array() - g, hi = h.max.array() + g;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      Eigen::Vector3d a = lo.array() - t, b = hi.array() + t;
      if (side == 0) b[axis] = lo[axis];
      else a[axis] = hi[axis];
      boxed_in.obstacles.push_back({50 + axis * 2 + side, box(a, b)});
    }
  ViewPlan plan = plan_views(boxed_in);
  EXPECT_FALSE(plan.best);
  EXPECT_NE(plan.reason.find("occluded"), std::string::npos) << plan.reason;

  ViewPlannerInput huge;
  huge.targets = {{1, box({0, 0, 0}, {6, 0.5, 2}), {0, -1, 0}}};
  plan = plan_views(huge);
  EXPECT_FALSE(plan.best);
  EXPECT_NE(plan.reason.find("no distance"), std::string::npos) << plan.reason;

  EXPECT_EQ(plan_views({}).reason, "no target with a box to look at");
}

}  // namespace
}  // namespace fsg
