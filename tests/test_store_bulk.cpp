// Store::add_nodes, the bulk insert: what it stores, the ids it gives, all or
// nothing, and the external-id index it rebuilds after an import into an
// empty store.
#include "storage/store.h"
#include "tests/test_support.h"

#include <sqlite3.h>

using namespace fsg;
using fsg::test::TempDir;

namespace {

class StoreBulk : public ::testing::Test {
 protected:
  void SetUp() override {
    FSG_REQUIRE_BACKEND();
    store = std::make_unique<Store>(
        Store::open(test::store_address(tmp, "bulk.fsg"), OpenOptions{OpenOptions::Mode::Create}));
    scene = store->add_scene(Scene{0, "kitchen", {0, 0, 1}, std::nullopt, "", ""});
  }
  // Node i of a row along x, placed so that input order is not spatial order
  // (x = (i * 7) mod n), with its own label, external id and points.
  std::vector<Node> row(int n, bool external_ids) const {
    std::vector<Node> out;
    for (int i = 0; i < n; ++i) {
      const double x = static_cast<double>((i * 7) % n);
      Node node = test::box_node(0, "n" + std::to_string(i), static_cast<Role>(i % 3), {x, 0, 0}, {x + 0.5, 1, 1});
      node.scene_id = scene;
      if (external_ids) node.external_id = "e" + std::to_string(i);
      node.score = 0.5 + 0.001 * i;
      out.push_back(node);
    }
    return out;
  }
  static std::vector<PointCloud> clouds(const std::vector<Node>& nodes) {
    std::vector<PointCloud> out;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      PointCloud pc;
      if (i % 4 != 3)  // every fourth node has no points
        for (int k = 0; k < 3; ++k) {
          pc.xyz.push_back(nodes[i].box.min.cast<float>() + Eigen::Vector3f::Constant(0.1f * k));
          pc.rgb.push_back({static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(k), 7});
        }
      out.push_back(pc);
    }
    return out;
  }
  // The SQLite file's external-id index, and the R*Tree's insert trigger, dropped during a
  // large batch and created again after it (the server keeps its indexes: "").
  std::string index_sql() const { return schema_sql("nodes_by_external_id"); }
  std::string trigger_sql() const { return schema_sql("nodes_box_insert"); }
  std::string schema_sql(const std::string& name) const {
    if (test::testing_postgres()) return "";
    sqlite3* db = nullptr;
    sqlite3_open_v2(tmp.path("bulk.fsg").c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(db, ("SELECT sql FROM sqlite_master WHERE name = '" + name + "'").c_str(), -1, &st, nullptr);
    std::string sql = sqlite3_step(st) == SQLITE_ROW ? reinterpret_cast<const char*>(sqlite3_column_text(st, 0)) : "";
    sqlite3_finalize(st);
    sqlite3_close(db);
    return sql;
  }
  TempDir tmp;
  std::unique_ptr<Store> store;
  SceneId scene{0};
};

TEST_F(StoreBulk, StoresEveryNodeAndItsPointsUnderTheIdsItReturns) {
  std::vector<Node> nodes = row(1200, true);
  // Every column of the row its own value somewhere (the batch is read from
  // memory column by column: a swapped column must show).
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    Node& n = nodes[i];
    n.point_count = 100 + static_cast<std::int64_t>(i);
    n.observation_count = 2 * static_cast<std::int64_t>(i);
    n.first_frame = static_cast<FrameIndex>(i);
    n.last_frame = static_cast<FrameIndex>(i) + 5;
    n.centroid = n.box.center() + Eigen::Vector3d(0.01, 0.02, 0.03);
    if (i % 2) n.existence = 0.125 + 0.0005 * static_cast<double>(i);
    n.tentative = i % 6 == 1;
    if (i % 3 == 0)
      n.oriented_box = OrientedBox{n.centroid, {0.25, 0.5, 0.125},
                                   Eigen::Quaterniond(Eigen::AngleAxisd(0.001 * static_cast<double>(i),
                                                                        Eigen::Vector3d::UnitZ()))};
  }
  const std::vector<PointCloud> points = clouds(nodes);
  const std::string index_before = index_sql(), trigger_before = trigger_sql();
  if (!test::testing_postgres()) {
    ASSERT_FALSE(trigger_before.empty());  // the server has no trigger
  }
  const std::vector<NodeId> ids = store->add_nodes(nodes, points);
  ASSERT_EQ(ids.size(), nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    Node want = nodes[i];
    want.id = ids[i];
    EXPECT_EQ(store->get_node(ids[i]), want) << i;
    const auto got = store->geometry(ids[i]);
    if (points[i].xyz.empty()) {
      EXPECT_FALSE(got) << i;
    } else {
      ASSERT_TRUE(got) << i;
      EXPECT_EQ(got->xyz, points[i].xyz);
      EXPECT_EQ(got->rgb, points[i].rgb);
    }
  }
  // Ids 1..N follow space (x here), not input order.
  std::vector<NodeId> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted.front(), 1);
  EXPECT_EQ(sorted.back(), 1200);
  for (NodeId id = 1; id < 1200; ++id)
    EXPECT_LT(store->get_node(id).box.min.x(), store->get_node(id + 1).box.min.x()) << id;
  // The R*Tree and the external-id index (rebuilt after the rows) answer.
  const std::vector<NodeId> at_10 = store->nodes_overlapping(scene, Box3{{10.2, 0.2, 0.2}, {10.3, 0.3, 0.3}});
  ASSERT_EQ(at_10.size(), 1u);
  EXPECT_EQ(store->get_node(at_10[0]).box.min.x(), 10.0);
  EXPECT_EQ(store->find_node_by_external_id(scene, "e7")->id, ids[7]);
  EXPECT_EQ(index_sql(), index_before);
  // Every row is in the R*Tree (filled in one pass after the rows), and the
  // trigger is back for the inserts after it.
  const Box3 everything{{-1, -1, -1}, {1300, 2, 2}};
  EXPECT_EQ(store->nodes_overlapping(scene, everything).size(), 1200u);
  EXPECT_EQ(trigger_sql(), trigger_before);
  // The rows came through fsg_bulk_rows, which is on the connection only, never in the file.
  if (!test::testing_postgres()) {
    EXPECT_EQ(schema_sql("fsg_bulk_rows"), "");
  }
  // A later bulk insert appends after the last id (a small one: through the
  // trigger) and its rows are in the R*Tree too; so are a second large one's.
  const std::vector<NodeId> more = store->add_nodes(row(3, false));
  EXPECT_EQ(std::set<NodeId>(more.begin(), more.end()), (std::set<NodeId>{1201, 1202, 1203}));
  EXPECT_EQ(store->nodes_overlapping(scene, everything).size(), 1203u);
  store->add_nodes(row(1000, false));
  EXPECT_EQ(store->nodes_overlapping(scene, everything).size(), 2203u);
  EXPECT_EQ(store->nodes_overlapping(scene, Box3{{10.2, 0.2, 0.2}, {10.3, 0.3, 0.3}}).size(), 2u);
  EXPECT_EQ(trigger_sql(), trigger_before);
}

TEST_F(StoreBulk, ADuplicateExternalIdOrAMismatchedPointListWritesNothing) {
  std::vector<Node> nodes = row(1500, true);
  nodes[1400].external_id = "e3";
  try {
    store->add_nodes(nodes);
    FAIL() << "a duplicate external id was accepted";
  } catch (const StoreError& e) {
    EXPECT_EQ(e.kind(), StoreError::Kind::Invalid);
    EXPECT_STREQ(e.what(), "two nodes of scene 1 have external id 'e3'");
  }
  try {
    store->add_nodes(row(2, false), clouds(row(3, false)));
    FAIL() << "3 clouds for 2 nodes were accepted";
  } catch (const StoreError& e) {
    EXPECT_STREQ(e.what(), "add_nodes: 3 point clouds for 2 nodes");
  }
  std::vector<Node> bad = row(5, false);
  bad[4].box.max.x() = bad[4].box.min.x() - 1;
  EXPECT_THROW(store->add_nodes(bad), StoreError);
  // A row SQLite refuses half-way (a scene that does not exist) undoes the
  // rows before it and the dropped external-id index comes back.
  const std::string index_before = index_sql();
  std::vector<Node> orphan = row(1100, true);
  orphan[1099].scene_id = 99;
  try {
    store->add_nodes(orphan);
    FAIL() << "a node of a scene that does not exist was accepted";
  } catch (const StoreError& e) {
    EXPECT_EQ(e.kind(), StoreError::Kind::Invalid);
    if (!test::testing_postgres()) {  // the server's own foreign-key message there
      EXPECT_STREQ(e.what(), "add_nodes: node 1100 of the batch ('n1099') names scene 99, which does not exist");
    }
  }
  EXPECT_TRUE(store->nodes(scene).empty());
  EXPECT_EQ(index_sql(), index_before);
  if (!test::testing_postgres()) {
    EXPECT_FALSE(index_before.empty());
    EXPECT_FALSE(trigger_sql().empty());  // the dropped trigger came back with the rollback
  }
}

// The whole batch is one statement: a row the database refuses half-way (a
// role its CHECK does not allow, at node 700 of 1100) leaves none of the
// batch's rows, in the R*Tree neither, while the caller's transaction keeps
// what it wrote before and can go on.
TEST_F(StoreBulk, ARowRefusedHalfWayUndoesItsWholeBatchAndNothingElse) {
  const Box3 everything{{-1, -1, -1}, {1300, 2, 2}};
  {
    Store::Transaction tx(*store);
    store->add_nodes(row(4, false));
    std::vector<Node> bad = row(1100, false);
    bad[700].role = static_cast<Role>(7);
    try {
      store->add_nodes(bad);
      FAIL() << "a node with role 7 was accepted";
    } catch (const StoreError& e) {
      EXPECT_EQ(e.kind(), StoreError::Kind::Invalid);
    }
    EXPECT_EQ(store->nodes(scene).size(), 4u);
    EXPECT_EQ(store->nodes_overlapping(scene, everything).size(), 4u);
    const std::vector<NodeId> next = store->add_nodes(row(1000, false));
    const NodeId lowest = *std::min_element(next.begin(), next.end());
    EXPECT_EQ(*std::max_element(next.begin(), next.end()) - lowest, 999);
    if (!test::testing_postgres()) {  // the server's id sequence does not roll back
      EXPECT_EQ(lowest, 5);
    }
    tx.commit();
  }
  EXPECT_EQ(store->nodes(scene).size(), 1004u);
  EXPECT_EQ(store->nodes_overlapping(scene, everything).size(), 1004u);
  if (!test::testing_postgres()) {
    EXPECT_FALSE(trigger_sql().empty());
  }
}

TEST_F(StoreBulk, InsideTheCallersTransactionItCommitsAndRollsBackWithIt) {
  {
    Store::Transaction tx(*store);
    store->add_nodes(row(4, false));
  }  // not committed
  EXPECT_TRUE(store->nodes(scene).empty());
  {
    Store::Transaction tx(*store);
    store->add_nodes(row(4, false));
    // A failing second call undoes only itself.
    std::vector<Node> dup = row(2, true);
    dup[1].external_id = dup[0].external_id;
    EXPECT_THROW(store->add_nodes(dup), StoreError);
    tx.commit();
  }
  EXPECT_EQ(store->nodes(scene).size(), 4u);
}

}  // namespace

// The stored blob is the documented layout (storage/internal/point_codec.h),
// byte for byte, whichever way it is encoded (the bulk insert copies a point
// list's memory on a little-endian host): a coloured and an uncoloured node.
TEST_F(StoreBulk, PointBlobsHaveTheDocumentedByteLayout) {
  if (test::testing_postgres()) GTEST_SKIP() << "the SQLite file's blob; the server's layout is its own test";
  Node a = test::box_node(0, "cup", Role::Object, {0, 0, 0}, {1, 1, 1});
  Node b = test::box_node(0, "lid", Role::Object, {2, 0, 0}, {3, 1, 1});
  a.scene_id = b.scene_id = scene;
  PointCloud coloured, plain;
  coloured.xyz = {{1.0f, 2.0f, 3.0f}, {-0.5f, 0.0f, 0.25f}};
  coloured.rgb = {{1, 2, 3}, {250, 0, 7}};
  plain.xyz = {{1.5f, -2.0f, 4.0f}};
  const std::vector<NodeId> ids = store->add_nodes({a, b}, {coloured, plain});
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(tmp.path("bulk.fsg").c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  auto hex_of = [&](NodeId id) {
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(db, "SELECT hex(geometry) FROM nodes WHERE id = ?", -1, &st, nullptr);
    sqlite3_bind_int64(st, 1, id);
    std::string h = sqlite3_step(st) == SQLITE_ROW ? reinterpret_cast<const char*>(sqlite3_column_text(st, 0)) : "";
    sqlite3_finalize(st);
    return h;
  };
  // "FSGP", version 1, flags (1: coloured), 2 reserved, u32 count, float32 x y z
  // per point (little-endian), then RGB per point.
  EXPECT_EQ(hex_of(ids[0]),
            "46534750" "01" "01" "0000" "02000000"
            "0000803F" "00000040" "00004040" "000000BF" "00000000" "0000803E"
            "010203" "FA0007");
  EXPECT_EQ(hex_of(ids[1]), "46534750" "01" "00" "0000" "01000000" "0000C03F" "000000C0" "00008040");
  sqlite3_close(db);
  EXPECT_EQ(store->geometry(ids[0])->rgb, coloured.rgb);
  EXPECT_EQ(store->geometry(ids[1])->xyz, plain.xyz);
}

// A large batch's R*Tree rows are written from the batch in memory in one
// pass, not by the insert trigger: each node's R*Tree row (joined on its id)
// is the very row the trigger writes for the same node in a small batch, box
// for box and scene for scene (the R*Tree's float32 bounds rounded the same
// way): a swapped or shifted column, or a row under another node's id, shows.
TEST_F(StoreBulk, ALargeBatchFillsTheRTreeWithTheRowsTheTriggerWrites) {
  if (test::testing_postgres()) GTEST_SKIP() << "the SQLite file's R*Tree; the server keeps its index as rows go in";
  std::vector<Node> nodes = row(1500, false);
  for (std::size_t i = 0; i < nodes.size(); ++i) {  // every bound its own value, none exact in float32
    Node& n = nodes[i];
    const double d = 0.001 * static_cast<double>(i);
    n.box = Box3{{n.box.min.x() + 0.1, 0.3 + d, 0.7 + 2 * d}, {n.box.max.x() + 0.2, 1.1 + 3 * d, 1.3 + 4 * d}};
    n.centroid = n.box.center();
  }
  store->add_nodes(nodes);  // one batch of 1500: the R*Tree filled after the rows
  TempDir other_dir;
  {
    Store other = Store::open(other_dir.path("small.fsg"), OpenOptions{OpenOptions::Mode::Create});
    ASSERT_EQ(other.add_scene(Scene{0, "kitchen", {0, 0, 1}, std::nullopt, "", ""}), scene);
    for (std::size_t b = 0; b < nodes.size(); b += 500)  // below 1000 a batch: through the trigger
      other.add_nodes(std::vector<Node>(nodes.begin() + static_cast<std::ptrdiff_t>(b),
                                        nodes.begin() + static_cast<std::ptrdiff_t>(b + 500)));
  }
  // Per node (in the order of its box), its stored box and its R*Tree row.
  auto rtree_rows = [](const std::string& path) {
    sqlite3* db = nullptr;
    sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(db,
                       "SELECT n.min_x, n.max_x, n.min_y, n.max_y, n.min_z, n.max_z, b.min_x, b.max_x, b.min_y, "
                       "b.max_y, b.min_z, b.max_z, b.scene_id FROM node_boxes b JOIN nodes n ON n.id = b.id "
                       "ORDER BY n.min_x, n.min_y",
                       -1, &st, nullptr);
    std::vector<std::vector<double>> rows;
    while (sqlite3_step(st) == SQLITE_ROW) {
      std::vector<double> r;
      for (int c = 0; c < 13; ++c) r.push_back(sqlite3_column_double(st, c));
      rows.push_back(r);
    }
    sqlite3_finalize(st);
    sqlite3_close(db);
    return rows;
  };
  const auto large = rtree_rows(tmp.path("bulk.fsg")), small = rtree_rows(other_dir.path("small.fsg"));
  ASSERT_EQ(large.size(), 1500u);
  EXPECT_EQ(large, small);
  for (const std::vector<double>& r : large) {
    for (int c = 0; c < 6; c += 2) {  // float32 bounds, rounded outwards, within a float's step
      EXPECT_LE(r[6 + c], r[c]);
      EXPECT_GE(r[7 + c], r[1 + c]);
      EXPECT_NEAR(r[6 + c], r[c], 1e-6 * std::max(1.0, std::abs(r[c])));
      EXPECT_NEAR(r[7 + c], r[1 + c], 1e-6 * std::max(1.0, std::abs(r[1 + c])));
    }
    EXPECT_EQ(r[12], static_cast<double>(scene));
  }
}
