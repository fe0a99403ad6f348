// Reading and writing every kind of record; transactions; validation. On
// both backends (FSG_TEST_BACKEND=postgres: the pg.test_store entries).
#include "storage/internal/sqlite.h"
#include "storage/store.h"
#include "tests/test_support.h"

using namespace fsg;
using fsg::test::TempDir;

namespace {

class StoreCrud : public ::testing::Test {
 protected:
  void SetUp() override {
    FSG_REQUIRE_BACKEND();
    OpenOptions o;
    o.mode = OpenOptions::Mode::Create;
    store = std::make_unique<Store>(Store::open(test::store_address(tmp, "crud.fsg"), o));
    Scene s;
    s.name = "kitchen";
    s.up = {0, 0, 1};
    ReferenceView v;
    v.kind = ReferenceView::Kind::CameraPose;
    v.camera_to_world(0, 3) = 1.5;
    s.reference_view = v;
    scene = store->add_scene(s);
  }
  NodeId add(const std::string& label, Role role, double x) {
    Node n;
    n.scene_id = scene;
    n.label = label;
    n.role = role;
    n.box = {{x, 0, 0}, {x + 0.1, 0.1, 0.1}};
    n.centroid = n.box.center();
    return store->add_node(n);
  }
  TempDir tmp;
  std::unique_ptr<Store> store;
  SceneId scene{0};
};

}  // namespace

TEST_F(StoreCrud, SceneRoundTripIncludingReferencePose) {
  const Scene s = store->get_scene("kitchen");
  EXPECT_EQ(s.id, scene);
  ASSERT_TRUE(s.reference_view);
  EXPECT_EQ(s.reference_view->kind, ReferenceView::Kind::CameraPose);
  EXPECT_EQ(s.reference_view->camera_to_world(0, 3), 1.5);
  try {
    store->get_scene("garage");
    FAIL();
  } catch (const StoreError& e) {
    EXPECT_EQ(e.kind(), StoreError::Kind::NotFound);
    EXPECT_NE(std::string(e.what()).find("no scene named 'garage'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("(scenes: kitchen)"), std::string::npos);
  }
  EXPECT_THROW(store->add_scene(s), StoreError);  // duplicate name
}

TEST_F(StoreCrud, NodeRoundTripKeepsEveryField) {
  Node n;
  n.scene_id = scene;
  n.external_id = "uuid-1";
  n.role = Role::Carrier;
  n.label = "drawer";
  n.score = 0.123456789012345;
  n.box = {{0.1, 0.2, 0.3}, {0.4, 0.5, 0.6}};
  n.centroid = {0.25, 0.35, 0.45};
  OrientedBox ob;
  ob.center = {1, 2, 3};
  ob.half_extents = {0.1, 0.2, 0.3};
  ob.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  n.oriented_box = ob;
  n.point_count = 42;
  n.observation_count = 7;
  n.first_frame = 3;
  n.last_frame = 90;
  n.status = NodeStatus::Retired;
  n.existence = 0.3125;
  n.tentative = true;
  n.id = store->add_node(n);
  EXPECT_EQ(store->get_node(n.id), n);
  EXPECT_EQ(*store->find_node_by_external_id(scene, "uuid-1"), n);
  n.label = "drawer front";
  store->update_node(n);
  EXPECT_EQ(store->get_node(n.id).label, "drawer front");
}

TEST_F(StoreCrud, MergeProvenanceSaysWhereAMergedNodeWent) {
  // Reconciliation merged drawer b into a after frame 12, then a into c
  // after frame 30: b's row stays (retired), its sightings and history follow
  // the survivor, its edges and candidates go, and its chain leads to c.
  const NodeId cab = add("cabinet", Role::Object, 0), a = add("drawer", Role::Carrier, 1),
               b = add("drawer", Role::Carrier, 1.05), c = add("drawer", Role::Carrier, 1.1),
               h = add("handle", Role::Unit, 2);
  Observation o;
  o.node_id = b;
  o.frame = 4;
  store->add_observation(o);
  o.node_id = a;
  o.frame = 5;
  store->add_observation(o);
  Edge e;
  e.child_id = b;
  e.parent_id = cab;
  store->add_edge(e);
  e.child_id = h;
  e.parent_id = b;
  store->add_edge(e);
  store->set_candidates(b, {{b, cab, 1.0, 3.0, 2, 3.0}});
  store->set_candidates(h, {{h, b, 0.6, 1.0, 1, 0.5}, {h, a, 0.4, 0.5, 1, -0.4}});
  store->add_candidate_history({{b, 4, cab, 1.0, 3.0}});
  store->set_geometry(b, PointCloud{{Eigen::Vector3f(1, 0, 0)}, {}});

  store->merge_node({b, a, 12});
  const Node gone = store->get_node(b);
  EXPECT_EQ(gone.status, NodeStatus::Retired);
  EXPECT_EQ(gone.point_count, 0);
  EXPECT_FALSE(store->geometry(b));
  EXPECT_TRUE(store->observations(b).empty());
  ASSERT_EQ(store->observations(a).size(), 2u);
  EXPECT_EQ(store->observations(a)[0].frame, 4);
  EXPECT_TRUE(store->parent_edges(b).empty());
  EXPECT_TRUE(store->child_edges(b).empty());  // h's edge to b went with it; ingest rewrites h's
  EXPECT_TRUE(store->candidates(b).empty());
  ASSERT_EQ(store->candidates(h).size(), 1u);  // the candidate row naming b went too
  EXPECT_EQ(store->candidates(h)[0].parent_id, a);
  EXPECT_EQ(store->candidate_history(a).size(), 1u);
  EXPECT_EQ(*store->merged_into(b), (NodeMerge{b, a, 12}));
  EXPECT_FALSE(store->merged_into(a));

  store->merge_node({a, c, 30});
  EXPECT_EQ(store->merge_chain(b), (std::vector<NodeMerge>{{b, a, 12}, {a, c, 30}}));
  EXPECT_EQ(store->merge_chain(c), std::vector<NodeMerge>{});
  EXPECT_EQ(store->merges(scene), (std::vector<NodeMerge>{{b, a, 12}, {a, c, 30}}));
  EXPECT_EQ(store->observations(c).size(), 2u);
  // Into a node that was itself merged away, or across scenes: refused.
  try {
    store->merge_node({h, a, 31});
    FAIL();
  } catch (const StoreError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot merge node " + std::to_string(h) + " into node " + std::to_string(a) +
                                         ", which was itself merged away");
  }
  EXPECT_EQ(store->get_node(h).status, NodeStatus::Active);
}

TEST_F(StoreCrud, MergeOfTwoNodesSeenInOneFrameKeepsOneSightingPerFrame) {
  // Reconciliation may merge two nodes that both took a detection of frame 7
  // (a wrong association: a door taken by a second cabinet node). The
  // survivor keeps one sighting of frame 7: the union of the two boxes and
  // the better score, its own camera; the other frames move over as they are.
  const NodeId a = add("cabinet", Role::Object, 0), b = add("cabinet", Role::Object, 0.1);
  Observation o;
  o.node_id = a;
  o.frame = 7;
  o.box2d = {10, 20, 100, 80};
  o.score = 0.6;
  o.camera_position = {1, 2, 3};
  o.view_direction = {0, 0, 1};
  store->add_observation(o);
  o.frame = 8;
  store->add_observation(o);
  o.node_id = b;
  o.frame = 7;
  o.box2d = {40, 10, 90, 120};
  o.score = 0.9;
  o.camera_position = {1, 2, 3};
  o.view_direction = {0, 1, 0};
  store->add_observation(o);
  o.frame = 9;
  o.score = 0.5;
  store->add_observation(o);
  store->merge_node({b, a, 9});
  const std::vector<Observation> obs = store->observations(a);
  ASSERT_EQ(obs.size(), 3u);
  EXPECT_EQ(obs[0].frame, 7);
  EXPECT_EQ(obs[0].box2d, Eigen::Vector4d(10, 10, 100, 120));
  EXPECT_DOUBLE_EQ(obs[0].score, 0.9);
  EXPECT_EQ(obs[0].view_direction, Eigen::Vector3d(0, 0, 1));  // the survivor's
  EXPECT_EQ(obs[1].frame, 8);
  EXPECT_EQ(obs[1].box2d, Eigen::Vector4d(10, 20, 100, 80));
  EXPECT_EQ(obs[2].frame, 9);
  EXPECT_EQ(obs[2].box2d, Eigen::Vector4d(40, 10, 90, 120));
  EXPECT_DOUBLE_EQ(obs[2].score, 0.5);
  EXPECT_TRUE(store->observations(b).empty());
  EXPECT_EQ(store->get_node(b).status, NodeStatus::Retired);
}

TEST_F(StoreCrud, RejectsInvalidNodes) {
  Node n;
  n.scene_id = scene;
  n.label = "bad";
  n.box = {{1, 0, 0}, {0, 1, 1}};  // min > max
  EXPECT_THROW(store->add_node(n), StoreError);
  n.box = {{0, 0, 0}, {1, 1, 1}};
  n.centroid.x() = std::nan("");
  try {
    store->add_node(n);
    FAIL();
  } catch (const StoreError& e) {
    EXPECT_EQ(std::string(e.what()), "node 'bad' has a non-finite centroid, box or score");
  }
}

TEST_F(StoreCrud, EdgesCandidatesAndHistory) {
  const NodeId cab = add("cabinet", Role::Object, 0), drawer = add("drawer", Role::Carrier, 1),
               handle = add("handle", Role::Unit, 2);
  Edge e;
  e.child_id = handle;
  e.parent_id = drawer;
  e.relation = "pull to open";
  e.posterior = 0.8;
  e.log_odds = 2.5;
  e.decision = 2.27;
  e.status = EdgeStatus::Provisional;
  e.id = store->add_edge(e);
  e.scene_id = scene;
  EXPECT_EQ(store->parent_edges(handle), std::vector<Edge>{e});
  EXPECT_EQ(store->child_edges(drawer), std::vector<Edge>{e});
  EXPECT_THROW(store->add_edge(e), StoreError);  // same child, parent and kind

  std::vector<Candidate> cands = {{handle, drawer, 0.7, 2.5, 4, 2.14},
                                  {handle, cab, 0.2, 0.5, 2, -1.1},
                                  {handle, kNoNode, 0.1, 0.0, 0, -2.3}};
  store->set_candidates(handle, cands);
  EXPECT_EQ(store->candidates(handle), cands);  // ordered by probability
  store->set_candidates(handle, {cands[0]});    // replaces
  EXPECT_EQ(store->candidates(handle).size(), 1u);

  std::vector<CandidateSnapshot> hist = {{handle, 1, drawer, 0.5, 0.9}, {handle, 1, kNoNode, 0.5, 0.0},
                                         {handle, 2, drawer, 0.6, 1.8}};
  store->add_candidate_history(hist);
  EXPECT_EQ(store->candidate_history(handle), hist);
  EXPECT_EQ(store->scene_candidate_history(scene), hist);
}

TEST_F(StoreCrud, EdgeBetweenScenesIsRefused) {
  const NodeId a = add("cabinet", Role::Object, 0);
  Scene other;
  other.name = "bedroom";
  const SceneId s2 = store->add_scene(other);
  Node n;
  n.scene_id = s2;
  n.label = "knob";
  n.box = {{0, 0, 0}, {1, 1, 1}};
  const NodeId b = store->add_node(n);
  Edge e;
  e.child_id = b;
  e.parent_id = a;
  try {
    store->add_edge(e);
    FAIL();
  } catch (const StoreError& err) {
    EXPECT_NE(std::string(err.what()).find("joins nodes of different scenes"), std::string::npos);
  }
}

TEST_F(StoreCrud, GeometryAndObservationsRoundTrip) {
  const NodeId n = add("kettle", Role::Object, 0);
  PointCloud pc;
  for (int i = 0; i < 100; ++i) {
    pc.xyz.emplace_back(0.001f * i, 1.0f / (i + 1), -3.25f);
    pc.rgb.push_back({static_cast<std::uint8_t>(i), 200, 3});
  }
  store->set_geometry(n, pc);
  EXPECT_EQ(*store->geometry(n), pc);
  Observation o;
  o.node_id = n;
  o.frame = 12;
  o.box2d = {10, 20, 110.5, 220};
  o.score = 0.66;
  o.camera_position = {1, 2, 3};
  o.view_direction = {0, 0.6, 0.8};
  store->add_observation(o);
  EXPECT_EQ(store->observations(n), std::vector<Observation>{o});
  const StoreStats st = store->stats(scene);
  ASSERT_EQ(st.scenes.size(), 1u);
  EXPECT_EQ(st.scenes[0].points, 100);
  EXPECT_EQ(st.scenes[0].observations, 1);
}

// The points are replaced, not added to; an uncoloured cloud comes back
// without colours; a node without points has none.
TEST_F(StoreCrud, GeometryIsReplacedAndANodeWithoutPointsHasNone) {
  const NodeId a = add("kettle", Role::Object, 0), b = add("cup", Role::Object, 1);
  PointCloud first, second;
  first.xyz = {{1, 2, 3}, {4, 5, 6}};
  first.rgb = {{1, 2, 3}, {4, 5, 6}};
  second.xyz = {{-1.5f, 0.25f, 7}};
  store->set_geometry(a, first);
  store->set_geometry(a, second);
  EXPECT_EQ(*store->geometry(a), second);
  EXPECT_TRUE(store->geometry(a)->rgb.empty());
  EXPECT_FALSE(store->geometry(b));
  EXPECT_FALSE(store->geometry(a + b + 100));
  EXPECT_EQ(store->stats(scene).scenes[0].points, 1);
}

TEST_F(StoreCrud, SettingThePointsOfAMissingNodeNamesIt) {
  const NodeId a = add("kettle", Role::Object, 0);
  try {
    store->set_geometry(a + 41, PointCloud{{Eigen::Vector3f(1, 0, 0)}, {}});
    FAIL() << "set";
  } catch (const StoreError& e) {
    EXPECT_EQ(e.kind(), StoreError::Kind::NotFound) << e.what();
    EXPECT_EQ(std::string(e.what()), "cannot set the points of node " + std::to_string(a + 41) +
                                         ": no node with that id in '" + store->path() + "'");
  }
}

// A point list with a colour count that is neither 0 nor its point count is
// refused before any write, naming the node; add_nodes writes none of the batch.
TEST_F(StoreCrud, PointsWithTheWrongColourCountAreRefusedNamingTheNode) {
  const NodeId a = add("kettle", Role::Object, 0);
  PointCloud bad;
  bad.xyz = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
  bad.rgb = {{1, 2, 3}};
  try {
    store->set_geometry(a, bad);
    FAIL() << "set";
  } catch (const StoreError& e) {
    EXPECT_EQ(e.kind(), StoreError::Kind::Invalid);
    EXPECT_EQ(std::string(e.what()), "points of node " + std::to_string(a) +
                                         ": 3 points but 1 colours (give one colour per point, or none)");
  }
  EXPECT_FALSE(store->geometry(a));
  Node n = store->get_node(a);
  n.label = "lid";
  try {
    store->add_nodes({n, n}, {PointCloud{}, bad});
    FAIL() << "add_nodes";
  } catch (const StoreError& e) {
    EXPECT_EQ(e.kind(), StoreError::Kind::Invalid);
    EXPECT_EQ(std::string(e.what()),
              "points of node 1 of the batch ('lid'): 3 points but 1 colours (give one colour per point, or none)");
  }
  EXPECT_EQ(store->nodes(scene).size(), 1u);
}

// A damaged points blob in the file: reading the node's points says which
// node and what is wrong (Corrupt); the node rows still read.
TEST_F(StoreCrud, ADamagedPointBlobIsReportedNamingTheNode) {
  FSG_SQLITE_ONLY();
  const NodeId a = add("kettle", Role::Object, 0);
  store->set_geometry(a, PointCloud{{Eigen::Vector3f(1, 0, 0)}, {}});
  {
    sql::Database raw(store->path(), sql::Database::Mode::ReadWrite);
    raw.exec("UPDATE nodes SET geometry = x'4653475001000000' WHERE id = " + std::to_string(a));
  }
  try {
    store->geometry(a);
    FAIL() << "read";
  } catch (const StoreError& e) {
    EXPECT_EQ(e.kind(), StoreError::Kind::Corrupt);
    EXPECT_EQ(std::string(e.what()),
              "database '" + store->path() + "': points of node " + std::to_string(a) +
                  ": point blob has no FSGP header");
  }
  EXPECT_EQ(store->nodes(scene).size(), 1u);
}

TEST_F(StoreCrud, UncommittedTransactionRollsBack) {
  {
    Store::Transaction tx(*store);
    add("ghost", Role::Object, 5);
    // no commit
  }
  EXPECT_TRUE(store->nodes(scene).empty());
  {
    Store::Transaction tx(*store);
    add("real", Role::Object, 5);
    tx.commit();
  }
  EXPECT_EQ(store->nodes(scene).size(), 1u);
}

// Store::data_version(), what readers that keep snapshots (the viewer, the
// Python module, the MCP server) poll: another connection's commit changes
// it; reads, a rolled-back transaction and a failed write do not. On the
// server it is a counter in the database (migration 5): one more per
// committed write transaction, the same for every connection, and deaf to
// other databases' writes (a snapshot's xmax, before, moved with them too).
TEST_F(StoreCrud, DataVersionMovesOnAnotherConnectionsCommitAndNothingElse) {
  Store reader = Store::open(test::store_address(tmp, "crud.fsg"), OpenOptions{OpenOptions::Mode::ReadOnly});
  const std::int64_t v0 = reader.data_version();
  for (int i = 0; i < 3; ++i) {
    (void)reader.nodes(scene);
    (void)reader.scenes();
    (void)reader.stats();
    (void)reader.read_scene_graph(scene, true);
    (void)store->nodes(scene);
  }
  EXPECT_EQ(reader.data_version(), v0) << "reads moved it";

  add("cabinet", Role::Object, 0);  // a write of its own (no explicit transaction)
  const std::int64_t v1 = reader.data_version();
  EXPECT_NE(v1, v0);
  EXPECT_EQ(reader.data_version(), v1);
  {
    Store::Transaction tx(*store);
    add("ghost", Role::Object, 5);
    add("ghost", Role::Object, 6);
    // rolled back
  }
  EXPECT_EQ(reader.data_version(), v1) << "a rolled-back transaction moved it";
  Node bad;
  bad.scene_id = scene + 1000;  // no such scene: the foreign key refuses it
  bad.label = "stray";
  bad.box = {{0, 0, 0}, {1, 1, 1}};
  bad.centroid = bad.box.center();
  EXPECT_THROW(store->add_node(bad), StoreError);
  EXPECT_EQ(reader.data_version(), v1) << "a failed write moved it";
  {
    Store::Transaction tx(*store);
    add("drawer", Role::Carrier, 1);
    add("knob", Role::Unit, 2);
    tx.commit();
  }
  const std::int64_t v2 = reader.data_version();
  EXPECT_NE(v2, v1);
  {
    // The transaction's first writes are in a savepoint that rolls back (the
    // graph names node 7 twice, after its scene and first node went in); its
    // later write still counts once the transaction commits.
    Store::Transaction tx(*store);
    SceneGraph twice;
    twice.scene.name = "twice";
    twice.scene.up = {0, 0, 1};
    twice.nodes = {test::box_node(7, "a", Role::Object, {0, 0, 0}, {1, 1, 1}),
                   test::box_node(7, "b", Role::Object, {2, 0, 0}, {3, 1, 1})};
    EXPECT_THROW(store->write_scene_graph(twice), StoreError);
    add("handle", Role::Unit, 3);
    tx.commit();
  }
  EXPECT_FALSE(store->find_scene("twice"));
  const std::int64_t v3 = reader.data_version();
  EXPECT_NE(v3, v2) << "a commit after a rolled-back savepoint did not move it";
  if (test::testing_postgres()) {
    // Exactly one step per committed transaction, whatever it wrote; every connection reads the same.
    EXPECT_EQ(v1, v0 + 1);
    EXPECT_EQ(v2, v1 + 1);
    EXPECT_EQ(v3, v2 + 1);
    EXPECT_EQ(store->data_version(), v3);
    EXPECT_EQ(Store::open(test::store_address(tmp, "crud.fsg")).data_version(), v3);
    // Another database on the same server takes a write: this one's version stays.
    Store other = Store::open(test::new_pg_database(), OpenOptions{OpenOptions::Mode::Create});
    other.add_scene(Scene{0, "elsewhere", {0, 0, 1}, std::nullopt, "", ""});
    EXPECT_EQ(reader.data_version(), v3) << "another database's write moved it";
  }
}

TEST_F(StoreCrud, DeletingASceneCascadesAndCleansTheRtree) {
  const NodeId a = add("cabinet", Role::Object, 0), b = add("knob", Role::Unit, 0.05);
  Edge e;
  e.child_id = b;
  e.parent_id = a;
  store->add_edge(e);
  store->set_candidates(b, {{b, a, 1.0, 1.0, 1, 1.0}});
  store->delete_scene(scene);
  EXPECT_FALSE(store->find_node(a));
  EXPECT_TRUE(store->candidates(b).empty());
  EXPECT_TRUE(store->nodes_overlapping(scene, {{-10, -10, -10}, {10, 10, 10}}).empty());
  EXPECT_EQ(store->check_integrity(), "ok");
}
