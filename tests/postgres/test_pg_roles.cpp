// The role set of scripts/pg-roles.sql: a writer creates and extends scenes,
// a reader is refused on every write path with StoreError ReadOnly, and no
// role gets in without its password.
#include "storage/interchange/graph_json.h"
#include "storage/store.h"
#include "tests/ingest/box_sequence.h"
#include "tests/postgres/pg_graphs.h"
#include "tests/test_support.h"

#include <functional>

using namespace fsg;

namespace {

using K = StoreError::Kind;

using test::pg_database_with_roles;

Node node_in(SceneId scene, const std::string& label, double x) {
  Node n = test::box_node(0, label, Role::Object, {x, 0, 0}, {x + 1, 1, 1});
  n.scene_id = scene;
  return n;
}

}  // namespace

TEST(PgRoles, AWriterCreatesAndExtendsScenes) {
  FSG_REQUIRE_PG();
  const std::string db = pg_database_with_roles();
  Store w = Store::open(test::pg_address_as(db, "fsg_robot"), OpenOptions{OpenOptions::Mode::ReadWrite});
  Store::Transaction tx(w);
  const SceneId s = w.add_scene(Scene{0, "robot-scene", {0, 0, 1}, std::nullopt, "", ""});
  const NodeId a = w.add_node(node_in(s, "table", 0));
  const NodeId b = w.add_node(node_in(s, "cup", 0.2));
  Edge e;
  e.child_id = b;
  e.parent_id = a;
  w.add_edge(e);
  w.add_nodes({node_in(s, "chair", 3)});
  tx.commit();
  w.merge_node({w.add_node(node_in(s, "cup", 0.3)), b, 4});
  EXPECT_EQ(w.nodes(s).size(), 4u);
  EXPECT_EQ(w.edges(s).size(), 1u);
}

TEST(PgRoles, TheReaderIsRefusedOnEveryWritePath) {
  FSG_REQUIRE_PG();
  const std::string db = pg_database_with_roles();
  SceneId s = 0;
  NodeId a = 0, b = 0;
  std::int64_t edge = 0;
  {
    Store w = Store::open(test::pg_address_as(db, "fsg_robot"));
    s = w.add_scene(Scene{0, "k", {0, 0, 1}, std::nullopt, "", ""});
    a = w.add_node(node_in(s, "table", 0));
    b = w.add_node(node_in(s, "cup", 0.2));
    Edge e;
    e.child_id = b;
    e.parent_id = a;
    edge = w.add_edge(e);
  }
  // Opened for writing, as a writer would: the server refuses each write.
  Store r = Store::open(test::pg_address_as(db, "fsg_planner"), OpenOptions{OpenOptions::Mode::ReadWrite});
  ASSERT_EQ(r.nodes(s).size(), 2u);  // reading works
  Node moved = r.get_node(a);
  moved.label = "desk";
  Edge e = r.edges(s).at(0);
  Store::IngestState st;
  st.scene_id = s;
  SceneGraph g = r.read_scene_graph(s, true);
  g.scene.name = "copy";
  const std::vector<std::pair<std::string, std::function<void()>>> writes = {
      {"add_scene", [&] { r.add_scene(Scene{0, "new", {0, 0, 1}, std::nullopt, "", ""}); }},
      {"update_scene", [&] { r.update_scene(r.get_scene("k")); }},
      {"delete_scene", [&] { r.delete_scene(s); }},
      {"add_node", [&] { r.add_node(node_in(s, "x", 5)); }},
      {"add_nodes", [&] { r.add_nodes({node_in(s, "x", 5), node_in(s, "y", 6)}); }},
      {"update_node", [&] { r.update_node(moved); }},
      {"set_existence", [&] { r.set_existence(a, 0.5, false); }},
      {"merge_node", [&] { r.merge_node({b, a, 3}); }},
      {"add_edge", [&] {
         Edge e2;
         e2.scene_id = s;
         e2.child_id = a;
         e2.parent_id = b;
         r.add_edge(e2);
       }},
      {"update_edge", [&] { r.update_edge(e); }},
      {"delete_edges_of_child", [&] { r.delete_edges_of_child(b); }},
      {"set_candidates", [&] { r.set_candidates(b, {{b, a, 1.0, 1.0, 1, 1.0}}); }},
      {"add_candidate_history", [&] { r.add_candidate_history({{b, 1, a, 0.5, 0.0}}); }},
      {"set_geometry", [&] {
         PointCloud pc;
         pc.xyz.push_back(Eigen::Vector3f(1.f, 2.f, 3.f));
         r.set_geometry(a, pc);
       }},
      {"add_observation", [&] { r.add_observation(Observation{a, 1}); }},
      {"write_scene_graph", [&] { r.write_scene_graph(g); }},
      {"save_ingest_state", [&] { r.save_ingest_state(st); }},
      {"a transaction's writes", [&] {
         Store::Transaction tx(r);
         r.add_node(node_in(s, "z", 9));
         tx.commit();
       }},
  };
  for (const auto& [what, write] : writes) {
    try {
      write();
      ADD_FAILURE() << what << ": the reader wrote";
    } catch (const StoreError& err) {
      EXPECT_EQ(err.kind(), K::ReadOnly) << what << ": " << err.what();
      const std::string msg = err.what();
      EXPECT_NE(msg.find("permission denied for "), std::string::npos) << what << ": " << msg;
      EXPECT_NE(msg.find("(role 'fsg_planner' may not write here: it is a reader"), std::string::npos) << what << ": " << msg;
    }
  }
  // Nothing changed.
  Store check = Store::open(db);
  EXPECT_EQ(check.scenes().size(), 1u);
  EXPECT_EQ(check.nodes(s).size(), 2u);
  EXPECT_EQ(check.get_node(a).label, "table");
  EXPECT_EQ(check.edges(s).size(), 1u);
  EXPECT_EQ(check.edges(s)[0].id, edge);
  // The commands that write (import, ingest, push) say the same, and exit 1.
  test::TempDir tmp;
  test::write_box_sequence(tmp.path("seq"), "kitchen", test::small_kitchen(), test::box_camera(160, 120), 4);
  ASSERT_EQ(test::run_fsg("import " + tmp.path("robot.fsg") + " " +
                          test::quoted(test::source_path("examples/kitchen-graph.json")))
                .exit_code,
            0);
  const std::string planner = test::quoted(test::pg_address_as(db, "fsg_planner"));
  for (const std::string& command :
       {"import " + planner + " " + test::quoted(test::source_path("examples/kitchen-graph.json")),
        "ingest " + planner + " " + tmp.path("seq") + " --quiet", "push " + tmp.path("robot.fsg") + " " + planner}) {
    const test::CommandResult cli = test::run_fsg(command);
    EXPECT_EQ(cli.exit_code, 1) << command << ": " << cli.err;
    EXPECT_NE(cli.err.find("may not write here"), std::string::npos) << command << ": " << cli.err;
  }
  EXPECT_EQ(Store::open(db).scenes().size(), 1u);
}

TEST(PgRoles, NoRoleGetsInWithoutItsPassword) {
  FSG_REQUIRE_PG();
  const std::string db = pg_database_with_roles();
  for (const char* role : {"fsg_admin", "fsg_robot", "fsg_planner"}) {
    const test::CommandResult r =
        test::run_shell("PGPASSFILE=/dev/null \"$FSG\" scenes " + test::quoted(test::pg_address_as(db, role)));
    EXPECT_EQ(r.exit_code, 1) << role << ": " << r.out;
    EXPECT_NE(r.err.find("fe_sendauth: no password supplied"), std::string::npos) << role << ": " << r.err;
  }
}
