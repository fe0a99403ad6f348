// R*Tree + exact overlap and the k-d tree against brute force.
#include "storage/store.h"
#include "tests/test_support.h"

#include <algorithm>
#include <random>

using namespace fsg;
using fsg::test::TempDir;

namespace {

struct Fixture {
  TempDir tmp;
  Store store = [&] {
    OpenOptions o;
    o.mode = OpenOptions::Mode::Create;
    return Store::open(test::store_address(tmp, "spatial.fsg"), o);
  }();
  SceneId scene = store.add_scene(Scene{0, "s", {0, 0, 1}, std::nullopt, "", ""});
  SceneId other = store.add_scene(Scene{0, "other", {0, 0, 1}, std::nullopt, "", ""});
  std::vector<Node> nodes;

  void add(const Box3& b, SceneId s) {
    Node n;
    n.scene_id = s;
    n.label = "n";
    n.box = b;
    n.centroid = b.center();
    n.id = store.add_node(n);
    if (s == scene) nodes.push_back(n);
  }
};

// Coordinates near 382.67 (SceneFun3D's z range), where float32 has a step of
// ~3e-5, with offsets far below that step so float rounding matters.
double tricky(std::mt19937_64& rng) {
  static const double base = 382.6701354980469;
  std::uniform_int_distribution<int> step(-20, 20);
  std::uniform_int_distribution<int> tiny(-3, 3);
  return base + 1e-5 * step(rng) + 1e-9 * tiny(rng);
}

Box3 random_box(std::mt19937_64& rng, bool near_float_steps) {
  std::uniform_real_distribution<double> u(0.0, 10.0), size(0.0, 1.5);
  Box3 b;
  for (int k = 0; k < 3; ++k) {
    const double lo = near_float_steps ? tricky(rng) : u(rng);
    const double hi = near_float_steps ? std::max(lo, tricky(rng)) : lo + size(rng);
    b.min[k] = lo;
    b.max[k] = hi;
  }
  return b;
}

std::vector<NodeId> brute_overlap(const std::vector<Node>& nodes, const Box3& q) {
  std::vector<NodeId> out;
  for (const Node& n : nodes)
    if (boxes_overlap(n.box, q)) out.push_back(n.id);
  return out;
}

std::vector<Neighbor> brute_sorted(const std::vector<Node>& nodes, const Eigen::Vector3d& p) {
  std::vector<Neighbor> all;
  for (const Node& n : nodes) all.push_back({n.id, (n.centroid - p).norm()});
  std::sort(all.begin(), all.end(), [](const Neighbor& a, const Neighbor& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
  });
  return all;
}

}  // namespace

TEST(Spatial, BoxOverlapMatchesBruteForceOnRandomAndTouchingBoxes) {
  FSG_REQUIRE_BACKEND();
  Fixture f;
  std::mt19937_64 rng(42);
  Store::Transaction tx(f.store);
  for (int i = 0; i < 400; ++i) f.add(random_box(rng, false), f.scene);
  // Exactly touching neighbours: a row of unit cubes sharing faces.
  for (int i = 0; i < 10; ++i) f.add({{20.0 + i, 0, 0}, {21.0 + i, 1, 1}}, f.scene);
  for (int i = 0; i < 100; ++i) f.add(random_box(rng, false), f.other);  // must never show up
  tx.commit();
  for (int q = 0; q < 300; ++q) {
    const Box3 query = random_box(rng, false);
    EXPECT_EQ(f.store.nodes_overlapping(f.scene, query), brute_overlap(f.nodes, query)) << "query " << q;
  }
  // A query touching the cube row at x = 23 exactly hits the two cubes sharing that face.
  const Box3 face{{23.0, 0.5, 0.5}, {23.0, 0.5, 0.5}};
  EXPECT_EQ(f.store.nodes_overlapping(f.scene, face).size(), 2u);
}

TEST(Spatial, BoxOverlapIsExactWhereFloat32RoundingMatters) {
  FSG_REQUIRE_BACKEND();
  Fixture f;
  std::mt19937_64 rng(7);
  Store::Transaction tx(f.store);
  for (int i = 0; i < 400; ++i) f.add(random_box(rng, true), f.scene);
  tx.commit();
  int disagreements_float_would_make = 0;
  for (int q = 0; q < 400; ++q) {
    const Box3 query = random_box(rng, true);
    const auto exact = brute_overlap(f.nodes, query);
    EXPECT_EQ(f.store.nodes_overlapping(f.scene, query), exact) << "query " << q;
    // Count how often a float32-only test would have said yes wrongly.
    for (const Node& n : f.nodes) {
      bool f32 = true;
      for (int k = 0; k < 3; ++k)
        f32 = f32 && static_cast<float>(n.box.min[k]) <= static_cast<float>(query.max[k]) &&
              static_cast<float>(query.min[k]) <= static_cast<float>(n.box.max[k]);
      if (f32 != boxes_overlap(n.box, query)) ++disagreements_float_would_make;
    }
  }
  EXPECT_GT(disagreements_float_would_make, 0) << "the test data no longer exercises float32 rounding";
}

TEST(Spatial, RadiusAndNearestMatchBruteForce) {
  FSG_REQUIRE_BACKEND();
  Fixture f;
  std::mt19937_64 rng(99);
  Store::Transaction tx(f.store);
  for (int i = 0; i < 500; ++i) f.add(random_box(rng, false), f.scene);
  // Duplicated centroids so k-nearest has ties to break by id.
  for (int i = 0; i < 5; ++i) f.add({{5, 5, 5}, {5.2, 5.2, 5.2}}, f.scene);
  tx.commit();
  std::uniform_real_distribution<double> u(-1.0, 12.0), r(0.0, 3.0);
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const auto all = brute_sorted(f.nodes, p);
    const double radius = r(rng);
    std::vector<Neighbor> in_radius;
    for (const Neighbor& n : all)
      if (n.distance <= radius) in_radius.push_back(n);
    EXPECT_EQ(f.store.nodes_within(f.scene, p, radius), in_radius) << "query " << q;
    const std::size_t k = 1 + q % 12;
    EXPECT_EQ(f.store.nearest_nodes(f.scene, p, k), std::vector<Neighbor>(all.begin(), all.begin() + k)) << q;
  }
  // Radius is inclusive: exactly at the distance of a centroid.
  const Eigen::Vector3d c = f.nodes[0].centroid + Eigen::Vector3d(0.5, 0, 0);
  const auto hits = f.store.nodes_within(f.scene, c, 0.5);
  EXPECT_NE(std::find_if(hits.begin(), hits.end(), [&](const Neighbor& n) { return n.id == f.nodes[0].id; }),
            hits.end());
  // Ties at the tied centroid are broken by id.
  const auto tied = f.store.nearest_nodes(f.scene, Eigen::Vector3d(5.1, 5.1, 5.1), 3);
  ASSERT_EQ(tied.size(), 3u);
  EXPECT_LT(tied[0].id, tied[1].id);
  EXPECT_LT(tied[1].id, tied[2].id);
}

TEST(Spatial, IndexIsRebuiltWhenTheSceneChanges) {
  FSG_REQUIRE_BACKEND();
  Fixture f;
  f.add({{0, 0, 0}, {1, 1, 1}}, f.scene);
  EXPECT_EQ(f.store.nearest_nodes(f.scene, Eigen::Vector3d(10, 10, 10), 1)[0].id, f.nodes[0].id);
  f.add({{9, 9, 9}, {10, 10, 10}}, f.scene);
  EXPECT_EQ(f.store.nearest_nodes(f.scene, Eigen::Vector3d(10, 10, 10), 1)[0].id, f.nodes[1].id);
  Node moved = f.nodes[0];
  moved.box = {{10, 10, 10}, {10, 10, 10}};
  moved.centroid = {10, 10, 10};
  f.store.update_node(moved);
  EXPECT_EQ(f.store.nearest_nodes(f.scene, Eigen::Vector3d(10, 10, 10), 1)[0].id, f.nodes[0].id);
  EXPECT_EQ(f.store.nodes_overlapping(f.scene, {{10, 10, 10}, {10, 10, 10}}).size(), 2u);
}

TEST(Spatial, DegenerateQueriesReturnNothing) {
  FSG_REQUIRE_BACKEND();
  Fixture f;
  f.add({{0, 0, 0}, {1, 1, 1}}, f.scene);
  EXPECT_TRUE(f.store.nodes_overlapping(f.scene, Box3{}).empty());
  EXPECT_TRUE(f.store.nodes_within(f.scene, Eigen::Vector3d(0, 0, 0), -1.0).empty());
  EXPECT_TRUE(f.store.nearest_nodes(f.scene, Eigen::Vector3d(std::nan(""), 0, 0), 3).empty());
  EXPECT_TRUE(f.store.nearest_nodes(f.other, Eigen::Vector3d(0, 0, 0), 3).empty());
}
