// The planner's index choice, visible in `explain`, and the same answer either way.
#include "tests/test_support.h"

#include "fsg/query.h"
#include "storage/store.h"

namespace {

// 20 cabinets, each with a kettle 30 cm in front, and 200 chairs on a grid;
// `floor` adds one 100 m wide node, which makes centroid-radius probes useless.
std::string build(const fsg::test::TempDir& tmp, bool floor) {
  fsg::SceneGraph g;
  g.scene.name = "s";
  fsg::NodeId id = 1;
  auto add = [&](const std::string& label, Eigen::Vector3d lo, Eigen::Vector3d hi) {
    fsg::Node n;
    n.id = id++;
    n.label = label;
    n.box = fsg::Box3::from_min_max(lo, hi);
    n.centroid = n.box.center();
    g.nodes.push_back(n);
  };
  for (int i = 0; i < 20; ++i) {
    const double x = 5.0 * i;
    add("cabinet", {x, 1.4, 0}, {x + 1.2, 2.0, 0.9});
    add("kettle", {x + 0.3, 0.9, 0}, {x + 0.5, 1.1, 0.25});
  }
  for (int i = 0; i < 200; ++i) add("chair", {0.5 * i, 5.0, 0}, {0.5 * i + 0.4, 5.4, 1.0});
  if (floor) add("floor", {-1, -1, -0.1}, {101, 101, 0});
  const std::string db = fsg::test::store_address(tmp, floor ? "floor.fsg" : "plain.fsg");
  fsg::OpenOptions o;
  o.mode = fsg::OpenOptions::Mode::Create;
  fsg::Store::open(db, o).write_scene_graph(g);
  return db;
}

}  // namespace

TEST(QueryPlanner, PicksTheKdTreeForCompactNodesAndTheRTreeWhenOneNodeIsHuge) {
  fsg::test::TempDir tmp;
  for (bool floor : {false, true}) {
    fsg::ql::Connection conn = fsg::ql::Database::open(build(tmp, floor)).connect();
    // `*` has every node as a candidate: probing around the 20 kettles is cheaper.
    const fsg::ql::Result r = conn.execute("explain * near kettle");
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r.total_rows(), floor ? 21u : 20u);  // every cabinet (and the floor), never a chair
    const std::string index = floor ? "R*Tree box probes (SQLite)" : "k-d tree radius probes (in memory)";
    EXPECT_NE(r.text().find("predicate 'near kettle': 20 references, " + index + (floor ? " -> 21" : " -> 20") +
                            " nodes satisfy it"),
              std::string::npos)
        << r.text();
    // 20 cabinets: a k-d tree of the kettles probed per cabinet is cheaper.
    const fsg::ql::Result c = conn.execute("explain cabinet near kettle");
    EXPECT_EQ(c.total_rows(), 20u);  // every cabinet, and never the floor or a chair
    EXPECT_NE(c.text().find("predicate 'near kettle': 20 references, a k-d tree of them probed per candidate (at most 20)"),
              std::string::npos)
        << c.text();
    // The same answer as testing every chair and cabinet against every kettle.
    EXPECT_EQ(conn.execute("count chair near kettle").count(), 0);
    // Chairs are 3.9 m behind the kettles: within 4 m when the x gap is at most
    // sqrt(4^2 - 3.9^2) = 0.889 m, i.e. chairs 10j-1 .. 10j+2 of kettle j (3 for
    // j = 0): 79 chairs, plus the 20 cabinets (and the floor, which touches them).
    EXPECT_EQ(conn.execute("count * near(4m) kettle").count(), floor ? 100 : 99);
    EXPECT_EQ(conn.execute("count * near(3.6m) kettle").count(), floor ? 21 : 20);
  }
}
