// Duplicate reconciliation and node existence (docs/method.md): the merge
// evidence and rule, what a merge moves (hand-computed), the spatial hash,
// and the existence posterior's formulas.
#include "engine/edge_posterior.h"
#include "engine/existence.h"
#include "engine/fragment_absorption.h"
#include "engine/reconcile.h"
#include "engine/simplex_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

namespace fsg {
namespace {

// A flat grid of points on the plane y = 0 from x0 to x1, z0 to z1 (1 cm
// spacing unless given: a cloud fused at that voxel).
std::vector<Eigen::Vector3f> sheet(double x0, double x1, double z0, double z1, double spacing = 0.01) {
  std::vector<Eigen::Vector3f> out;
  const int nx = static_cast<int>(std::lround((x1 - x0) / spacing));
  const int nz = static_cast<int>(std::lround((z1 - z0) / spacing));
  for (int i = 0; i <= nx; ++i)
    for (int k = 0; k <= nz; ++k) out.emplace_back(float(x0 + spacing * i), 0.0f, float(z0 + spacing * k));
  return out;
}

MapNode node(NodeId id, Role role, const std::string& label, std::vector<Eigen::Vector3f> points,
             std::vector<FrameIndex> frames) {
  MapNode n;
  n.id = id;
  n.role = role;
  n.label = label;
  n.label_votes[label] = 1.0;
  n.points = std::move(points);
  for (const auto& p : n.points) n.box.extend(p.cast<double>());
  n.frames = std::move(frames);
  n.observations = static_cast<std::int64_t>(n.frames.size());
  return n;
}

double same_label(const std::string& a, const std::string& b) { return a == b ? 1.0 : 0.0; }

// The node's voxel and voxel index as fusion at `fc` leaves them (absorb
// re-voxelises at the coarser of two voxels).
void reindex_at(MapNode& n, const FusionConfig& fc) {
  n.voxel = fc.voxel_size;
  n.reindex();
}

TEST(Reconcile, PointOverlapCountsPointsWithinTheRadius) {
  const auto whole = sheet(0, 0.59, 0, 0.29);  // 60 x 30 points
  const auto right = sheet(0.40, 0.79, 0, 0.29);  // 40 x 30, the left 20 columns on `whole`
  EXPECT_NEAR(point_overlap(right, whole, 0.005, 100000), 20.0 / 40.0, 1e-12);
  // Within 1.5 cm the next column counts too.
  EXPECT_NEAR(point_overlap(right, whole, 0.015, 100000), 21.0 / 40.0, 1e-12);
  EXPECT_NEAR(point_overlap(whole, right, 0.005, 100000), 20.0 / 60.0, 1e-12);
  EXPECT_EQ(point_overlap({}, whole, 0.01, 10), 0.0);
  // Sampling: every k-th point of a, k = size / max_points.
  EXPECT_NEAR(point_overlap(right, whole, 0.005, 600), 20.0 / 40.0, 0.05);
}

// Every sampled point of a against every point of b.
double point_overlap_by_definition(const std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b,
                                   double radius, int max_points) {
  const std::size_t step = std::max<std::size_t>(1, a.size() / static_cast<std::size_t>(max_points));
  const float r2 = static_cast<float>(radius * radius);
  std::size_t tested = 0, near = 0;
  for (std::size_t i = 0; i < a.size(); i += step) {
    ++tested;
    bool found = false;
    for (const auto& q : b) found = found || (a[i] - q).squaredNorm() <= r2;
    near += found;
  }
  return double(near) / double(tested);
}

TEST(Reconcile, PointOverlapEqualsTheDefinitionOnRandomClouds) {
  std::mt19937 rng(17);
  int partial = 0;
  for (int t = 0; t < 200; ++t) {
    std::uniform_real_distribution<float> u(-0.3f, 0.3f);  // both signs: cells on either side of 0
    const auto cloud = [&](std::size_t n, float shift) {
      std::vector<Eigen::Vector3f> out(n);
      for (auto& p : out) p = Eigen::Vector3f(u(rng) + shift, u(rng), u(rng) * 0.2f);
      return out;
    };
    const auto a = cloud(50 + t * 3, 0.0f), b = cloud(300 + t * 5, 0.2f);
    for (double radius : {0.01, 0.03}) {
      const double got = point_overlap(a, b, radius, 400);
      ASSERT_EQ(got, point_overlap_by_definition(a, b, radius, 400)) << "trial " << t << ", radius " << radius;
      partial += got > 0 && got < 1;
    }
  }
  EXPECT_GT(partial, 100);
}

TEST(Reconcile, ASliceInsideTheWholeMergesAndTheRuleNamesItsEvidence) {
  ReconcileConfig c;
  c.growth_quantile = 0;
  c.overlap_radius = 0.015;
  c.max_points = 100000;  // every point, for exact shares
  const MapNode whole = node(1, Role::Carrier, "drawer", sheet(0, 0.59, 0, 0.29), {0, 1, 2});
  const MapNode slice = node(2, Role::Carrier, "drawer", sheet(0.30, 0.59, 0, 0.29), {5, 6});
  const MergeEvidence e = merge_evidence(whole, slice, same_label, c);
  EXPECT_TRUE(e.same_role);
  EXPECT_FALSE(e.covisible);
  EXPECT_EQ(e.label, 1.0);
  EXPECT_NEAR(e.containment, 1.0, 1e-12);  // the smaller node's points all lie on the larger one
  EXPECT_NEAR(e.reverse, 31.0 / 60.0, 1e-12);  // columns 0.29..0.59 of the whole are within 1.5 cm of the slice
  EXPECT_NEAR(e.growth, 1.0, 1e-12);
  EXPECT_TRUE(e.merge);
  // Two siblings side by side: little overlap, the union twice as large.
  const MapNode next = node(3, Role::Carrier, "drawer", sheet(0.61, 1.20, 0, 0.29), {5, 6});
  const MergeEvidence s = merge_evidence(whole, next, same_label, c);
  EXPECT_FALSE(s.merge);
  EXPECT_LT(s.containment, 0.1);
  EXPECT_NEAR(s.growth, 1.20 / 0.59, 1e-3);
}

TEST(Reconcile, TheWholeIsTheLargerNodeEvenWhenACoarserVoxelLeftItFewerPoints) {
  // A 2 m table top seen whole for a while: its cloud outgrew
  // fusion.max_points and was re-voxelised at 2 cm (101 x 16 points). A
  // close-up of its right 0.8 m started a second node, fused at 1 cm (81 x 31
  // points): more points, a third of the surface.
  MapNode whole = node(1, Role::Object, "table", sheet(0, 2.0, 0, 0.30, 0.02), {0, 1, 2});
  whole.voxel = 0.02;
  MapNode slice = node(2, Role::Object, "table", sheet(1.2, 2.0, 0, 0.30), {3, 4});
  slice.voxel = 0.01;
  ASSERT_LT(whole.points.size(), slice.points.size());
  ReconcileConfig c;  // defaults: 2 cm radius, 400 sampled points
  c.growth_quantile = 0;  // full boxes: the union is exactly the whole's
  const MergeEvidence e = merge_evidence(whole, slice, same_label, c);
  // The slice is the smaller node (0.25 m^2 of surface against 0.65 m^2):
  // every point of it lies within 2 cm of the whole's, and the union box is
  // the whole's. Taken by point count, the slice's box was the reference and
  // the union 2.5 times it, so the pair was refused unexamined.
  EXPECT_NEAR(e.containment, 1.0, 1e-12);
  EXPECT_NEAR(e.growth, 1.0, 1e-12);
  EXPECT_TRUE(e.merge);
  EXPECT_TRUE(merge_evidence(slice, whole, same_label, c).merge);  // either order
}

TEST(Reconcile, NodesMatchedInOneFrameAreTwoThingsAndNeverMerge) {
  // Identical geometry and label, but both were matched to detections of frame 6.
  const MapNode a = node(1, Role::Carrier, "drawer", sheet(0, 0.59, 0, 0.29), {0, 6});
  const MapNode b = node(2, Role::Carrier, "drawer", sheet(0, 0.59, 0, 0.29), {6, 9});
  const MergeEvidence e = merge_evidence(a, b, same_label, ReconcileConfig{});
  EXPECT_TRUE(e.covisible);
  EXPECT_FALSE(e.merge);
  EXPECT_EQ(e.containment, 0.0);  // not even looked at
  EXPECT_TRUE(share_a_frame({1, 3, 6}, {2, 6}));
  EXPECT_FALSE(share_a_frame({1, 3, 7}, {2, 6, 8}));
}

TEST(Reconcile, AFrameThatSawOneNodesDetectionInsideTheOthersIsNotCovisibility) {
  // Two nodes of one cabinet run (RedKitchen, realistic profile, seed 4): in
  // frame 6 one took a door detection lying inside the other's run
  // detection, a wrong association, not two things side by side.
  ReconcileConfig c;
  c.max_points = 100000;
  c.overlap_radius = 0.005;  // exact column counts
  MapNode a = node(1, Role::Object, "cabinet", sheet(0, 1.0, 0, 0.6), {2, 6});
  MapNode b = node(2, Role::Object, "cabinet", sheet(0.1, 1.1, 0, 0.6), {6, 9});
  a.frame_boxes = {{2, {0, 0, 600, 400}}, {6, {100, 50, 500, 350}}};
  b.frame_boxes = {{6, {150, 100, 400, 350}}, {9, {0, 0, 600, 400}}};  // frame 6: wholly inside a's
  EXPECT_DOUBLE_EQ(nested_fraction(a.frame_boxes[6], b.frame_boxes[6]), 1.0);
  EXPECT_EQ(shared_frames(a, b, 0.7), SharedFrames::Nested);
  MergeEvidence e = merge_evidence(a, b, same_label, c);
  EXPECT_FALSE(e.covisible);
  EXPECT_TRUE(e.nested);
  EXPECT_NEAR(e.containment, 91.0 / 101.0, 1e-12);  // x 0.1..1.0 of b lies on a
  EXPECT_NEAR(e.reverse, 91.0 / 101.0, 1e-12);
  EXPECT_TRUE(e.merge);
  // 0.75 of b's box inside a's still counts as nested; 0.6 does not.
  b.frame_boxes[6] = {400, 100, 600, 300};  // x 400..500 of 400..600 inside: 0.5 of it
  EXPECT_DOUBLE_EQ(nested_fraction(a.frame_boxes[6], b.frame_boxes[6]), 0.5);
  EXPECT_EQ(shared_frames(a, b, 0.7), SharedFrames::Apart);
  EXPECT_TRUE(merge_evidence(a, b, same_label, c).covisible);
  EXPECT_FALSE(merge_evidence(a, b, same_label, c).merge);
  b.frame_boxes[6] = {350, 100, 550, 300};  // 150 of 200 columns inside: 0.75
  EXPECT_DOUBLE_EQ(nested_fraction(a.frame_boxes[6], b.frame_boxes[6]), 0.75);
  EXPECT_TRUE(merge_evidence(a, b, same_label, c).merge);
  b.frame_boxes[6] = {370, 100, 570, 300};  // 0.65
  EXPECT_FALSE(merge_evidence(a, b, same_label, c).merge);
  // nested_share 0: every shared frame counts (the reference's rule).
  b.frame_boxes[6] = {150, 100, 400, 350};
  c.nested_share = 0;
  EXPECT_TRUE(merge_evidence(a, b, same_label, c).covisible);
  c.nested_share = 0.7;
  // A shared frame without a box (not known) counts as apart.
  b.frame_boxes.erase(6);
  EXPECT_EQ(shared_frames(a, b, 0.7), SharedFrames::Apart);
  EXPECT_EQ(shared_frames(a, node(3, Role::Object, "cabinet", {}, {3, 4}), 0.7), SharedFrames::None);
}

TEST(Reconcile, ADetectionTakenInByAMergeIsNotASightingOfTheSurvivor) {
  // RedKitchen (realistic profile, seed 4, reconcile.stray_quantile 0.01):
  // cabinet run 2 as two nodes, `run` (frames 0-4) and `other` (frames 5-9),
  // never matched in one frame. A false-positive "kettle" detection on the
  // run's left end in frame 7, beside other's detection there, started a
  // node that `run` absorbed on its points (its votes held "cabinet" too).
  // Counted as run's sighting, frame 7 made the two covisible and the run
  // stayed two nodes for good.
  ReconcileConfig c;
  c.max_points = 100000;
  c.overlap_radius = 0.005;  // exact column counts
  FusionConfig fc;  // 5 mm voxels: each 1 cm sheet point its own
  MapNode run = node(1, Role::Object, "cabinet", sheet(0, 1.0, 0, 0.6), {0, 1, 2, 3, 4});
  for (FrameIndex f = 0; f < 5; ++f) run.frame_boxes[f] = {0, 0, 600, 400};
  MapNode other = node(2, Role::Object, "cabinet", sheet(0.2, 1.2, 0, 0.6), {5, 6, 7, 8, 9});
  for (FrameIndex f = 5; f < 10; ++f) other.frame_boxes[f] = {100, 0, 640, 400};
  MapNode stray = node(3, Role::Object, "kettle", sheet(0, 0.1, 0.2, 0.3), {7});
  stray.label_votes["cabinet"] = 0.5;
  stray.frame_boxes[7] = {0, 150, 90, 250};  // beside other's box: 0 of it inside
  ASSERT_EQ(nested_fraction(stray.frame_boxes[7], other.frame_boxes[7]), 0.0);
  // The stray detection lies on the run: a slice inside the whole, merged.
  ASSERT_TRUE(merge_evidence(run, stray, same_label, c).merge);
  // Its own label is not the run's (J 0.455 for WordNet's "kettle" and
  // "kitchen cabinet"): not a view of it. "base cabinet" would be (J 0.9 >= 0.6).
  const auto J = [](const std::string& a, const std::string& b) {
    return a == "base cabinet" || b == "base cabinet" ? 0.9 : 0.455;
  };
  EXPECT_FALSE(views_of_one_thing(run, stray, J, c));
  MapNode base = stray;
  base.label = "base cabinet";
  EXPECT_TRUE(views_of_one_thing(run, base, J, c));
  base.label = "kettle";
  c.sighting_min_label_similarity = 0.45;
  EXPECT_TRUE(views_of_one_thing(run, base, J, c));
  c.sighting_min_label_similarity = 0.6;
  c.count_absorbed_sightings = true;
  EXPECT_TRUE(views_of_one_thing(run, base, J, c));
  c.count_absorbed_sightings = false;
  // Absorbed as a view, its frame-7 box would be run's own sighting: covisible.
  {
    MapNode r = run, o = other;
    for (MapNode* n : {&r, &o, &base}) reindex_at(*n, fc);
    absorb(r, base, fc, /*sightings=*/true);
    EXPECT_EQ(r.frame_boxes.count(7), 1u);
    EXPECT_TRUE(merge_evidence(r, o, same_label, c).covisible);
  }
  for (MapNode* n : {&run, &other, &stray}) reindex_at(*n, fc);
  absorb(run, stray, fc, views_of_one_thing(run, stray, J, c));
  EXPECT_EQ(run.frames, (std::vector<FrameIndex>{0, 1, 2, 3, 4, 7}));
  EXPECT_EQ(run.frame_boxes.count(7), 0u);
  ASSERT_EQ(run.absorbed_boxes.count(7), 1u);
  // Frame 7 shows other's detection and, of run, only the absorbed one: not
  // a shared sighting. The two merge on their points (x 0.2..1.0 of other's
  // 1.2 m on the run's: 81 of 101 columns) and the growth (1.2 / 1.0 m).
  EXPECT_EQ(shared_frames(run, other, c.nested_share), SharedFrames::None);
  MergeEvidence e = merge_evidence(run, other, same_label, c);
  EXPECT_FALSE(e.covisible);
  EXPECT_FALSE(e.nested);
  EXPECT_NEAR(e.containment, 81.0 / 101.0, 1e-12);
  EXPECT_NEAR(e.growth, 1.2, 1e-6);
  EXPECT_TRUE(e.merge);
  // The reference's rule (the survivor takes the absorbed node's history):
  // covisible, two things.
  c.count_absorbed_sightings = true;
  EXPECT_EQ(shared_frames(run, other, c.nested_share, true), SharedFrames::Apart);
  e = merge_evidence(run, other, same_label, c);
  EXPECT_TRUE(e.covisible);
  EXPECT_FALSE(e.merge);
  c.count_absorbed_sightings = false;
  // Its own detection in frame 7 beside other's is a sighting: covisible.
  run.frame_boxes[7] = {0, 100, 120, 300};
  EXPECT_EQ(shared_frames(run, other, c.nested_share), SharedFrames::Apart);
  EXPECT_FALSE(merge_evidence(run, other, same_label, c).merge);
  // ... and when its own box lies inside other's, nested: the absorbed box
  // beside does not widen it (with count_absorbed the union, x 0..320, has
  // 220 of its 320 columns inside other's, 0.69: apart).
  run.frame_boxes[7] = {200, 100, 320, 300};
  EXPECT_EQ(shared_frames(run, other, c.nested_share), SharedFrames::Nested);
  EXPECT_EQ(shared_frames(run, other, c.nested_share, true), SharedFrames::Apart);
}

TEST(Reconcile, ThePointTestsRadiusIsAtLeastTheCoarserCloudsVoxel) {
  // RedKitchen (realistic profile, seeds 5 and 7): cabinet run 2 as two
  // nodes never seen together, the smaller's box inside the larger's, but
  // only 0.49 / 0.52 of the smaller's points within 2 cm of the larger's:
  // the larger had outgrown fusion.max_points and was thinned to 40 mm
  // voxels, one point per 4 cm.
  ReconcileConfig c;
  c.max_points = 100000;
  c.overlap_radius = 0.015;  // under the 2 cm diagonal of a 4 cm grid's cell: no exact ties
  MapNode run = node(1, Role::Object, "cabinet", sheet(0, 1.2, 0, 0.6, 0.04), {0, 1});
  run.voxel = 0.04;
  // A 40 x 40 cm view on the run's surface at 1 cm: its columns and rows lie
  // 0, 1, 2 and 1 cm from the run's (10 of each).
  MapNode view = node(2, Role::Object, "cabinet", sheet(0.30, 0.69, 0.10, 0.49), {2});
  view.voxel = 0.01;
  ASSERT_EQ(view.points.size(), 1600u);
  // Within 1.5 cm of a run point: offsets (0|1|1 cm, 0|1|1 cm), 9 of 16.
  c.overlap_voxels = 0;
  MergeEvidence e = merge_evidence(run, view, same_label, c);
  EXPECT_NEAR(e.containment, 9.0 / 16.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.growth, 1.0);
  EXPECT_FALSE(e.merge);  // 0.5625 < min_containment 0.6
  // At one voxel of the coarser cloud (4 cm) every view point finds one.
  c.overlap_voxels = 1;
  e = merge_evidence(run, view, same_label, c);
  EXPECT_DOUBLE_EQ(e.containment, 1.0);
  EXPECT_TRUE(e.merge);
  // The coarser voxel, not the finer: at the view's 1 cm the radius stays 1.5 cm.
  run.voxel = 0.01;
  view.voxel = 0.005;  // (the run still the larger by surface: 496 x 1 cm^2 against 1600 x 0.25 cm^2)
  EXPECT_NEAR(merge_evidence(run, view, same_label, c).containment, 9.0 / 16.0, 1e-12);
}

TEST(Reconcile, ANestedPairMergesOnlyWhenItIsOneThing) {
  ReconcileConfig c;
  c.max_points = 100000;
  c.overlap_radius = 0.015;
  // A slice of the whole seen nested with it merges on containment, as a
  // pair never seen together does (diagonals 0.347 and 0.657 m: alike) ...
  MapNode whole = node(1, Role::Object, "cabinet", sheet(0, 0.59, 0, 0.29), {0, 6});
  MapNode slice = node(2, Role::Object, "cabinet", sheet(0.40, 0.59, 0, 0.29), {6, 7});
  whole.frame_boxes = {{0, {0, 0, 100, 100}}, {6, {0, 0, 100, 100}}};
  slice.frame_boxes = {{6, {60, 0, 100, 100}}, {7, {0, 0, 100, 100}}};
  MergeEvidence e = merge_evidence(whole, slice, same_label, c);
  EXPECT_TRUE(e.nested);
  EXPECT_NEAR(e.containment, 1.0, 1e-12);
  EXPECT_NEAR(e.reverse, 21.0 / 60.0, 1e-12);
  EXPECT_TRUE(e.merge);
  // ... but a smaller one (diagonal 0.322 m, under half the whole's) is a
  // thing on or in it, though its points lie on the whole's (a mug on a
  // table); never seen together, containment merges it.
  MapNode part = node(5, Role::Object, "cabinet", sheet(0.45, 0.59, 0, 0.29), {6, 7});
  part.frame_boxes = slice.frame_boxes;
  e = merge_evidence(whole, part, same_label, c);
  EXPECT_TRUE(e.nested);
  EXPECT_EQ(e.containment, 0.0);  // not even looked at
  EXPECT_FALSE(e.merge);
  part.frames = {7};
  part.frame_boxes.erase(6);
  EXPECT_TRUE(merge_evidence(whole, part, same_label, c).merge);
  // Top labels: votes that share a label are not enough for a nested pair,
  // and its labels must agree closely (J >= nested_min_label_similarity).
  const auto J = [](const std::string& x, const std::string& y) { return x == y ? 1.0 : 0.55; };
  MapNode mug = node(3, Role::Object, "mug", sheet(0, 0.59, 0, 0.29), {6, 8});
  mug.label_votes = {{"mug", 3.0}, {"cabinet", 1.0}};
  mug.frame_boxes = {{6, {10, 10, 90, 90}}, {8, {0, 0, 100, 100}}};
  whole.frame_boxes[6] = {0, 0, 100, 100};
  e = merge_evidence(whole, mug, J, c);
  EXPECT_TRUE(e.nested);
  EXPECT_EQ(e.label, 1.0);  // "cabinet" holds a quarter of the mug's votes
  EXPECT_FALSE(e.merge);    // but its own label is "mug", J 0.55 < 0.6
  c.nested_min_label_similarity = 0.5;
  EXPECT_TRUE(merge_evidence(whole, mug, J, c).merge);
  c.nested_min_label_similarity = 0.6;
  mug.label = "cabinet";
  EXPECT_TRUE(merge_evidence(whole, mug, J, c).merge);
  // Sizes: a node whose box is under half the other's diagonal is a thing
  // on or in it, even where the points agree (here: 10 points bled 3 m off).
  MapNode bled = node(4, Role::Object, "cabinet", sheet(0, 0.59, 0, 0.29), {6, 9});
  for (int i = 0; i < 10; ++i) bled.points.emplace_back(3.0f + 0.01f * float(i), 0.0f, 0.0f);
  for (const auto& p : bled.points) bled.box.extend(p.cast<double>());
  bled.frame_boxes = {{6, {10, 10, 90, 90}}, {9, {0, 0, 100, 100}}};
  e = merge_evidence(whole, bled, same_label, c);
  EXPECT_TRUE(e.nested);
  EXPECT_FALSE(e.merge);
  c.nested_min_size_ratio = 0.1;
  EXPECT_TRUE(merge_evidence(whole, bled, same_label, c).merge);
}

TEST(Reconcile, QuantileBoxesLeaveOutAFewBledPoints) {
  // The table top 0..1 m x 0..0.3 m (3131 points at 1 cm), and a second view
  // of its left half whose mask bled onto a chair under the table: 10 points
  // 0.6 m below it (RedKitchen seed 4: 98% of the view's points on the
  // table, full union box 2.2 times the table's).
  const MapNode table = node(1, Role::Object, "table", sheet(0, 1.0, 0, 0.3), {0, 1, 2});
  std::vector<Eigen::Vector3f> view = sheet(0, 0.5, 0, 0.3);
  for (int i = 0; i < 10; ++i) view.emplace_back(0.1f + 0.01f * float(i), 0.0f, -0.6f);
  const MapNode half = node(2, Role::Object, "table", view, {5});
  ReconcileConfig c;
  EXPECT_EQ(c.growth_quantile, 0.0);  // the default: full boxes
  c.growth_quantile = 0.01;
  c.max_points = 100000;
  // 10 of 1591 points (0.6%) lie below the 1% quantile (the 16th lowest):
  // the view's box is the half top.
  const Box3 q = quantile_box(half.points, 0.01, 100000);
  EXPECT_NEAR(q.min.z(), 0.0, 1e-6);
  EXPECT_NEAR(q.max.z(), 0.3, 1e-6);
  EXPECT_NEAR(q.min.x(), 0.0, 1e-6);
  EXPECT_NEAR(q.max.x(), 0.5, 1e-6);
  // The table's: its first and last columns (31 points each) are the 1% tails.
  const Box3 t = quantile_box(table.points, 0.01, 100000);
  EXPECT_NEAR(t.min.x(), 0.01, 1e-6);
  EXPECT_NEAR(t.max.x(), 0.99, 1e-6);
  const MergeEvidence e = merge_evidence(table, half, same_label, c);
  EXPECT_NEAR(e.containment, 1581.0 / 1591.0, 1e-12);
  EXPECT_NEAR(e.growth, 0.99 / 0.98, 1e-5);
  EXPECT_TRUE(e.merge);
  // With the full boxes the union is 3 times the table's: refused.
  c.growth_quantile = 0;
  c.stray_quantile = 0;
  const MergeEvidence f = merge_evidence(table, half, same_label, c);
  EXPECT_NEAR(f.growth, 0.9 / 0.3, 1e-6);
  EXPECT_FALSE(f.merge);
  // stray_quantile (0.01 by default): only the smaller node's stray points
  // are left out (its 1% quantile box, the half top), the table's full box
  // is the reference.
  EXPECT_EQ(ReconcileConfig{}.stray_quantile, 0.01);
  c.stray_quantile = 0.01;
  const MergeEvidence g = merge_evidence(table, half, same_label, c);
  EXPECT_NEAR(g.growth, 1.0, 1e-6);
  EXPECT_TRUE(g.merge);
  // Either way round (the smaller node is the one covering less surface).
  EXPECT_TRUE(merge_evidence(half, table, same_label, c).merge);
  // A view that is mostly elsewhere is no stray: 40% of its points 0.6 m
  // below stay in its quantile box, and the growth test refuses it.
  std::vector<Eigen::Vector3f> bled = sheet(0, 0.5, 0, 0.3);
  const std::size_t n_top = bled.size();
  for (std::size_t i = 0; i < n_top * 2 / 3; ++i) bled.emplace_back(0.1f + 0.0005f * float(i % 600), 0.0f, -0.6f);
  const MergeEvidence h = merge_evidence(table, node(3, Role::Object, "table", bled, {6}), same_label, c);
  EXPECT_GT(h.growth, 2.0);
  EXPECT_FALSE(h.merge);
  EXPECT_TRUE(quantile_box({}, 0.01, 10).is_empty());
}

TEST(Reconcile, LabelsRolesAndGrowthGateTheMerge) {
  const ReconcileConfig c;
  MapNode a = node(1, Role::Carrier, "drawer", sheet(0, 0.59, 0, 0.29), {0});
  MapNode b = node(2, Role::Carrier, "door", sheet(0.30, 0.59, 0, 0.29), {1});
  EXPECT_FALSE(merge_evidence(a, b, same_label, c).merge);  // J(drawer, door) = 0 here
  // A node voted "door" once and "drawer" four times can be the drawer.
  b.label_votes = {{"door", 1.0}, {"drawer", 4.0}};
  EXPECT_EQ(label_compatibility(a, b, same_label, 0.2), 1.0);
  b.label_votes = {{"door", 9.0}, {"drawer", 1.0}};  // "drawer" holds 10% < 20% of its votes
  EXPECT_EQ(label_compatibility(a, b, same_label, 0.2), 0.0);
  // Objects never merge with parts; a carrier and a unit may (one part named
  // both ways), on mutual overlap.
  MapNode unit = node(3, Role::Unit, "drawer", sheet(0, 0.59, 0, 0.29), {4});
  EXPECT_TRUE(merge_evidence(a, unit, same_label, c).merge);
  ReconcileConfig same_role_only = c;
  same_role_only.cross_role = false;
  EXPECT_FALSE(merge_evidence(a, unit, same_label, same_role_only).merge);
  MapNode object = node(4, Role::Object, "drawer", sheet(0, 0.59, 0, 0.29), {4});
  EXPECT_FALSE(merge_evidence(a, object, same_label, c).merge);
  EXPECT_FALSE(merge_evidence(a, object, same_label, c).same_role);
}

// Issue 20 item 23: each gate of the rule on its own. A 1 m x 0.2 m sheet
// (the larger node) and a smaller node whose points lie on its right end,
// plus points beyond it that stretch the union box; exact shares (every
// point, radius under the 1 cm spacing).
std::vector<Eigen::Vector3f> with_points_beyond(std::vector<Eigen::Vector3f> on, std::vector<Eigen::Vector3f> beyond) {
  on.insert(on.end(), beyond.begin(), beyond.end());
  return on;
}

TEST(Reconcile, ContainmentMergesOnlyWithinMaxGrowth) {
  ReconcileConfig c;
  c.growth_quantile = 0;  // the full boxes: the line beyond is 15% of the points
  c.stray_quantile = 0;   // (its 1% tails would end it at x = 1.75: still refused)
  c.overlap_radius = 0.005;
  c.max_points = 100000;
  const MapNode large = node(1, Role::Carrier, "drawer", sheet(0, 1.0, 0, 0.2), {0, 1});
  // 441 points on the sheet, a line of 80 beyond it to x = 1.8: growth 1.8.
  const MapNode far = node(2, Role::Carrier, "drawer", with_points_beyond(sheet(0.8, 1.0, 0, 0.2), sheet(1.01, 1.8, 0, 0)), {3});
  const MergeEvidence e = merge_evidence(large, far, same_label, c);
  EXPECT_NEAR(e.containment, 441.0 / 521.0, 1e-12);
  EXPECT_NEAR(e.reverse, 441.0 / 2121.0, 1e-12);
  EXPECT_NEAR(e.growth, 1.8, 1e-6);
  // Contained (0.85 >= 0.6) but the union grows past max_growth (1.5), and
  // not mutual (0.21 < 0.5): no merge, though growth is within max_mutual_growth (2).
  EXPECT_GT(e.growth, c.max_growth);
  EXPECT_LE(e.growth, c.max_mutual_growth);
  EXPECT_FALSE(e.merge);
  // The same with the line ending at x = 1.4: growth 1.4 <= 1.5 merges.
  const MapNode near = node(3, Role::Carrier, "drawer", with_points_beyond(sheet(0.8, 1.0, 0, 0.2), sheet(1.01, 1.4, 0, 0)), {3});
  const MergeEvidence n = merge_evidence(large, near, same_label, c);
  EXPECT_NEAR(n.growth, 1.4, 1e-6);
  EXPECT_NEAR(n.containment, 441.0 / 481.0, 1e-12);
  EXPECT_TRUE(n.merge);
}

TEST(Reconcile, MutualOverlapNeedsBothShares) {
  ReconcileConfig c;
  c.growth_quantile = 0;
  c.overlap_radius = 0.005;
  c.max_points = 100000;
  const MapNode large = node(1, Role::Carrier, "drawer", sheet(0, 1.0, 0, 0.2), {0, 1});
  // Half of its points on the sheet (441 of 861: 0.51 >= min_mutual_overlap,
  // < min_containment), but only 0.21 of the sheet near it: one share is not mutual.
  const MapNode half = node(2, Role::Carrier, "drawer", with_points_beyond(sheet(0.8, 1.0, 0, 0.2), sheet(1.01, 1.2, 0, 0.2)), {3});
  const MergeEvidence e = merge_evidence(large, half, same_label, c);
  EXPECT_NEAR(e.containment, 441.0 / 861.0, 1e-12);
  EXPECT_NEAR(e.reverse, 441.0 / 2121.0, 1e-12);
  EXPECT_NEAR(e.growth, 1.2, 1e-6);
  EXPECT_FALSE(e.merge);
  // Two overlapping partial views of one thing: both shares 56/101, growth 1.45.
  const MapNode other_half = node(3, Role::Carrier, "drawer", sheet(0.45, 1.45, 0, 0.2), {3});
  const MergeEvidence m = merge_evidence(large, other_half, same_label, c);
  EXPECT_NEAR(m.containment, 56.0 / 101.0, 1e-12);
  EXPECT_NEAR(m.reverse, 56.0 / 101.0, 1e-12);
  EXPECT_NEAR(m.growth, 1.45, 1e-6);
  EXPECT_TRUE(m.merge);
}

// Issue 20 item 24: the survivor and the order of a round's merges.
TEST(Reconcile, TheSurvivorHasMoreObservationsThenTheLowerId) {
  MapNode a = node(4, Role::Carrier, "drawer", {}, {1, 2, 3});
  MapNode b = node(2, Role::Carrier, "drawer", {}, {5, 6, 7, 8, 9});
  EXPECT_FALSE(first_survives(a, b));  // 3 < 5 observations
  EXPECT_TRUE(first_survives(b, a));
  b.observations = a.observations;  // a tie: the lower id, 2
  EXPECT_FALSE(first_survives(a, b));
  EXPECT_TRUE(first_survives(b, a));
}

TEST(Reconcile, ARoundMergesTheStrongestPairsFirstThenByIds) {
  std::vector<MergeCandidate> pairs = {{0.9, 3, 4}, {1.5, 5, 6}, {0.9, 1, 7}, {1.5, 2, 9}, {1.2, 8, 10}};
  order_merge_candidates(pairs);
  const std::vector<std::tuple<double, NodeId, NodeId>> expected = {
      {1.5, 2, 9}, {1.5, 5, 6}, {1.2, 8, 10}, {0.9, 1, 7}, {0.9, 3, 4}};
  ASSERT_EQ(pairs.size(), expected.size());
  for (std::size_t i = 0; i < pairs.size(); ++i)
    EXPECT_EQ(std::make_tuple(pairs[i].strength, pairs[i].a, pairs[i].b), expected[i]) << i;
}

TEST(Reconcile, AbsorbMovesPointsVotesCountsFramesHistogramAndExistence) {
  FusionConfig fc;  // 5 mm voxels
  MapNode s = node(1, Role::Carrier, "drawer", {{0, 0, 0}, {0.012f, 0, 0}}, {1, 2});
  s.label_votes = {{"drawer", 1.6}};
  s.score_sum = 1.6;
  s.histogram = {1.0f, 0.0f};
  s.existence = {{1, 2.0}, {2, 2.0}, {3, -1.0}};
  s.first_frame = 1;
  s.last_frame = 2;
  s.reindex();
  MapNode o = node(2, Role::Carrier, "cabinet drawer", {{0.013f, 0, 0}, {0.021f, 0, 0}}, {3, 5});
  o.label_votes = {{"cabinet drawer", 0.9}, {"drawer", 0.5}};
  o.score_sum = 1.4;
  o.histogram = {0.0f, 1.0f};
  o.existence = {{3, 2.5}, {4, -1.5}, {5, 2.5}};
  o.first_frame = 3;
  o.last_frame = 5;
  s.frame_boxes = {{1, {0, 0, 10, 10}}, {3, {5, 5, 20, 12}}};
  o.frame_boxes = {{3, {2, 8, 15, 30}}, {5, {1, 2, 3, 4}}};
  o.absorbed_boxes = {{3, {0, 9, 16, 31}}, {4, {7, 7, 8, 8}}};
  absorb(s, o, fc);
  // The survivor's own boxes stay its own; o's, own and absorbed, are
  // absorbed ones, a frame with several keeping their union.
  EXPECT_EQ(s.frame_boxes, (std::map<FrameIndex, Eigen::Vector4d>{{1, {0, 0, 10, 10}}, {3, {5, 5, 20, 12}}}));
  EXPECT_EQ(s.absorbed_boxes, (std::map<FrameIndex, Eigen::Vector4d>{
                                  {3, {0, 8, 16, 31}}, {4, {7, 7, 8, 8}}, {5, {1, 2, 3, 4}}}));
  // (0.013, 0, 0) falls in the voxel of (0.012, 0, 0) (10..15 mm): 3 points, not 4.
  ASSERT_EQ(s.points.size(), 3u);
  EXPECT_EQ(s.points[2], Eigen::Vector3f(0.021f, 0, 0));
  EXPECT_NEAR(s.centroid.x(), 0.012, 1e-7);  // per-axis median
  EXPECT_EQ(s.label_votes, (std::map<std::string, double>{{"cabinet drawer", 0.9}, {"drawer", 2.1}}));
  EXPECT_EQ(s.label, "drawer");
  EXPECT_DOUBLE_EQ(s.score_sum, 3.0);
  EXPECT_EQ(s.observations, 4);
  EXPECT_EQ(s.frames, (std::vector<FrameIndex>{1, 2, 3, 5}));
  EXPECT_EQ(s.first_frame, 1);
  EXPECT_EQ(s.last_frame, 5);
  // Histogram weighted by observations (2 and 2), normalised.
  EXPECT_NEAR(s.histogram[0], std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(s.histogram[1], std::sqrt(0.5), 1e-6);
  // Frame 3: o's detection wins over s's miss; frame 4 is o's miss.
  EXPECT_EQ(s.existence, (ExistenceEvidence{{1, 2.0}, {2, 2.0}, {3, 2.5}, {4, -1.5}, {5, 2.5}}));
  EXPECT_EQ(o.merged_into, 1);
  EXPECT_FALSE(o.alive());
  EXPECT_TRUE(o.points.empty());
}

TEST(Reconcile, MergedChildDistributionsAddTheirEvidence) {
  EdgeConfig cfg;
  EdgePosterior a, b;
  a.observe_frame({{10, 0.9}});
  a.update(cfg);
  a.observe_frame({{10, 0.8}, {11, 0.6}});
  a.update(cfg);
  b.observe_frame({{11, 0.7}});
  b.update(cfg);
  b.observe_frame({{12, 0.9}});
  b.update(cfg);
  // Expected by hand: L added, counts added, z_prev the mean of the two
  // distributions weighted by their pair observations (3 and 2), one solve.
  auto z_of = [](const EdgePosterior& p, NodeId parent) {
    for (const auto& c : p.candidates())
      if (c.parent == parent) return c.z;
    return 0.0;
  };
  const std::vector<double> L = {logit(0.9) + logit(0.8), logit(0.6) + logit(0.7), logit(0.9), 0.0};
  const std::vector<double> z_prev = {0.6 * z_of(a, 10), 0.6 * z_of(a, 11) + 0.4 * z_of(b, 11), 0.4 * z_of(b, 12),
                                      0.6 * z_of(a, kNoNode) + 0.4 * z_of(b, kNoNode)};
  const SimplexSolution want = solve_entropy_quadratic(L, z_prev);
  a.absorb_child(b, cfg);
  const auto& cs = a.candidates();
  ASSERT_EQ(cs.size(), 4u);
  const std::vector<NodeId> parents = {10, 11, 12, kNoNode};
  const std::vector<std::int64_t> obs = {2, 2, 1, 0}, top1 = {2, 1, 1, 0};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(cs[i].parent, parents[i]);
    EXPECT_NEAR(cs[i].log_odds, L[i], 1e-12);
    EXPECT_EQ(cs[i].observations, obs[i]);
    EXPECT_EQ(cs[i].top1, top1[i]);
    EXPECT_NEAR(cs[i].z, want.z[i], 1e-12);
  }
}

TEST(Reconcile, AMergedParentIsOneCandidateWithTheSumOfBoth) {
  EdgeConfig cfg;
  EdgePosterior p;
  p.observe_frame({{10, 0.7}, {11, 0.6}});
  p.update(cfg);
  p.observe_frame({{11, 0.8}});
  p.update(cfg);
  const auto before = p.candidates();
  ASSERT_EQ(before.size(), 3u);  // 10, 11, null
  ASSERT_TRUE(p.merge_parent(11, 10));
  const auto& after = p.candidates();
  ASSERT_EQ(after.size(), 2u);
  EXPECT_EQ(after[0].parent, 10);
  EXPECT_NEAR(after[0].log_odds, logit(0.7) + logit(0.6) + logit(0.8), 1e-12);
  EXPECT_EQ(after[0].observations, 3);
  EXPECT_EQ(after[0].top1, 2);  // frame 1's best was 10, frame 2's 11
  EXPECT_NEAR(after[0].z, before[0].z + before[1].z, 1e-15);
  EXPECT_NEAR(after[0].log_z, std::log(before[0].z + before[1].z), 1e-12);
  EXPECT_EQ(after[1].parent, kNoNode);
  EXPECT_FALSE(p.merge_parent(13, 10));  // no such candidate
  ASSERT_TRUE(p.merge_parent(10, 14));   // into a parent it did not have: renamed
  EXPECT_EQ(p.candidates()[0].parent, 14);
}

TEST(Reconcile, SpatialHashFindsWhatABruteForceScanFinds) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-3, 3), size(0.01, 0.8);
  SpatialHash hash(0.25);
  std::map<NodeId, Box3> boxes;
  for (NodeId id = 1; id <= 300; ++id) {
    const Eigen::Vector3d lo(pos(rng), pos(rng), pos(rng));
    boxes[id] = Box3::from_min_max(lo, lo + Eigen::Vector3d(size(rng), size(rng), size(rng)));
    hash.set(id, boxes[id]);
  }
  boxes[301] = Box3::from_min_max({-20, -20, -1}, {20, 20, 1});  // larger than kMaxCells cells
  hash.set(301, boxes[301]);
  for (NodeId id = 1; id <= 300; id += 3) {  // move some, drop some
    boxes[id].min.x() += 0.5;
    boxes[id].max.x() += 0.5;
    hash.set(id, boxes[id]);
  }
  for (NodeId id = 2; id <= 300; id += 7) {
    hash.erase(id);
    boxes.erase(id);
  }
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector3d lo(pos(rng), pos(rng), pos(rng));
    const Box3 query = Box3::from_min_max(lo, lo + Eigen::Vector3d(size(rng), size(rng), size(rng)));
    Box3 grown = query;
    grown.min.array() -= 0.02;
    grown.max.array() += 0.02;
    std::vector<NodeId> brute;
    for (const auto& [id, b] : boxes)
      if (boxes_overlap(b, grown)) brute.push_back(id);
    EXPECT_EQ(hash.near(query, 0.02), brute) << "query " << q;
  }
}

TEST(FragmentAbsorption, ANodeInsideALargerOneOfItsLabelNeverSeenWithItIsAFragment) {
  // A TV seen from the front and the back (sheets at y = 0 and y = 0.3), and
  // a second "television" node of an inner surface at y = 0.15 from other
  // frames: its points are 15 cm from the TV's, so the point tests fail, but
  // its box lies inside the TV's.
  std::vector<Eigen::Vector3f> tv = sheet(0, 0.8, 0, 0.5, 0.02);
  for (Eigen::Vector3f p : sheet(0, 0.8, 0, 0.5, 0.02)) tv.emplace_back(p.x(), 0.3f, p.z());
  std::vector<Eigen::Vector3f> inner = sheet(0.1, 0.7, 0, 0.08);
  for (auto& p : inner) p.y() = 0.15f;
  const MapNode large = node(1, Role::Object, "television", tv, {10, 11, 12});
  const MapNode piece = node(2, Role::Object, "television", inner, {3, 24});
  ReconcileConfig c;
  const MergeEvidence e = merge_evidence(large, piece, same_label, c);
  EXPECT_FALSE(e.merge);
  EXPECT_LT(e.containment, 0.01);
  EXPECT_FALSE(fragment_inside(large, piece, e, same_label, c));  // off by default
  c.inside_share = 0.9;
  EXPECT_TRUE(fragment_inside(large, piece, e, same_label, c));
  EXPECT_TRUE(fragment_inside(piece, large, merge_evidence(piece, large, same_label, c), same_label, c));
  // The share: the piece's box (0.6 x 1 mm floor x 0.08) inside the TV's
  // grown by 2 cm; moved 0.4 m to the right, 0.3 of its 0.6 m lie outside.
  EXPECT_DOUBLE_EQ(box_share_inside(piece.box, large.box, 0.02), 1.0);
  std::vector<Eigen::Vector3f> out = inner;
  for (auto& p : out) p.x() += 0.4f;
  const MapNode half_out = node(3, Role::Object, "television", out, {3});
  EXPECT_NEAR(box_share_inside(half_out.box, large.box, 0.02), (0.82 - 0.5) / 0.6, 1e-6);
  EXPECT_FALSE(fragment_inside(large, half_out, merge_evidence(large, half_out, same_label, c), same_label, c));
  // Seen in one frame with the TV: two things.
  const MapNode seen_with = node(4, Role::Object, "television", inner, {3, 11});
  const MergeEvidence covisible = merge_evidence(large, seen_with, same_label, c);
  EXPECT_TRUE(covisible.covisible);
  EXPECT_FALSE(fragment_inside(large, seen_with, covisible, same_label, c));
  // Another label: "monitor" (J 0.5 < 0.9) stays; a label J calls alike (0.95) goes.
  const MapNode monitor = node(5, Role::Object, "monitor", inner, {3});
  const auto half = [](const std::string& a, const std::string& b) { return a == b ? 1.0 : 0.5; };
  const auto close = [](const std::string& a, const std::string& b) { return a == b ? 1.0 : 0.95; };
  EXPECT_FALSE(fragment_inside(large, monitor, merge_evidence(large, monitor, half, c), half, c));
  EXPECT_TRUE(fragment_inside(large, monitor, merge_evidence(large, monitor, close, c), close, c));
  // Units (small parts side by side) never; another role never.
  MapNode unit_large = large, unit_piece = piece;
  unit_large.role = unit_piece.role = Role::Unit;
  EXPECT_FALSE(fragment_inside(unit_large, unit_piece, merge_evidence(unit_large, unit_piece, same_label, c), same_label, c));
  MapNode carrier_piece = piece;
  carrier_piece.role = Role::Carrier;
  EXPECT_FALSE(fragment_inside(large, carrier_piece, merge_evidence(large, carrier_piece, same_label, c), same_label, c));
}

TEST(Existence, MissProbabilityIsTheDetectorsModel) {
  const ExistenceConfig c;  // base 0.04, small 0.5 exp(-a / (0.0015 A)), far 0.3 ramp(2.5, 5), occluded 0.3
  const double A = 320.0 * 240.0;
  EXPECT_NEAR(miss_probability(1e9, 1.0, 0.0, A, c), 0.04, 1e-12);
  EXPECT_NEAR(miss_probability(115.2, 1.0, 0.0, A, c), 0.04 + 0.5 * std::exp(-1.0), 1e-12);
  EXPECT_NEAR(miss_probability(1e9, 3.75, 0.0, A, c), 0.04 + 0.3 * 0.5, 1e-12);
  EXPECT_NEAR(miss_probability(1e9, 1.0, 0.5, A, c), 0.04 + 0.15, 1e-12);
  EXPECT_NEAR(miss_probability(0, 9.0, 1.0, A, c), 0.95, 1e-12);  // clamped to max_miss
  EXPECT_NEAR(detection_evidence(0.04, c), std::log(0.96 / 0.05), 1e-12);
  EXPECT_NEAR(miss_evidence(0.04, c), std::log(0.04 / 0.95), 1e-12);
}

TEST(Existence, PosteriorFromTheFramesThatShouldHaveShownTheNode) {
  ExistenceConfig c;
  ExistenceEvidence e;
  EXPECT_NEAR(existence_probability(e, c), 0.1, 1e-12);  // the prior
  e[0] = detection_evidence(0.04, c);
  e[1] = miss_evidence(0.04, c);
  e[2] = miss_evidence(0.04, c);
  const double L = std::log(0.1 / 0.9) + std::log(0.96 / 0.05) + 2 * std::log(0.04 / 0.95);
  EXPECT_NEAR(existence_probability(e, c), 1 / (1 + std::exp(-L)), 1e-12);
  EXPECT_LT(existence_probability(e, c), c.tentative_below);
  // Which frames count: enough of the node confirmed by depth, over the smallest mask.
  NodeView v;
  v.sampled = 100;
  v.confirmed = 60;
  v.confirmed_area = 20;
  EXPECT_TRUE(should_have_seen(v, c));
  v.confirmed = 40;  // 40% < 50% visible
  EXPECT_FALSE(should_have_seen(v, c));
  v.confirmed = 60;
  v.confirmed_area = 11;  // below 12 pixels
  EXPECT_FALSE(should_have_seen(v, c));
}

TEST(Existence, AFrameExpectsAtMostThePixelsTheNodesOwnMasksShowed) {
  ExistenceConfig c;  // area_from_detections on
  NodeView v;
  v.sampled = 100;
  v.confirmed = 90;
  v.confirmed_area = 130;   // the fused cloud's projection, bled points included
  v.confirmed_depth = 1.3;
  // Mask area x depth^2 of three detected frames: 20 px at 1.2 m, 106 px (a
  // bled mask) at 1.1 m, 19 px at 1.0 m; the median is 28.8 (20 x 1.44), so
  // at 1.3 m the detector shows 28.8 / 1.69 = 17.04 px.
  const std::map<FrameIndex, double> sizes{{0, 20 * 1.44}, {1, 106 * 1.21}, {2, 19.0}};
  EXPECT_NEAR(expected_area(v, sizes, c), 28.8 / 1.69, 1e-9);
  // Of an even count, the lower median (19 of 18.6, 19, 28.8, 128.3).
  std::map<FrameIndex, double> four = sizes;
  four[3] = 11 * 1.69;
  EXPECT_NEAR(expected_area(v, four, c), 19.0 / 1.69, 1e-9);
  // Never more than the projection (a node seen piecewise, now whole in view).
  v.confirmed_area = 10;
  EXPECT_EQ(expected_area(v, sizes, c), 10.0);
  v.confirmed_area = 130;
  // No sizes (a node split off another), no depth, or the rule off: the projection.
  EXPECT_EQ(expected_area(v, {}, c), 130.0);
  NodeView no_depth = v;
  no_depth.confirmed_depth = 0;
  EXPECT_EQ(expected_area(no_depth, sizes, c), 130.0);
  ExistenceConfig off;
  off.area_from_detections = false;
  EXPECT_EQ(expected_area(v, sizes, off), 130.0);
  // The miss it makes (a tenth hidden: + 0.03): p_miss 0.04 + 0.5 exp(-17.04 /
  // 115.2) + 0.03 = 0.501 instead of 0.04 + 0.5 exp(-130 / 115.2) + 0.03 =
  // 0.232, evidence log(p / 0.95) -0.639 instead of -1.411.
  const double A = 320.0 * 240.0;
  EXPECT_NEAR(miss_evidence(miss_probability(expected_area(v, sizes, c), 1.3, 0.1, A, c), c), -0.639, 0.001);
  EXPECT_NEAR(miss_evidence(miss_probability(130, 1.3, 0.1, A, c), c), -1.411, 0.001);
  // Below the detector's smallest mask the frame says nothing.
  const std::map<FrameIndex, double> tiny{{0, 10 * 1.69}};
  EXPECT_TRUE(should_have_seen(v, c));
  EXPECT_FALSE(should_have_seen(v, expected_area(v, tiny, c), c));  // 10 px < 12
}

TEST(Existence, TheScoreIsEvidenceRealVsFalsePositive) {
  ExistenceConfig c;  // real N(0.8, 0.1), false positive N(0.45, 0.15), clamped to [-3, 1]
  const auto llr = [](double s) {
    return (-0.5 * std::pow((s - 0.8) / 0.1, 2) - std::log(0.1)) - (-0.5 * std::pow((s - 0.45) / 0.15, 2) - std::log(0.15));
  };
  EXPECT_NEAR(score_evidence(0.64, c), llr(0.64), 1e-12);  // where the two densities cross
  EXPECT_NEAR(score_evidence(0.64, c), -0.07, 0.01);
  EXPECT_NEAR(score_evidence(0.65, c), 0.17, 0.01);
  EXPECT_NEAR(score_evidence(0.55, c), llr(0.55), 1e-12);
  EXPECT_NEAR(score_evidence(0.55, c), -2.50, 0.01);
  EXPECT_NEAR(score_evidence(0.45, c), -3.0, 1e-12);  // -5.72, clamped at score_evidence_min
  EXPECT_NEAR(score_evidence(0.75, c), 1.0, 1e-12);   // 2.28, clamped at score_evidence_max
  EXPECT_NEAR(score_evidence(1.0, c), 1.0, 1e-12);    // 5.13
  EXPECT_EQ(score_evidence(std::nan(""), c), 0.0);
  c.score_evidence_min = -10;
  c.score_evidence_max = 10;
  EXPECT_NEAR(score_evidence(0.45, c), llr(0.45), 1e-12);
  EXPECT_NEAR(score_evidence(0.75, c), 2.28, 0.01);
  c.score_evidence = false;
  EXPECT_EQ(score_evidence(0.45, c), 0.0);
  // One detection of a large mask at 0.37 (a typical false positive) leaves
  // the node tentative (P 0.10); at 0.8 it is kept (P 0.85, 0.68 without the score).
  ExistenceConfig d;
  EXPECT_NEAR(existence_probability(detection_evidence(0.04, d) + score_evidence(0.37, d), d), 0.096, 0.001);
  EXPECT_NEAR(existence_probability(detection_evidence(0.04, d) + score_evidence(0.8, d), d), 0.853, 0.001);
  EXPECT_NEAR(existence_probability(detection_evidence(0.04, d), d), 0.681, 0.001);
}

}  // namespace
}  // namespace fsg
