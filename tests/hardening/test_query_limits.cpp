// Issue 12 item 1: `<<-` / `->>` walks are linear in the edges they visit;
// every statement has a time, memory and work ceiling that ends it with a
// clear error; `near` against thousands of references uses a spatial index
// per candidate, and index probes are exact even for off-centre centroids.
#include "fsg/query.h"
#include "query/errors.h"
#include "query/executor.h"
#include "storage/store.h"
#include "tests/test_support.h"

#include <chrono>
#include <random>
#include <thread>

namespace fsg {
namespace {

using test::TempDir;

Node box_node(const std::string& label, const Eigen::Vector3d& lo, double size) {
  Node n;
  n.label = label;
  n.role = Role::Object;
  n.box = Box3::from_min_max(lo, lo + Eigen::Vector3d::Constant(size));
  n.centroid = n.box.center();
  return n;
}

// Scene "chain": node k+1 is the only child of node k (2,000 nodes).
// Scene "crowd": 6,000 'box 7' and 6,000 'box 8' in a 3 m cube, all within reach of each
// other, on a 23 m floor.
class QueryLimits : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    Store s = Store::open(db(), OpenOptions{OpenOptions::Mode::Create});
    Store::Transaction tx(s);
    Scene chain;
    chain.name = "chain";
    const SceneId c = s.add_scene(chain);
    NodeId prev = kNoNode;
    for (int k = 0; k < kChain; ++k) {
      Node n = box_node("box", Eigen::Vector3d(k, 0, 0), 0.5);
      n.scene_id = c;
      const NodeId id = s.add_node(n);
      if (prev != kNoNode) {
        Edge e;
        e.child_id = id;
        e.parent_id = prev;
        s.add_edge(e);
      }
      prev = id;
    }
    Scene crowd;
    crowd.name = "crowd";
    const SceneId w = s.add_scene(crowd);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 3.0);
    for (int k = 0; k < 2 * kCrowd; ++k) {
      Node n = box_node(k % 2 ? "box 8" : "box 7", Eigen::Vector3d(u(rng), u(rng), u(rng)), 0.2);
      n.scene_id = w;
      s.add_node(n);
    }
    // A huge floor makes k-d probes around references poor, so fe518ca probed
    // the R*Tree around each of the 6,000 references: 3.6e7 rows, 9 s.
    Node floor = box_node("floor", Eigen::Vector3d(-10, -10, -0.1), 23);
    floor.box.max.z() = 0;
    floor.centroid = floor.box.center();
    floor.scene_id = w;
    s.add_node(floor);
    tx.commit();
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string db() { return dir_->path("q.fsg"); }

  ql::Result run(const std::string& q, const std::string& scene, ql::QueryLimits limits = {}) {
    ql::QueryOptions o;
    o.scene = scene;
    o.limits = limits;
    return conn_.execute(q, o);
  }

  static constexpr int kChain = 2000;
  static constexpr int kCrowd = 6000;
  static TempDir* dir_;
  ql::Connection conn_ = ql::Database::open(db()).connect();
};
TempDir* QueryLimits::dir_ = nullptr;

TEST_F(QueryLimits, TheDefaultsAreTheDocumentedOnes) {
  const ql::QueryLimits d;
  EXPECT_EQ(d.seconds, 10.0);
  EXPECT_EQ(d.memory_mb, 512u);
  EXPECT_EQ(d.work, 2e8);
}

TEST_F(QueryLimits, DescendantAndAncestorWalksOnAChainFitInLinearMemory) {
  // Before, each reached node carried its whole path: 2,000 nodes took 5.9 GB.
  // 2 million (ancestor, descendant) pairs now fit in 128 MiB.
  ql::QueryLimits tight;
  tight.memory_mb = 128;
  auto r = run("count * <<- *", "chain", tight);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.count(), kChain - 1);
  r = run("count * ->> *", "chain", tight);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.count(), kChain - 1);
  // Paths are rebuilt from the walk's predecessor tree: the deepest node's
  // path to the root lists every node in between, in order.
  r = run("find * <<- #1", "chain");
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r.rows().size(), static_cast<std::size_t>(kChain - 1));
  const ql::Row* deepest = nullptr;
  for (const ql::Row& row : r.rows())
    if (row.id == kChain) deepest = &row;
  ASSERT_NE(deepest, nullptr);
  ASSERT_EQ(deepest->path.size(), static_cast<std::size_t>(kChain));
  for (std::size_t k = 0; k < deepest->path.size(); ++k) {
    EXPECT_EQ(deepest->path[k].id, static_cast<std::int64_t>(kChain - k)) << k;
    if (k + 1 < deepest->path.size()) {
      EXPECT_EQ(deepest->path[k].arrow, "<-");
    }
  }
  EXPECT_EQ(deepest->path.front().term, 0);
  EXPECT_EQ(deepest->path.back().term, 1);
  EXPECT_EQ(deepest->path[1].term, -1);  // an intermediate node of <<-
}

TEST_F(QueryLimits, EachCeilingEndsAStatementWithAClearError) {
  ql::QueryLimits time;
  time.seconds = 1e-9;
  auto r = run("count * <<- *", "chain", time);
  EXPECT_EQ(r.error(), "query stopped after its time limit of 1e-09 s (narrow a term)");
  ql::QueryLimits memory;
  memory.memory_mb = 1;
  r = run("count * <<- *", "chain", memory);
  EXPECT_EQ(r.error(), "query stopped at its memory limit of 1 MiB of intermediate results (narrow a term)");
  ql::QueryLimits work;
  work.work = 1000;
  r = run("count * <<- *", "chain", work);
  EXPECT_EQ(r.error(), "query too expensive: more than 1000 tests and hops (narrow a term)");
  // The same statement within the defaults.
  EXPECT_TRUE(run("count * <<- *", "chain").ok());
}

// Issue 20 item 26: the clock is read again as the work goes on, not only at
// the first spend(): a statement that becomes slow later still stops.
TEST(QueryBudget, TheTimeLimitHoldsForAStatementThatBecomesSlowLater) {
  ql::QueryLimits limits;
  limits.seconds = 0.05;
  ql::QueryBudget budget(limits);
  budget.spend(1);  // fast at first: within its time
  std::this_thread::sleep_for(std::chrono::milliseconds(80));
  try {
    for (int k = 0; k < 200000; ++k) budget.spend(1);  // 3 clock reads' worth of work
    ADD_FAILURE() << "the time limit did not fire";
  } catch (const ql::QueryError& e) {
    EXPECT_EQ(e.kind(), ql::QueryError::Kind::Limit);
    EXPECT_STREQ(e.what(), "query stopped after its time limit of 0.05 s (narrow a term)");
  }
  // Within its time, the same work passes.
  limits.seconds = 60;
  ql::QueryBudget roomy(limits);
  for (int k = 0; k < 200000; ++k) roomy.spend(1);
}

TEST_F(QueryLimits, NearAgainstThousandsOfReferencesProbesPerCandidate) {
  const Store s = Store::open(db(), OpenOptions{OpenOptions::Mode::ReadOnly});
  const auto nodes = s.nodes(s.get_scene("crowd").id);
  std::int64_t expected = 0;  // brute force
  for (const Node& a : nodes) {
    if (a.label != "box 7") continue;
    for (const Node& b : nodes)
      if (b.label == "box 8" && box_gap(a.box, b.box) <= 0.5) {
        ++expected;
        break;
      }
  }
  ASSERT_GT(expected, 5000);
  // Every box is within reach of thousands of references: probing around
  // each reference tests 3.6e7 pairs. 2e5 tests and hops are enough now.
  ql::QueryLimits work;
  work.work = 2e5;
  const auto r = run("count \"box 7\" near \"box 8\"", "crowd", work);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.count(), expected);
  const auto plan = run("explain count \"box 7\" near \"box 8\"", "crowd");
  EXPECT_NE(plan.text().find("6000 references, a k-d tree of them probed per candidate (at most 6000)"),
            std::string::npos)
      << plan.text();
}

// A node whose stored centroid lies off its box (an importer may store any
// centroid) is still found by both k-d probing plans.
TEST(QueryProbes, FindNodesWhoseCentroidIsOffTheirBox) {
  TempDir tmp;
  const std::string path = tmp.path("o.fsg");
  {
    Store s = Store::open(path, OpenOptions{OpenOptions::Mode::Create});
    Store::Transaction tx(s);
    Scene sc;
    sc.name = "s";
    const SceneId id = s.add_scene(sc);
    for (int k = 0; k < 20; ++k) {  // more than 16 references: an index plan
      Node lamp = box_node("lamp", Eigen::Vector3d(2.0 * k, 0, 0), 0.2);
      lamp.scene_id = id;
      s.add_node(lamp);
    }
    Node kettle = box_node("kettle", Eigen::Vector3d(10.3, 0, 0), 0.2);  // 0.1 m from the lamp at x = 10
    kettle.centroid = Eigen::Vector3d(10.4, 8, 0);  // off the box
    kettle.scene_id = id;
    s.add_node(kettle);
    for (int k = 0; k < 400; ++k) {  // many far-away kettles: probing around the lamps is cheaper
      Node far = box_node("kettle", Eigen::Vector3d(2.0 * k, 50, 0), 0.2);
      far.scene_id = id;
      s.add_node(far);
    }
    tx.commit();
  }
  ql::Connection conn = ql::Database::open(path).connect();
  auto r = conn.execute("count kettle near lamp");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.count(), 1);
  // One candidate: the per-candidate plan.
  r = conn.execute("count #21 near lamp");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.count(), 1);
}

}  // namespace
}  // namespace fsg
