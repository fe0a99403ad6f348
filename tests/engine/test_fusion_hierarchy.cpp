#include "engine/edge_remote_targets.h"
#include "engine/hierarchy.h"
#include "engine/node_fusion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <set>

namespace fsg {
namespace {

LiftedMask cloud(const std::vector<Eigen::Vector3f>& pts, std::vector<float> hist = {}) {
  LiftedMask l;
  l.ok = true;
  l.points = pts;
  l.histogram = std::move(hist);
  return l;
}

// Points on a grid over the face x in [x0, x1], z in [z0, z1] at depth y.
std::vector<Eigen::Vector3f> face(double x0, double x1, double z0, double z1, double y, double step = 0.01) {
  std::vector<Eigen::Vector3f> out;
  for (double x = x0; x <= x1 + 1e-9; x += step)
    for (double z = z0; z <= z1 + 1e-9; z += step) out.emplace_back(float(x), float(y), float(z));
  return out;
}

TEST(NodeFusion, VoxelFusionCentroidBoxHistogramAndVotes) {
  FusionConfig c;
  c.voxel_size = 0.01;
  MapNode n = make_node(1, Role::Unit, "handle", 0.8, cloud({{0.001f, 0, 0}, {0.002f, 0, 0}, {0.5f, 0, 0}}, {1, 0}), 3, c);
  EXPECT_EQ(n.points.size(), 2u);  // the first two share a voxel
  fuse(n, "knob", 0.9, cloud({{0.255f, 0, 0}, {0.5f, 0.001f, 0}}, {0, 1}), 5, c);
  EXPECT_EQ(n.points.size(), 3u);  // 0.5 repeats a voxel; 0.255 is new
  EXPECT_NEAR(n.centroid.x(), 0.255, 1e-6);  // median of 0.001, 0.255, 0.5
  EXPECT_NEAR(n.box.max.x(), 0.5, 1e-6);
  // EMA: normalise(0.7 (1, 0) + 0.3 (0, 1)) = (0.7, 0.3) / 0.7616
  EXPECT_NEAR(n.histogram[0], 0.7 / std::sqrt(0.58), 1e-6);
  EXPECT_NEAR(n.histogram[1], 0.3 / std::sqrt(0.58), 1e-6);
  EXPECT_EQ(n.label, "knob");  // 0.9 > 0.8
  fuse(n, "handle", 0.5, cloud({{0.001f, 0, 0}}), 6, c);
  EXPECT_EQ(n.label, "handle");  // 1.3 > 0.9
  EXPECT_EQ(n.observations, 3);
  EXPECT_EQ(n.first_frame, 3);
  EXPECT_EQ(n.last_frame, 6);
  EXPECT_NEAR(n.score(), (0.8 + 0.9 + 0.5) / 3, 1e-12);
}

TEST(NodeFusion, CapDoublesTheVoxel) {
  FusionConfig c;
  c.voxel_size = 0.01;
  c.max_points = 50;
  const MapNode n = make_node(1, Role::Object, "box", 1, cloud(face(0, 0.1, 0, 0.1, 0)), 0, c);  // 121 points
  EXPECT_LE(n.points.size(), 50u);
  EXPECT_DOUBLE_EQ(n.voxel, 0.02);
}

TEST(NodeFusion, VoxelKeySetInsertsEachKeyOnce) {
  VoxelKeySet set;
  std::set<std::uint64_t> reference;
  std::mt19937_64 rng(5);
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t k = i % 3 == 0 ? rng() % 512 : rng() >> 1;  // repeats among the small keys; 63-bit keys
    ASSERT_EQ(set.insert(k), reference.insert(k).second) << "key " << k;
  }
  for (std::uint64_t k : {std::uint64_t{0}, (std::uint64_t{1} << 63) - 1}) {  // the smallest and largest keys
    ASSERT_EQ(set.insert(k), reference.insert(k).second);
    EXPECT_FALSE(set.insert(k));
  }
  EXPECT_EQ(set.size(), reference.size());
  set.clear();
  EXPECT_EQ(set.size(), 0u);
  EXPECT_TRUE(set.insert(42));
  set.release();
  EXPECT_TRUE(set.insert(42));
}

// Fusion updates the centroid and box after appended points without a full
// pass; they must equal the full recomputation (a node rebuilt from its
// points) after every step, also across a cap's re-voxelisation.
TEST(NodeFusion, IncrementalGeometryEqualsTheFullRecomputation) {
  FusionConfig c;
  c.voxel_size = 0.01;
  c.max_points = 900;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.f, 0.4f);
  MapNode n;
  for (int frame = 0; frame < 30; ++frame) {
    std::vector<Eigen::Vector3f> pts(frame % 5 == 4 ? 0 : 150);  // some frames add nothing new
    for (auto& p : pts) p = Eigen::Vector3f(u(rng), u(rng) * 0.5f, u(rng) + 1.f);
    if (frame % 5 == 4 && !n.points.empty()) pts.assign(n.points.begin(), n.points.begin() + 10);
    if (frame == 0) n = make_node(1, Role::Object, "box", 1, cloud(pts), frame, c);
    else fuse(n, "box", 1, cloud(pts), frame, c);
    Box3 box;
    for (const auto& p : n.points) box.extend(p.cast<double>());
    ASSERT_EQ(n.centroid, median_point(n.points)) << "frame " << frame;
    ASSERT_EQ(n.box.min, box.min) << "frame " << frame;
    ASSERT_EQ(n.box.max, box.max) << "frame " << frame;
  }
  EXPECT_GT(n.voxel, c.voxel_size);  // the cap re-voxelised on the way
}

TEST(Hierarchy, ScoreFormula) {
  const HierarchyConfig c;
  // 0.30 * 1 + 0.30 * exp(-0.03 / 0.03) + 0.40 * 0.5
  EXPECT_NEAR(hierarchy_score(1.0, 0.03, 0.5, c), 0.3 + 0.3 * std::exp(-1.0) + 0.2, 1e-12);
}

TEST(Hierarchy, CabinetWithTwoDrawersAndTwoHandles) {
  FusionConfig fc;
  fc.voxel_size = 0.001;
  const MapNode cabinet = make_node(1, Role::Object, "cabinet", 0.9, cloud(face(0, 0.8, 0, 0.8, 0.01, 0.02)), 0, fc);
  const MapNode top = make_node(2, Role::Carrier, "drawer", 0.9, cloud(face(0.05, 0.75, 0.45, 0.75, 0.0)), 0, fc);
  const MapNode bottom = make_node(3, Role::Carrier, "drawer", 0.9, cloud(face(0.05, 0.75, 0.05, 0.35, 0.0)), 0, fc);
  MapNode h_top = make_node(4, Role::Unit, "handle", 0.9, cloud(face(0.3, 0.5, 0.58, 0.62, -0.03)), 0, fc);
  MapNode h_bottom = make_node(5, Role::Unit, "handle", 0.9, cloud(face(0.3, 0.5, 0.18, 0.22, -0.03)), 0, fc);
  for (int i = 0; i < 3; ++i) fuse(h_top, "handle", 0.9, cloud({}), i + 1, fc);  // 4 observations
  EXPECT_NEAR(nearest_point_distance(top.points, h_top.points, 800), 0.03, 1e-6);
  // Every fine node's chosen parent is the cabinet (stage 3's output).
  const std::vector<HierarchyInput> fine = {{&top, 1}, {&bottom, 1}, {&h_top, 1}, {&h_bottom, 1}};
  const std::map<NodeId, const MapNode*> objects = {{1, &cabinet}};
  const std::map<std::pair<NodeId, NodeId>, std::int64_t> support = {{{2, 4}, 3}};  // top drawer held h_top in 3 of 4 frames
  HierarchyConfig reference;  // the reference's argmax, no minimum score
  reference.min_score = 0;
  const auto choices = shape_hierarchy(fine, objects, support, InteractabilityMap::default_map(), reference);
  ASSERT_EQ(choices.size(), 2u);
  EXPECT_EQ(choices[0].unit, 4);
  EXPECT_EQ(choices[0].carrier, 2);
  EXPECT_NEAR(choices[0].score, 0.3 + 0.3 * std::exp(-1.0) + 0.4 * 0.75, 1e-6);
  EXPECT_EQ(choices[1].unit, 5);
  EXPECT_EQ(choices[1].carrier, 3);
  EXPECT_NEAR(choices[1].score, 0.3 + 0.3 * std::exp(-1.0), 1e-6);
  // The default minimum score 0.65 asks for 2D support: the bottom handle, 3
  // cm off its drawer with none (0.41), stays on the cabinet; the top one
  // (0.71) moves. With support in 2 of 4 frames (0.61) it would stay too.
  const auto strict = shape_hierarchy(fine, objects, support, InteractabilityMap::default_map(), HierarchyConfig{});
  ASSERT_EQ(strict.size(), 1u);
  EXPECT_EQ(strict[0].unit, 4);
  EXPECT_EQ(strict[0].carrier, 2);
  // Moved 10 cm off the drawer, a handle is beyond the 0.08 m gate and stays on the cabinet.
  const MapNode far = make_node(6, Role::Unit, "handle", 0.9, cloud(face(0.3, 0.5, 0.58, 0.62, -0.13)), 0, fc);
  EXPECT_TRUE(shape_hierarchy({{&top, 1}, {&far, 1}}, objects, {}, InteractabilityMap::default_map(), HierarchyConfig{}).empty());
  // A cap is no drawer's unit (C_prior = 0): no carrier for it.
  const MapNode cap = make_node(7, Role::Unit, "cap", 0.9, cloud(face(0.3, 0.5, 0.58, 0.62, -0.03)), 0, fc);
  const MapNode jar = make_node(8, Role::Object, "jar", 0.9, cloud(face(0, 0.8, 0, 0.8, 0.01, 0.02)), 0, fc);
  const MapNode lid = make_node(9, Role::Carrier, "drawer", 0.9, cloud(face(0.05, 0.75, 0.45, 0.75, 0.0)), 0, fc);
  EXPECT_TRUE(shape_hierarchy({{&lid, 8}, {&cap, 8}}, {{8, &jar}}, {}, InteractabilityMap::default_map(), HierarchyConfig{}).empty());
}

TEST(Hierarchy, AUnitWithoutCandidateParentsTakesACarrierItLayInside) {
  // The handles were never detected with their cabinet in one frame, so
  // stage 3 gave them no parent. The top one lay inside the top drawer's
  // mask in 3 of its 4 frames: it takes that drawer by stage 4's score,
  // 0.30 + 0.30 exp(-1) + 0.40 * 3/4 = 0.71 >= 0.65. The bottom one, 3 cm
  // from its drawer but never inside it in 2D, takes nothing (support is
  // what an orphan needs: without it no carrier is even considered).
  FusionConfig fc;
  fc.voxel_size = 0.001;
  const MapNode top = make_node(2, Role::Carrier, "drawer", 0.9, cloud(face(0.05, 0.75, 0.45, 0.75, 0.0)), 0, fc);
  const MapNode bottom = make_node(3, Role::Carrier, "drawer", 0.9, cloud(face(0.05, 0.75, 0.05, 0.35, 0.0)), 0, fc);
  MapNode h_top = make_node(4, Role::Unit, "handle", 0.9, cloud(face(0.3, 0.5, 0.58, 0.62, -0.03)), 0, fc);
  const MapNode h_bottom = make_node(5, Role::Unit, "handle", 0.9, cloud(face(0.3, 0.5, 0.18, 0.22, -0.03)), 0, fc);
  for (int i = 0; i < 3; ++i) fuse(h_top, "handle", 0.9, cloud({}), i + 1, fc);  // 4 observations
  const std::map<NodeId, const MapNode*> carriers = {{2, &top}, {3, &bottom}};
  std::map<std::pair<NodeId, NodeId>, std::int64_t> support = {{{2, 4}, 3}};
  const auto map = InteractabilityMap::default_map();
  auto choices = carriers_for_orphans({&h_top, &h_bottom}, carriers, support, map, HierarchyConfig{});
  ASSERT_EQ(choices.size(), 1u);
  EXPECT_EQ(choices[0].unit, 4);
  EXPECT_EQ(choices[0].carrier, 2);
  EXPECT_NEAR(choices[0].score, 0.3 + 0.3 * std::exp(-1.0) + 0.4 * 0.75, 1e-6);
  // Support in 2 of 4 frames scores 0.61 < 0.65: no edge.
  support[{2, 4}] = 2;
  EXPECT_TRUE(carriers_for_orphans({&h_top}, carriers, support, map, HierarchyConfig{}).empty());
  // A carrier that may not take units (not in `carriers`: tentative) gives none.
  support[{2, 4}] = 4;
  EXPECT_TRUE(carriers_for_orphans({&h_top}, {{3, &bottom}}, support, map, HierarchyConfig{}).empty());
  EXPECT_EQ(carriers_for_orphans({&h_top}, carriers, support, map, HierarchyConfig{}).size(), 1u);
}

TEST(Hierarchy, MinScoreIsMetAtEqualityAndAPartWordCarrierIsWhatItNames) {
  // A knob on a lid, touching it, inside its mask in 3 of 6 frames, of an
  // object the map does not know (so any carrier type is feasible for it).
  // A carrier type the map does not describe ("hatch", C_prior 0.5) scores
  // 0.15 + 0.30 + 0.40 * 0.5 = 0.65, the documented minimum (docs/method.md:
  // half the frames for an undescribed type), which the floating-point sum
  // misses by an ulp: met at equality. "cover" is a part word naming a lid,
  // which lists knobs: C_prior 1, 0.80.
  FusionConfig fc;
  fc.voxel_size = 0.001;
  const MapNode kettle = make_node(1, Role::Object, "samovar", 0.9, cloud(face(0, 0.2, 0, 0.25, 0.01, 0.02)), 0, fc);
  ASSERT_FALSE(InteractabilityMap::default_map().knows_object("samovar"));
  MapNode knob = make_node(3, Role::Unit, "round knob", 0.9, cloud(face(0.09, 0.11, 0.25, 0.27, 0.0)), 0, fc);
  for (int i = 0; i < 5; ++i) fuse(knob, "round knob", 0.9, cloud({}), i + 1, fc);  // 6 observations
  const std::map<NodeId, const MapNode*> objects = {{1, &kettle}};
  const std::map<std::pair<NodeId, NodeId>, std::int64_t> support = {{{2, 3}, 3}};
  const auto& map = InteractabilityMap::default_map();
  for (const char* label : {"hatch", "cover"}) {
    const MapNode lid = make_node(2, Role::Carrier, label, 0.9, cloud(face(0.0, 0.2, 0.24, 0.25, 0.0)), 0, fc);
    const auto choices = shape_hierarchy({{&lid, 1}, {&knob, 1}}, objects, support, map, HierarchyConfig{});
    ASSERT_EQ(choices.size(), 1u) << label;
    EXPECT_EQ(choices[0].carrier, 2);
    EXPECT_NEAR(choices[0].score, std::string(label) == "cover" ? 0.8 : 0.65, 1e-9) << label;
  }
  // One frame fewer inside the undescribed type (0.58): the knob stays on the object.
  const MapNode hatch = make_node(2, Role::Carrier, "hatch", 0.9, cloud(face(0.0, 0.2, 0.24, 0.25, 0.0)), 0, fc);
  EXPECT_TRUE(shape_hierarchy({{&hatch, 1}, {&knob, 1}}, objects, {{{2, 3}, 2}}, map, HierarchyConfig{}).empty());
}

TEST(Hierarchy, AUnitTakesTheCarrierThatHeldItUnderAnotherObjectNode) {
  // One cabinet stored as two object nodes (a fragment, or two synonyms):
  // stage 3 chose #1 for the drawer and #10 for its handle. The handle lay
  // inside the drawer's mask in 3 of its 4 frames, so with
  // supported_carriers it takes the drawer (0.30 + 0.30 exp(-1) + 0.40 *
  // 3/4 = 0.71), as if both hung under one object; without it, stage 4 only
  // looks under #10, which has no carrier, and the handle stays there.
  FusionConfig fc;
  fc.voxel_size = 0.001;
  const MapNode cabinet = make_node(1, Role::Object, "cabinet", 0.9, cloud(face(0, 0.8, 0, 0.8, 0.01, 0.02)), 0, fc);
  const MapNode fragment = make_node(10, Role::Object, "base cabinet", 0.9, cloud(face(0, 0.4, 0, 0.8, 0.01, 0.02)), 0, fc);
  const MapNode drawer = make_node(2, Role::Carrier, "drawer", 0.9, cloud(face(0.05, 0.75, 0.45, 0.75, 0.0)), 0, fc);
  const MapNode other = make_node(3, Role::Carrier, "drawer", 0.9, cloud(face(0.05, 0.75, 0.05, 0.35, 0.0)), 0, fc);
  MapNode handle = make_node(4, Role::Unit, "handle", 0.9, cloud(face(0.3, 0.5, 0.58, 0.62, -0.03)), 0, fc);
  for (int i = 0; i < 3; ++i) fuse(handle, "handle", 0.9, cloud({}), i + 1, fc);  // 4 observations
  const std::vector<HierarchyInput> fine = {{&drawer, 1}, {&other, 1}, {&handle, 10}};
  const std::map<NodeId, const MapNode*> objects = {{1, &cabinet}, {10, &fragment}};
  std::map<std::pair<NodeId, NodeId>, std::int64_t> support = {{{2, 4}, 3}};
  const std::map<NodeId, const MapNode*> pool = {{2, &drawer}, {3, &other}};
  const auto& map = InteractabilityMap::default_map();
  auto choices = shape_hierarchy(fine, objects, support, map, HierarchyConfig{}, pool);
  ASSERT_EQ(choices.size(), 1u);
  EXPECT_EQ(choices[0].unit, 4);
  EXPECT_EQ(choices[0].carrier, 2);
  EXPECT_NEAR(choices[0].score, 0.3 + 0.3 * std::exp(-1.0) + 0.4 * 0.75, 1e-6);
  HierarchyConfig off;
  off.supported_carriers = false;
  EXPECT_TRUE(shape_hierarchy(fine, objects, support, map, off, pool).empty());
  // A carrier of another object that never held it in 2D is no option: the
  // bottom drawer, 3 cm off a handle placed beside it, gives nothing.
  const MapNode low = make_node(5, Role::Unit, "handle", 0.9, cloud(face(0.3, 0.5, 0.18, 0.22, -0.03)), 0, fc);
  EXPECT_TRUE(shape_hierarchy({{&drawer, 1}, {&other, 1}, {&low, 10}}, objects, support, map, HierarchyConfig{}, pool).empty());
  // Nor is a held carrier outside the pool (tentative), nor one whose score
  // stays below min_score (support in 2 of 4 frames: 0.61).
  EXPECT_TRUE(shape_hierarchy(fine, objects, support, map, HierarchyConfig{}, {{3, &other}}).empty());
  support[{2, 4}] = 2;
  EXPECT_TRUE(shape_hierarchy(fine, objects, support, map, HierarchyConfig{}, pool).empty());
}

}  // namespace
}  // namespace fsg

namespace fsg {
namespace {

TEST(Hierarchy, APartWithNoParentTakesTheSmallestObjectHoldingIt) {
  // A nightstand (0.6 x 0.4 x 0.6 m, front face at y = 0) inside a radiator
  // (the map lists knobs and valves for it, no handles), both inside a
  // room-size "armoire" the map does not know. No stage gave these parts an edge.
  FusionConfig fc;
  fc.voxel_size = 0.001;
  std::vector<Eigen::Vector3f> box_pts = face(0, 0.6, 0, 0.6, 0.0, 0.02);
  for (const auto& p : face(0, 0.6, 0, 0.6, 0.4, 0.02)) box_pts.push_back(p);
  const MapNode nightstand = make_node(1, Role::Object, "nightstand", 0.9, cloud(box_pts), 0, fc);
  std::vector<Eigen::Vector3f> big = face(-1, 2, -0.1, 2, -0.5, 0.1);
  for (const auto& p : face(-1, 2, -0.1, 2, 1.0, 0.1)) big.push_back(p);
  const MapNode armoire = make_node(2, Role::Object, "armoire", 0.9, cloud(big), 0, fc);
  std::vector<Eigen::Vector3f> mid = face(-0.5, 1, -0.1, 1, -0.3, 0.05);
  for (const auto& p : face(-0.5, 1, -0.1, 1, 0.5, 0.05)) mid.push_back(p);
  const MapNode radiator = make_node(3, Role::Object, "radiator", 0.9, cloud(mid), 0, fc);
  ASSERT_FALSE(InteractabilityMap::default_map().knows_object("armoire"));
  // Standing 3 cm proud of the front (inside the 5 cm margin): share 1.
  const MapNode handle = make_node(10, Role::Unit, "handle", 0.9, cloud(face(0.2, 0.4, 0.5, 0.54, -0.03)), 0, fc);
  // 8 cm proud: outside the nightstand's grown box, inside the armoire's.
  const MapNode knob = make_node(11, Role::Unit, "knob", 0.9, cloud(face(0.2, 0.22, 0.2, 0.22, -0.08)), 0, fc);
  // x from 0.5 to 0.7: 16 of its 21 columns lie within x <= 0.65 (0.76 < 0.9).
  const MapNode over = make_node(12, Role::Unit, "handle", 0.9, cloud(face(0.5, 0.7, 0.3, 0.3, -0.01)), 0, fc);
  // A carrier takes the smallest object whose type lists it (any for the armoire).
  const MapNode door = make_node(13, Role::Carrier, "door", 0.9, cloud(face(0.0, 0.3, 0.05, 0.55, -0.01)), 0, fc);
  const std::map<NodeId, const MapNode*> objects = {{1, &nightstand}, {2, &armoire}, {3, &radiator}};
  const auto& map = InteractabilityMap::default_map();
  HierarchyConfig hc;
  const auto choices = containers_for_orphans({&handle, &knob, &over, &door}, objects, map, hc);
  std::map<NodeId, ContainerChoice> by_child;
  for (const auto& ch : choices) by_child[ch.child] = ch;
  ASSERT_EQ(by_child.size(), 4u);
  EXPECT_EQ(by_child[10].object, 1);
  EXPECT_EQ(by_child[10].share, 1.0);
  EXPECT_EQ(by_child[11].object, 3) << "the smallest box holding it of a type that lists knobs";
  EXPECT_EQ(by_child[12].object, 2) << "the radiator is never a handle's object: the map lists none";
  EXPECT_EQ(by_child[13].object, 1);
  EXPECT_NEAR(share_inside(over.points, nightstand.box, 0.05, 800), 16.0 / 21.0, 1e-9);
  // Without the armoire: the overhanging handle has no object.
  const auto two = containers_for_orphans({&handle, &knob, &over}, {{1, &nightstand}, {3, &radiator}}, map, hc);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].child, 10);
  EXPECT_EQ(two[1].child, 11);
  // A share of 0.75 lets the overhanging handle in.
  hc.container_share = 0.75;
  EXPECT_EQ(containers_for_orphans({&over}, {{1, &nightstand}, {3, &radiator}}, map, hc).at(0).object, 1);
  // A 10 cm margin puts the knob in the nightstand's box, the smaller one.
  hc.container_share = 0.9;
  hc.container_margin = 0.1;
  EXPECT_EQ(containers_for_orphans({&knob}, {{1, &nightstand}, {3, &radiator}}, map, hc).at(0).object, 1);
}

TEST(Hierarchy, APartsObjectMustHoldItElseACandidateThatDoesTakesItsPlace) {
  // Two cabinets side by side, x 0-0.6 (#1) and 0.6-1.4 (#2), the drawer of
  // the first at x 0.055-0.555. Stage 3 chose #2 (one frame at s_2D 0.99, L
  // 4.6, against two frames for #1, L 3.26): #2's box grown by 5 cm reaches
  // x 0.55, so it holds only the drawer's rightmost column (1 of 51 < 0.9):
  // #1, which holds all of it, takes its place. #3, a third candidate that
  // holds it too but with L <= 0 (the front end said no), is never taken.
  FusionConfig fc;
  fc.voxel_size = 0.001;
  const auto cabinet = [&](NodeId id, double x0, double x1) {
    std::vector<Eigen::Vector3f> pts = face(x0, x1, 0, 0.8, 0.0, 0.02);
    for (const auto& p : face(x0, x1, 0, 0.8, 0.5, 0.02)) pts.push_back(p);
    return make_node(id, Role::Object, "cabinet", 0.9, cloud(pts), 0, fc);
  };
  const MapNode left = cabinet(1, 0, 0.6), right = cabinet(2, 0.6, 1.4), wide = cabinet(3, -0.2, 1.4);
  const MapNode drawer = make_node(10, Role::Carrier, "drawer", 0.9, cloud(face(0.055, 0.555, 0.5, 0.7, -0.01)), 0, fc);
  std::vector<CandidateState> cands(3);
  cands[0].parent = 2;
  cands[0].log_odds = 4.6;
  cands[0].observations = cands[0].top1 = 1;
  cands[0].log_z = std::log(0.529);
  cands[1].parent = 1;
  cands[1].log_odds = 3.26;
  cands[1].observations = cands[1].top1 = 2;
  cands[1].log_z = std::log(0.4);
  cands[2].parent = 3;
  cands[2].log_odds = -1.0;
  cands[2].log_z = std::log(0.01);
  const std::map<NodeId, const MapNode*> nodes = {{1, &left}, {2, &right}, {3, &wide}};
  const auto eligible = [&](NodeId id) { return nodes.at(id); };
  HierarchyConfig hc;
  EXPECT_NEAR(share_inside(drawer.points, right.box, hc.container_margin, hc.max_points), 1.0 / 51.0, 1e-9);
  EXPECT_FALSE(holds(right, drawer, hc));
  EXPECT_TRUE(holds(wide, drawer, hc));
  const CandidateState* c = holding_candidate(drawer, right, cands, eligible, false, hc);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->parent, 1);
  // The chosen object holds it: nothing changes.
  EXPECT_EQ(holding_candidate(drawer, left, cands, eligible, false, hc), nullptr);
  // #1 tentative (not eligible): no other candidate with L > 0 holds it.
  EXPECT_EQ(holding_candidate(drawer, right, cands, [&](NodeId id) { return id == 1 ? nullptr : nodes.at(id); },
                              false, hc),
            nullptr);
  // #3 with L > 0 and the larger Λ: it is taken; by the top-1 count (No-GO-Count), #1 (2 > 0).
  cands[2].log_odds = 6.0;
  cands[2].log_z = std::log(0.05);
  EXPECT_EQ(holding_candidate(drawer, right, cands, eligible, false, hc)->parent, 3);
  EXPECT_EQ(holding_candidate(drawer, right, cands, eligible, true, hc)->parent, 1);
}

TEST(EdgeRemoteTargets, ARemoteOperatesTheSceneOnlyObjectItMayOperate) {
  // The map lets a remote operate televisions and fans, a switch lights.
  FusionConfig fc;
  const auto at = [&](NodeId id, Role role, const char* label, double x) {
    return make_node(id, role, label, 0.9, cloud(face(x, x + 0.1, 0, 0.1, 0.0)), 0, fc);
  };
  const MapNode tv = at(1, Role::Object, "television", 0), bed = at(2, Role::Object, "bed", 1);
  const MapNode lamp = at(3, Role::Object, "lamp", 2), light = at(4, Role::Object, "ceiling light", 3);
  const MapNode remote = at(10, Role::Unit, "tv remote", 4), sw = at(11, Role::Unit, "light switch", 5);
  const MapNode knob = at(12, Role::Unit, "knob", 6);
  const auto& map = InteractabilityMap::default_map();
  const std::vector<const MapNode*> units = {&remote, &sw, &knob};
  // One television: the remote's target. Two lights: the switch gets none.
  // A knob is no remote.
  auto t = sole_remote_targets(units, {{1, &tv}, {2, &bed}, {3, &lamp}, {4, &light}}, map);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].unit, 10);
  EXPECT_EQ(t[0].target, 1);
  // Without the ceiling light the lamp is the switch's only target.
  t = sole_remote_targets(units, {{1, &tv}, {2, &bed}, {3, &lamp}}, map);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[1].unit, 11);
  EXPECT_EQ(t[1].target, 3);
  // A fan besides the television: two things the remote may operate, none chosen.
  const MapNode fan = at(5, Role::Object, "fan", 7);
  EXPECT_TRUE(sole_remote_targets({&remote}, {{1, &tv}, {5, &fan}}, map).empty());
  EXPECT_TRUE(sole_remote_targets({&remote}, {{2, &bed}}, map).empty());
  // A second, less observed node of the television's lower edge, inside its
  // box (x 0 or 0.5 to 0.1 wider, within the TV's 0 to 1): one thing, the
  // target the more observed node. At x 0.97 only 0.3 of its box lies
  // inside the TV's (< kNestedTargetShare 0.5): two things, no target.
  MapNode tv_main = make_node(6, Role::Object, "television", 0.9,
                              cloud(face(0, 1, 0, 0.6, 0.0, 0.02)), 0, fc);
  for (const auto& p : face(0, 1, 0, 0.6, 0.1, 0.02)) tv_main.points.push_back(p);
  tv_main.box.extend(Eigen::Vector3d(1, 0.1, 0.6));
  fuse(tv_main, "television", 0.9, cloud({}), 1, fc);  // 2 observations
  for (const double x : {0.0, 0.5, 0.97}) {
    MapNode edge = make_node(7, Role::Object, "tv", 0.9, cloud(face(x, x + 0.1, 0, 0.05, 0.0)), 0, fc);
    edge.box.extend(Eigen::Vector3d(x + 0.1, 0.1, 0.05));
    const auto r = sole_remote_targets({&remote}, {{6, &tv_main}, {7, &edge}}, map);
    if (x > 0.9) {
      EXPECT_TRUE(r.empty()) << "most of the second node's box outside the first: two things";
    } else {
      ASSERT_EQ(r.size(), 1u) << x;
      EXPECT_EQ(r[0].target, 6) << x;
    }
  }
}

TEST(NodeFusion, LabelVotesOfOneMapEntryArePooledAndAKnownLabelWins) {
  const InteractabilityMap& map = InteractabilityMap::default_map();
  const auto key = [&](const std::string& l) { return map.key_of(l, Role::Carrier); };
  // "panel" (not in the map) has the most votes, but "control panel" and
  // "oven control panel" are one entry, 1.0 + 0.9 > 1.2.
  const std::map<std::string, double> votes = {{"panel", 1.2}, {"control panel", 0.9}, {"oven control panel", 1.0}};
  EXPECT_EQ(choose_label(votes, key, 0.25), "oven control panel");
  EXPECT_EQ(choose_label(votes, {}, 0.25), "panel");  // without a map: the top vote
  // A lid seen as "cover" (unknown) more often than as "lid": the known label
  // wins while it holds at least a quarter of the votes.
  EXPECT_EQ(choose_label({{"cover", 2.0}, {"lid", 1.0}}, key, 0.25), "lid");
  EXPECT_EQ(choose_label({{"cover", 4.0}, {"lid", 1.0}}, key, 0.25), "cover");
  EXPECT_EQ(choose_label({{"door", 1.0}, {"drawer", 1.0}}, key, 0.25), "door");  // ties: alphabetical
  EXPECT_EQ(map.key_of("kitchen drawer", Role::Carrier), "drawer");
  EXPECT_EQ(map.key_of("cover", Role::Carrier), "");
}

// One thing's names pooled by J (fusion.label_pool_similarity): the numbers
// are WordNet's (fsg label sim), written out so the test needs no WordNet.
TEST(NodeFusion, NamesOfOneThingArePooledAndAGenericNameChainsNothing) {
  const std::map<std::pair<std::string, std::string>, double> table = {
      {{"dresser", "drawer chest"}, 0.765}, {{"dresser", "nightstand"}, 0.515},
      {{"drawer chest", "nightstand"}, 0.427}, {{"bed", "double bed"}, 0.9},
      {{"bed", "sofa"}, 0.64},                {{"double bed", "sofa"}, 0.61},
      {{"cabinet", "furniture"}, 0.8},        {{"dresser", "furniture"}, 0.8},
      {{"cabinet", "dresser"}, 0.711},        {{"bedside table", "furniture"}, 0.72},
      {{"control panel", "panel"}, 0.9},      {{"oven control panel", "panel"}, 0.9},
      {{"a", "b"}, 0.75}};
  const auto J = [&](const std::string& a, const std::string& b) {
    if (a == b) return 1.0;
    auto it = table.find({a, b});
    if (it == table.end()) it = table.find({b, a});
    return it == table.end() ? 0.3 : it->second;
  };
  const InteractabilityMap& map = InteractabilityMap::default_map();
  const auto object_key = [&](const std::string& l) { return map.key_of(l, Role::Object); };
  // bedroom-s12's dresser-2 (docs/ingest.md, "One node per thing however the
  // front end names it"): a confusion held over a label block has the most
  // votes, its two names together more.
  const std::map<std::string, double> dresser = {{"nightstand", 3.64}, {"dresser", 2.45}, {"drawer chest", 1.34}};
  EXPECT_EQ(choose_label(dresser, object_key, 0.25), "nightstand");  // not pooled: the top vote
  EXPECT_EQ(choose_label(dresser, object_key, 0.25, J, 0.0), "nightstand");  // 0 = off
  EXPECT_EQ(choose_label(dresser, object_key, 0.25, J, 0.75), "dresser");
  EXPECT_EQ(choose_label(dresser, {}, 0.25, J, 0.75), "dresser");
  EXPECT_EQ(choose_label(dresser, object_key, 0.25, J, 0.77), "nightstand");  // 0.765 is not above it
  // Only J strictly above the threshold pools.
  EXPECT_EQ(choose_label({{"a", 1.0}, {"b", 0.6}, {"c", 1.2}}, {}, 0.25, J, 0.75), "c");
  EXPECT_EQ(choose_label({{"a", 1.0}, {"b", 0.6}, {"c", 1.2}}, {}, 0.25, J, 0.7), "a");
  // The cluster's most voted name, not its centre: a bed seen as "sofa".
  EXPECT_EQ(choose_label({{"sofa", 5.73}, {"bed", 5.4}, {"double bed", 5.21}}, {}, 0.25, J, 0.75), "bed");
  // A generic name near two things that are not near each other links to
  // neither: "furniture" (4.76) would otherwise take "cabinet" (1.68) past
  // "nightstand" (4.92).
  const std::map<std::string, double> nightstand = {
      {"nightstand", 4.92}, {"furniture", 4.76}, {"cabinet", 1.68}, {"bedside table", 1.61}, {"dresser", 0.67}};
  EXPECT_EQ(choose_label(nightstand, {}, 0.25, J, 0.75), "nightstand");
  EXPECT_EQ(choose_label(nightstand, object_key, 0.25, J, 0.75), "nightstand");
  // With one neighbour it is not generic and pools; a known group in the
  // cluster still needs known_share of all votes by its own (1.56 of 9.74 is not).
  const std::map<std::string, double> furniture = {{"bedside table", 3.31}, {"cabinet", 1.56}, {"furniture", 4.87}};
  EXPECT_EQ(choose_label(furniture, object_key, 0.25, J, 0.75), "furniture");
  EXPECT_EQ(choose_label(furniture, object_key, 0.15, J, 0.75), "cabinet");
  // The map's pooling and known rule as before, inside a cluster.
  const auto carrier_key = [&](const std::string& l) { return map.key_of(l, Role::Carrier); };
  EXPECT_EQ(choose_label({{"panel", 1.2}, {"control panel", 0.9}, {"oven control panel", 1.0}}, carrier_key, 0.25, J,
                         0.75),
            "oven control panel");
  EXPECT_EQ(choose_label({}, carrier_key, 0.25, J, 0.75), "");
}

// A node named in many ways: only the 16 most voted groups are pooled (the
// cost of a fusion stays bounded); two synonyms beyond them stay apart.
TEST(NodeFusion, OnlyTheSixteenMostVotedNamesArePooled) {
  const auto J = [](const std::string& a, const std::string& b) {
    if (a == b) return 1.0;
    return std::set<std::string>{a, b} == std::set<std::string>{"x synonym", "y synonym"} ? 0.9 : 0.1;
  };
  std::map<std::string, double> votes = {{"x synonym", 0.9}, {"y synonym", 0.9}};  // pooled 1.8
  for (int i = 0; i < 14; ++i) votes["name" + std::to_string(i)] = 1.0 + 0.01 * i;  // name13 the top vote, 1.13
  EXPECT_EQ(choose_label(votes, {}, 0.25, J, 0.75), "x synonym");                  // 16 groups: all pooled
  votes["name14"] = 1.14;
  votes["name15"] = 1.15;  // 18 groups: the two synonyms are the 17th and 18th
  EXPECT_EQ(choose_label(votes, {}, 0.25, J, 0.75), "name15");
}

// fusion.part_words_lend_votes: a part word names no type, so its votes go to
// the most voted label of a type it names (layout-421254: a knob stored as
// "hardware", docs/ingest.md, "One node per thing however the front end names it").
TEST(NodeFusion, APartWordsVotesGoToTheTypeItNames) {
  const InteractabilityMap& map = InteractabilityMap::default_map();
  const auto unit_key = [&](const std::string& l) { return map.key_of(l, Role::Unit); };
  const auto carrier_key = [&](const std::string& l) { return map.key_of(l, Role::Carrier); };
  const auto named = [&](const std::string& l) { return map.parts_named(l); };
  const std::map<std::string, double> knob = {{"hardware", 8.56}, {"knob", 1.61}, {"handle", 0.76}};
  EXPECT_EQ(choose_label(knob, unit_key, 0.25, {}, 0.0), "hardware");
  EXPECT_EQ(choose_label(knob, unit_key, 0.25, {}, 0.0, named), "knob");  // the more voted of the two it names
  EXPECT_EQ(choose_label({{"hardware", 2.97}, {"round knob", 0.77}}, unit_key, 0.25, {}, 0.0, named), "round knob");
  EXPECT_EQ(choose_label({{"hardware", 2.37}}, unit_key, 0.25, {}, 0.0, named), "hardware");  // nothing named
  // "button" is not a type "hardware" names: the known rule as before.
  EXPECT_EQ(choose_label({{"hardware", 4.0}, {"button", 0.9}}, unit_key, 0.25, {}, 0.0, named), "hardware");
  EXPECT_EQ(choose_label({{"compartment", 3.0}, {"cabinet drawer", 0.5}}, carrier_key, 0.25, {}, 0.0, named),
            "cabinet drawer");
  EXPECT_EQ(choose_label({{"compartment", 3.0}, {"door", 0.9}}, carrier_key, 0.25, {}, 0.0, named), "compartment");
  EXPECT_EQ(map.parts_named("hardware"), (std::set<std::string>{"handle", "knob"}));
}

}  // namespace
}  // namespace fsg
