// The PostgreSQL backend itself: opening (schema, versions, refusals), the
// address as messages print it, and the same answers as the SQLite file.
#include "storage/interchange/graph_json.h"
#include "storage/postgres/pg_connection.h"
#include "storage/postgres/pg_schema.h"
#include "storage/postgres/pg_spatial_index.h"
#include "storage/store.h"
#include "tests/test_support.h"

#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>

using namespace fsg;
using fsg::test::TempDir;

namespace {

using K = StoreError::Kind;

StoreError open_error(const std::string& address, OpenOptions::Mode mode) {
  try {
    Store::open(address, OpenOptions{mode});
  } catch (const StoreError& e) {
    return e;
  }
  ADD_FAILURE() << "opening " << address << " did not fail";
  return StoreError(K::Io, "");
}

// fsg_admin's password, from the cluster's pgpass file.
std::string admin_password() {
  std::ifstream in(std::getenv("PGPASSFILE") ? std::getenv("PGPASSFILE") : "");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("*:*:*:fsg_admin:", 0) == 0) return line.substr(16);
  return "";
}

}  // namespace

TEST(PgStore, AnEmptyDatabaseGetsTheSchemaAndReopensReadOnly) {
  FSG_REQUIRE_PG();
  const std::string db = test::new_pg_database();
  // Read-only never writes: an empty database is refused, naming fsg init.
  const StoreError e = open_error(db, OpenOptions::Mode::ReadOnly);
  EXPECT_EQ(e.kind(), K::NotFsg);
  EXPECT_NE(std::string(e.what()).find("is an empty PostgreSQL database, not an fsg database (create one with `fsg init "),
            std::string::npos)
      << e.what();
  {
    Store s = Store::open(db, OpenOptions{OpenOptions::Mode::Create});
    EXPECT_EQ(s.schema_version(), Store::code_schema_version());
    EXPECT_EQ(pg_schema::latest_version(), Store::code_schema_version());  // one numbering for both backends
    EXPECT_EQ(s.path(), db);
    s.add_scene(Scene{0, "k", {0, 0, 1}, std::nullopt, "", ""});
  }
  Store r = Store::open(db, OpenOptions{OpenOptions::Mode::ReadOnly});
  ASSERT_EQ(r.scenes().size(), 1u);
  EXPECT_EQ(r.check_integrity(), "ok");
  try {
    r.add_scene(Scene{0, "k2", {0, 0, 1}, std::nullopt, "", ""});
    FAIL() << "a read-only store wrote";
  } catch (const StoreError& w) {
    EXPECT_EQ(w.kind(), K::ReadOnly);
    EXPECT_NE(std::string(w.what()).find("read-only transaction"), std::string::npos) << w.what();
  }
}

TEST(PgStore, AVersionFourStoreMigratesToLabelVotesKeepingItsNodes) {
  FSG_REQUIRE_PG();
  const std::string db = test::new_pg_database();
  {
    // A version-4 store (before label votes) with an ingested node.
    pg::Connection c(db, db);
    c.exec("BEGIN");
    pg_schema::migrate_in_transaction(c, 0, 4);
    c.exec("INSERT INTO scenes(name, up_x, up_y, up_z) VALUES ('kitchen', 0, 0, 1)");
    c.exec("INSERT INTO nodes(scene_id, role, label, score, cx, cy, cz, min_x, min_y, min_z, max_x, max_y, max_z, "
           "observation_count, existence) SELECT id, 0, 'stove', 0.8, 1, 1, 1, 0, 0, 0, 2, 2, 2, 6, 0.75 FROM scenes");
    c.exec("COMMIT");
  }
  Store s = Store::open(db, OpenOptions{OpenOptions::Mode::ReadWrite});
  EXPECT_EQ(s.schema_version(), 7);
  test::expect_migrated_stove_node_takes_votes(s);
}

TEST(PgStore, OlderSchemasMigrateNewerAndForeignOnesAreRefused) {
  FSG_REQUIRE_PG();
  const std::string old_db = test::new_pg_database();
  {
    // A version-2 store (what an older fsg wrote), with a scene in it.
    pg::Connection c(old_db, old_db);
    c.exec("BEGIN");
    pg_schema::migrate_in_transaction(c, 0, 2);
    c.exec("INSERT INTO scenes(name, up_x, up_y, up_z) VALUES ('old', 0, 0, 1)");
    c.exec("COMMIT");
  }
  const StoreError ro = open_error(old_db, OpenOptions::Mode::ReadOnly);
  EXPECT_EQ(ro.kind(), K::ReadOnly);
  EXPECT_NE(std::string(ro.what()).find("has schema version 2, older than this fsg's 7; read commands never write: "
                                        "migrate it with `fsg init "),
            std::string::npos)
      << ro.what();
  {
    Store s = Store::open(old_db, OpenOptions{OpenOptions::Mode::ReadWrite});
    EXPECT_EQ(s.schema_version(), 7);
    const Scene old = s.get_scene("old");
    EXPECT_EQ(old.world_to_scene.w(), 1.0);  // migration 3's default
  }
  test::pg_admin_sql(old_db, "UPDATE fsg_meta SET schema_version = 99");
  const StoreError too_new = open_error(old_db, OpenOptions::Mode::ReadWrite);
  EXPECT_EQ(too_new.kind(), K::TooNew);
  EXPECT_NE(std::string(too_new.what()).find("has schema version 99, newer than this fsg supports (7)"),
            std::string::npos);

  const std::string foreign = test::new_pg_database();
  test::pg_admin_sql(foreign, "CREATE TABLE invoices(id int)");
  const StoreError nf = open_error(foreign, OpenOptions::Mode::ReadWrite);
  EXPECT_EQ(nf.kind(), K::NotFsg);
  EXPECT_NE(std::string(nf.what()).find("is a PostgreSQL database but not an fsg database (schema 'public' has tables "
                                        "and no fsg_meta)"),
            std::string::npos)
      << nf.what();
}

TEST(PgStore, MessagesNameTheServerButNeverThePassword) {
  FSG_REQUIRE_PG();
  const std::string db = test::new_pg_database();
  const std::string pw = admin_password();
  ASSERT_FALSE(pw.empty());
  // A working address with the password in it: path() and messages leave it out.
  std::string with_pw = db;
  with_pw.replace(with_pw.find("fsg_admin@"), 10, "fsg_admin:" + pw + "@");
  {
    Store s = Store::open(with_pw, OpenOptions{OpenOptions::Mode::Create});
    EXPECT_EQ(s.path(), db);
    try {
      s.get_scene("nope");
      FAIL();
    } catch (const StoreError& e) {
      EXPECT_EQ(std::string(e.what()).find(pw), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("no scene named 'nope' in '" + db + "'"), std::string::npos) << e.what();
    }
  }
  // A wrong password, in the user part and as a parameter: refused, not printed.
  for (const std::string& bad : {"postgresql://fsg_admin:wrong-secret@/postgres?host=" + std::string(getenv("FSG_PG_SOCKET")),
                                 "postgresql://fsg_admin@/postgres?password=wrong-secret&host=" + std::string(getenv("FSG_PG_SOCKET"))}) {
    const StoreError e = open_error(bad, OpenOptions::Mode::ReadWrite);
    EXPECT_EQ(e.kind(), K::Io);
    const std::string what = e.what();
    EXPECT_EQ(what.find("wrong-secret"), std::string::npos) << what;
    EXPECT_NE(what.find("cannot connect to PostgreSQL server 'postgresql://fsg_admin@/postgres"), std::string::npos) << what;
    EXPECT_NE(what.find("password authentication failed for user \"fsg_admin\""), std::string::npos) << what;
  }
  // No server there; no such database.
  const StoreError gone = open_error("postgresql://fsg_admin@/postgres?host=/nonexistent-fsg-socket", OpenOptions::Mode::ReadWrite);
  EXPECT_EQ(gone.kind(), K::Io);
  EXPECT_NE(std::string(gone.what()).find("/nonexistent-fsg-socket"), std::string::npos) << gone.what();
  const StoreError missing = open_error(
      "postgresql://fsg_admin@/nodb_here?host=" + std::string(getenv("FSG_PG_SOCKET")), OpenOptions::Mode::ReadWrite);
  EXPECT_EQ(missing.kind(), K::NotFound);
  EXPECT_NE(std::string(missing.what()).find("database \"nodb_here\" does not exist"), std::string::npos) << missing.what();
}

TEST(PgStore, RedactionKeepsEverythingButThePassword) {
  EXPECT_EQ(pg::redact_address("postgresql://robot:s3cr%40t@db.example:5432/fleet?sslmode=require"),
            "postgresql://robot@db.example:5432/fleet?sslmode=require");
  EXPECT_EQ(pg::redact_address("postgres://u@h/d?password=x&host=/tmp/s"), "postgres://u@h/d?host=/tmp/s");
  EXPECT_EQ(pg::redact_address("postgresql:///fleet?host=/run/pg&password=x"), "postgresql:///fleet?host=/run/pg");
  EXPECT_EQ(pg::redact_address("postgresql://h:5432/d"), "postgresql://h:5432/d");  // a port is not a password
  EXPECT_TRUE(Store::is_server_address("postgresql://x"));
  EXPECT_TRUE(Store::is_server_address("postgres://x"));
  EXPECT_FALSE(Store::is_server_address("postgresql:x.fsg"));
  EXPECT_FALSE(Store::is_server_address("./postgresql://x"));
  // check_path lets an address through and still refuses what it refused.
  EXPECT_NO_THROW(Store::check_path("postgresql://robot@db.example/fleet"));
  EXPECT_THROW(Store::check_path(std::string("postgresql://h/d\0x", 18)), StoreError);
  EXPECT_THROW(Store::check_path(""), StoreError);
  EXPECT_THROW(Store::check_path(":memory:"), StoreError);
}

// The same random scene in a file and on the server: every look-up gives the
// same ids in the same order with the same distances, ties included.
namespace {

using Layout = pg_spatial_index::Layout;

bool postgis_available(const std::string& address) {
  pg::Connection c(address, "test");
  return c.exec("SELECT count(*) FROM pg_available_extensions WHERE name = 'postgis'").int64(0, 0) > 0;
}

Layout layout_of(const std::string& address) {
  pg::Connection c(address, "test");
  return pg_spatial_index::detect(c);
}

// A new fsg database on the server with the spatial index in `layout`.
std::string database_with(Layout layout) {
  const std::string db = test::new_pg_database();
  Store::open(db, OpenOptions{OpenOptions::Mode::Create});
  pg_spatial_index::convert(db, layout);
  EXPECT_EQ(layout_of(db), layout);
  return db;
}

// Both index layouts answer as the file does: ids, order and distances, ties included.
void expect_spatial_lookups_as_sqlite(Layout layout) {
  TempDir tmp;
  Store lite = Store::open(tmp.path("s.fsg"), OpenOptions{OpenOptions::Mode::Create});
  Store pgs = Store::open(database_with(layout), OpenOptions{OpenOptions::Mode::Create});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 10);
  std::vector<Node> bulk;
  for (Store* s : {&lite, &pgs}) s->add_scene(Scene{0, "s", {0, 0, 1}, std::nullopt, "", ""});
  for (int i = 0; i < 600; ++i) {
    // Coordinates on a 0.5 grid make many equal distances and touching boxes.
    const Eigen::Vector3d lo(std::floor(u(rng)) * 0.5, std::floor(u(rng)) * 0.5, 0.1 * i);
    Node n = test::box_node(0, "n" + std::to_string(i), Role::Object, lo, lo + Eigen::Vector3d(0.5, 0.5, 0.5));
    n.scene_id = 1;
    if (i % 2) n.centroid = {std::floor(u(rng)), std::floor(u(rng)), 1.0 / 3.0};
    if (i < 300) {
      EXPECT_EQ(lite.add_node(n), pgs.add_node(n));
    } else {
      bulk.push_back(n);
    }
  }
  EXPECT_EQ(lite.add_nodes(bulk), pgs.add_nodes(bulk));
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector3d p(std::floor(u(rng)), std::floor(u(rng)), q % 3 ? 1.0 / 3.0 : u(rng) * 6);
    const Box3 box{p, p + Eigen::Vector3d(u(rng) / 4, u(rng) / 4, u(rng))};
    EXPECT_EQ(lite.nodes_overlapping(1, box), pgs.nodes_overlapping(1, box)) << q;
    const double r = q % 4 == 0 ? 1.0 : u(rng) / 3;
    EXPECT_EQ(lite.nodes_within(1, p, r), pgs.nodes_within(1, p, r)) << q;
    const std::size_t k = 1 + static_cast<std::size_t>(q % 17);
    EXPECT_EQ(lite.nearest_nodes(1, p, k), pgs.nearest_nodes(1, p, k)) << q;
  }
  EXPECT_EQ(lite.nearest_nodes(1, {0, 0, 0}, 10000).size(), 600u);
  EXPECT_EQ(lite.nearest_nodes(1, {0, 0, 0}, 10000), pgs.nearest_nodes(1, {0, 0, 0}, 10000));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(lite.nodes_within(1, {1, 2, 3}, inf), pgs.nodes_within(1, {1, 2, 3}, inf));
  EXPECT_EQ(pgs.nodes_within(1, {1, 2, 3}, inf).size(), 600u);
  EXPECT_TRUE(pgs.nodes_overlapping(2, Box3{{0, 0, 0}, {10, 10, 60}}).empty());  // no such scene
  EXPECT_TRUE(pgs.nearest_nodes(2, {0, 0, 0}, 3).empty());
}

}  // namespace

TEST(PgStore, SpatialLookUpsAnswerExactlyAsTheSqliteFileDoesOnCube) {
  FSG_REQUIRE_PG();
  expect_spatial_lookups_as_sqlite(Layout::Cube);
}

TEST(PgStore, SpatialLookUpsAnswerExactlyAsTheSqliteFileDoesOnPostgis) {
  FSG_REQUIRE_PG();
  if (!postgis_available(test::new_pg_database())) GTEST_SKIP() << "PostGIS is not installed on the test server (postgresql-15-postgis-3)";
  expect_spatial_lookups_as_sqlite(Layout::Postgis);
}

// fsg init picks PostGIS where an administrator created the extension, cube elsewhere.
TEST(PgStore, ANewDatabaseGetsPostgisWhereTheExtensionIsElseCube) {
  FSG_REQUIRE_PG();
  const std::string plain = test::new_pg_database();
  test::pg_admin_sql(plain, "DROP EXTENSION IF EXISTS postgis");
  Store::open(plain, OpenOptions{OpenOptions::Mode::Create});
  EXPECT_EQ(layout_of(plain), Layout::Cube);
  if (!postgis_available(plain)) GTEST_SKIP() << "PostGIS is not installed on the test server (postgresql-15-postgis-3)";
  const std::string with = test::new_pg_database();
  test::pg_admin_sql(with, "CREATE EXTENSION IF NOT EXISTS postgis");
  Store::open(with, OpenOptions{OpenOptions::Mode::Create});
  EXPECT_EQ(layout_of(with), Layout::Postgis);
  // Opening again keeps it; the cube columns are gone.
  Store again = Store::open(with, OpenOptions{OpenOptions::Mode::Create});
  EXPECT_EQ(layout_of(with), Layout::Postgis);
}

// The bundled kitchen written into both: the fsg-graph JSON of each is the same text.
TEST(PgStore, TheKitchenReadsBackAsTheSameGraphJson) {
  FSG_REQUIRE_PG();
  TempDir tmp;
  Store lite = Store::open(tmp.path("k.fsg"), OpenOptions{OpenOptions::Mode::Create});
  Store pgs = Store::open(test::new_pg_database(), OpenOptions{OpenOptions::Mode::Create});
  for (const SceneGraph& g : read_graph_json_file(test::source_path("examples/kitchen-graph.json"))) {
    lite.write_scene_graph(g);
    pgs.write_scene_graph(g);
  }
  const std::string a = write_graph_json({lite.read_scene_graph(1, true)}, true);
  const std::string b = write_graph_json({pgs.read_scene_graph(1, true)}, true);
  EXPECT_EQ(a, b);
  EXPECT_GT(a.size(), 1000u);
  const StoreStats sa = lite.stats(), sb = pgs.stats();
  ASSERT_EQ(sb.scenes.size(), 1u);
  EXPECT_EQ(sa.scenes[0].nodes, sb.scenes[0].nodes);
  EXPECT_EQ(sa.scenes[0].edges, sb.scenes[0].edges);
  EXPECT_EQ(sa.scenes[0].candidates, sb.scenes[0].candidates);
  EXPECT_EQ(sa.scenes[0].points, sb.scenes[0].points);
  EXPECT_EQ(sa.scenes[0].bounds.min, sb.scenes[0].bounds.min);
  EXPECT_EQ(sa.scenes[0].bounds.max, sb.scenes[0].bounds.max);
}

// Values the server holds that fsg cannot read are Corrupt, naming the server and what.
TEST(PgStore, UnreadableValuesAreReportedAsCorruption) {
  FSG_REQUIRE_PG();
  const std::string db = test::new_pg_database();
  Store s = Store::open(db, OpenOptions{OpenOptions::Mode::Create});
  const SceneId scene = s.add_scene(Scene{0, "k", {0, 0, 1}, std::nullopt, "", ""});
  Node n = test::box_node(0, "cup", Role::Object, {0, 0, 0}, {1, 1, 1});
  n.scene_id = scene;
  const NodeId id = s.add_node(n);
  PointCloud pc;
  pc.xyz.push_back(Eigen::Vector3f(1.f, 2.f, 3.f));
  s.set_geometry(id, pc);
  test::pg_admin_sql(db, "UPDATE node_geometry SET points = '\\x0001'::bytea");
  test::pg_admin_sql(db, "UPDATE nodes SET obb = '\\x00'::bytea");
  for (const auto& [what, read] : std::vector<std::pair<std::string, std::function<void()>>>{
           {"points of node " + std::to_string(id), [&] { s.geometry(id); }},
           {"oriented box blob has the wrong size", [&] { s.nodes(scene); }}}) {
    try {
      read();
      ADD_FAILURE() << what << ": read";
    } catch (const StoreError& e) {
      EXPECT_EQ(e.kind(), StoreError::Kind::Corrupt) << e.what();
      EXPECT_NE(std::string(e.what()).find("database '" + db + "': "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
}

// A writer waiting on another's row past its busy timeout gets Busy, and the
// other's transaction is untouched.
TEST(PgStore, AWriterBlockedPastItsTimeoutIsBusy) {
  FSG_REQUIRE_PG();
  const std::string db = test::new_pg_database();
  Store a = Store::open(db, OpenOptions{OpenOptions::Mode::Create});
  const SceneId scene = a.add_scene(Scene{0, "k", {0, 0, 1}, std::nullopt, "", ""});
  Node n = test::box_node(0, "cup", Role::Object, {0, 0, 0}, {1, 1, 1});
  n.scene_id = scene;
  n.id = a.add_node(n);
  OpenOptions quick;
  quick.busy_timeout_ms = 200;
  Store b = Store::open(db, quick);
  Store::Transaction tx(a);
  n.label = "mug";
  a.update_node(n);
  Node other = n;
  other.label = "glass";
  try {
    b.update_node(other);
    FAIL() << "the second writer did not wait";
  } catch (const StoreError& e) {
    EXPECT_EQ(e.kind(), StoreError::Kind::Busy) << e.what();
    EXPECT_NE(std::string(e.what()).find("canceling statement due to lock timeout"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(another writer holds what this needs; try again)"), std::string::npos);
  }
  tx.commit();
  EXPECT_EQ(b.get_node(n.id).label, "mug");
}

// Statistics that call the nodes table empty (a VACUUM after every row was
// deleted) made the foreign-key checks of a bulk insert's geometry scan the
// (scene_id, id) index per row; the owner's add_nodes analyzes the table first.
TEST(PgStore, ABulkInsertIntoATableTheStatisticsCallEmptyAnalyzesItFirst) {
  FSG_REQUIRE_PG();
  const std::string db = test::new_pg_database();
  const auto reltuples = [&] {
    pg::Connection c(db, "test");
    return c.exec("SELECT reltuples FROM pg_class WHERE oid = 'nodes'::regclass").real(0, 0);
  };
  Store s = Store::open(db, OpenOptions{OpenOptions::Mode::Create});
  const SceneId scene = s.add_scene(Scene{0, "s", {0, 0, 1}, std::nullopt, "", ""});
  const auto batch = [&](int n) {
    std::vector<Node> nodes;
    std::vector<PointCloud> clouds;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d lo(i * 0.01, 0, 0);
      nodes.push_back(test::box_node(0, "n", Role::Object, lo, lo + Eigen::Vector3d(0.01, 0.01, 0.01)));
      nodes.back().scene_id = scene;
      PointCloud pc;
      pc.xyz.push_back(lo.cast<float>());
      pc.rgb.push_back({1, 2, 3});
      clouds.push_back(pc);
    }
    return std::make_pair(nodes, clouds);
  };
  auto [few, few_points] = batch(10);
  s.add_nodes(few, few_points);
  s.delete_scene(scene);
  test::pg_admin_sql(db, "VACUUM nodes");
  EXPECT_EQ(reltuples(), 0.0);
  const SceneId again = s.add_scene(Scene{0, "t", {0, 0, 1}, std::nullopt, "", ""});
  auto [many, many_points] = batch(1500);
  for (Node& n : many) n.scene_id = again;
  {
    Store::Transaction tx(s);
    EXPECT_EQ(s.add_nodes(many, many_points).size(), 1500u);
    tx.commit();
  }
  EXPECT_EQ(reltuples(), 1500.0);
  EXPECT_EQ(s.nodes(again).size(), 1500u);
  // Small batches (an ingest's) leave the statistics to autovacuum.
  auto [more, more_points] = batch(10);
  for (Node& n : more) n.scene_id = again;
  s.add_nodes(more, more_points);
  EXPECT_EQ(reltuples(), 1500.0);
}
