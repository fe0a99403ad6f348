// Opening, creating, migrating and refusing databases.
#include "storage/internal/point_codec.h"
#include "storage/internal/schema.h"
#include "storage/store.h"
#include "tests/test_support.h"

#include <sqlite3.h>

#include <filesystem>

using namespace fsg;
using fsg::test::TempDir;

namespace {

Store create(const std::string& path) {
  OpenOptions o;
  o.mode = OpenOptions::Mode::Create;
  return Store::open(path, o);
}

std::string open_error(const std::string& path, OpenOptions::Mode mode = OpenOptions::Mode::ReadWrite) {
  OpenOptions o;
  o.mode = mode;
  try {
    Store::open(path, o);
  } catch (const StoreError& e) {
    return e.what();
  }
  return "(opened)";
}

// What a read-only open of a file at an older schema version says, word for word.
std::string older_schema_refusal(const std::string& path, int version) {
  return "database '" + path + "' has schema version " + std::to_string(version) +
         ", older than this fsg's 7; read commands never write: migrate it with `fsg init " + path + "`";
}

std::int64_t user_version(const std::string& path) {
  return sql::Database(path, sql::Database::Mode::ReadOnly).query_int64("PRAGMA user_version");
}

void raw_exec(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* err = nullptr;
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
  sqlite3_close(db);
}

Node sample_node(SceneId scene, int i) {
  Node n;
  n.scene_id = scene;
  n.label = "knob " + std::to_string(i);
  n.role = Role::Unit;
  n.box = {{0.1 * i, 0, 0}, {0.1 * i + 0.05, 0.05, 0.05}};
  n.centroid = n.box.center();
  return n;
}

}  // namespace

TEST(StoreSchema, CreatesAtLatestVersionWithWalAndApplicationId) {
  TempDir tmp;
  const std::string path = tmp.path("new.fsg");
  {
    Store s = create(path);
    EXPECT_EQ(s.schema_version(), Store::code_schema_version());
    EXPECT_EQ(Store::code_schema_version(), 7);
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA application_id", -1, &st, nullptr);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(st, 0), schema::kApplicationId);
  sqlite3_finalize(st);
  sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &st, nullptr);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(st, 0)), "wal");
  sqlite3_finalize(st);
  sqlite3_close(db);
}

TEST(StoreSchema, MigratesVersionOneDatabaseKeepingItsData) {
  TempDir tmp;
  const std::string path = tmp.path("old.fsg");
  test::write_old_database(path, 1,
                           {"INSERT INTO scenes(name, up_x, up_y, up_z) VALUES ('old', 0, 0, 1)",
                            "INSERT INTO nodes(scene_id, role, label, score, cx, cy, cz, min_x, min_y, min_z, max_x, "
                            "max_y, max_z) VALUES (1, 0, 'cabinet', 0.5, 1, 1, 1, 0, 0, 0, 2, 2, 2)"});
  EXPECT_EQ(user_version(path), 1);
  // Read-only cannot migrate and says which command does.
  EXPECT_EQ(open_error(path, OpenOptions::Mode::ReadOnly), older_schema_refusal(path, 1));
  Store s = Store::open(path);
  EXPECT_EQ(s.schema_version(), 7);
  const Scene scene = s.get_scene("old");
  const auto nodes = s.nodes(scene.id);
  ASSERT_EQ(nodes.size(), 1u);
  EXPECT_EQ(nodes[0].label, "cabinet");
  // The v1 trigger filled the R*Tree, and the v2 table exists.
  EXPECT_EQ(s.nodes_overlapping(scene.id, {{1, 1, 1}, {1, 1, 1}}), std::vector<NodeId>{nodes[0].id});
  Store::IngestState st;
  st.scene_id = scene.id;
  st.sequence_path = "seq";
  st.config_json = "{}";
  st.last_committed_frame = 7;
  s.save_ingest_state(st);
  EXPECT_EQ(s.ingest_state(scene.id)->last_committed_frame, 7);
}

TEST(StoreSchema, RefusesNewerSchemaVersion) {
  TempDir tmp;
  const std::string path = tmp.path("future.fsg");
  { create(path); }
  raw_exec(path, "PRAGMA user_version = 99");
  EXPECT_EQ(open_error(path), "database '" + path +
                                  "' has schema version 99, newer than this fsg supports (7); upgrade fsg to open it");
}

TEST(StoreSchema, MigratesVersionTwoDatabaseToExistenceAndMergeProvenance) {
  // A v2 store (before node existence and reconciliation) with two ingested
  // nodes and a sighting of each: after migrating, the nodes have no
  // existence (unknown) and are not tentative, and a merge can be recorded.
  TempDir tmp;
  const std::string path = tmp.path("v2.fsg");
  const std::string drawer =
      "INSERT INTO nodes(scene_id, role, label, score, cx, cy, cz, min_x, min_y, min_z, max_x, max_y, max_z, "
      "observation_count) VALUES (1, 1, 'drawer', 0.8, 1, 1, 1, 0, 0, 0, 2, 2, 2, 1)";
  test::write_old_database(path, 2,
                           {"INSERT INTO scenes(name, up_x, up_y, up_z) VALUES ('kitchen', 0, 0, 1)", drawer, drawer,
                            "INSERT INTO observations VALUES (1, 3, 0, 0, 10, 10, 0.8, 0, 0, 0, 0, 1, 0)",
                            "INSERT INTO observations VALUES (2, 9, 0, 0, 10, 10, 0.7, 0, 0, 0, 0, 1, 0)"});
  EXPECT_EQ(user_version(path), 2);
  Store s = Store::open(path);
  EXPECT_EQ(s.schema_version(), 7);
  const auto nodes = s.nodes(s.get_scene("kitchen").id);
  ASSERT_EQ(nodes.size(), 2u);
  for (const Node& n : nodes) {
    EXPECT_FALSE(n.existence);
    EXPECT_FALSE(n.tentative);
    EXPECT_EQ(n.status, NodeStatus::Active);
  }
  s.set_existence(nodes[0].id, 0.25, true);
  EXPECT_EQ(*s.get_node(nodes[0].id).existence, 0.25);
  EXPECT_TRUE(s.get_node(nodes[0].id).tentative);
  s.merge_node({nodes[1].id, nodes[0].id, 9});
  EXPECT_EQ(s.get_node(nodes[1].id).status, NodeStatus::Retired);
  EXPECT_EQ(s.observations(nodes[0].id).size(), 2u);
  EXPECT_EQ(s.merge_chain(nodes[1].id), (std::vector<NodeMerge>{{nodes[1].id, nodes[0].id, 9}}));
}

TEST(StoreSchema, RefusesAFileThatIsNotSqlite) {
  TempDir tmp;
  const std::string path = tmp.path("notes.txt");
  fsg::test::write_text(path, "this is a shopping list, not a database\n");
  EXPECT_EQ(open_error(path), "'" + path + "' is not an fsg database (not an SQLite file)");
  EXPECT_EQ(fsg::test::read_text(path), "this is a shopping list, not a database\n");  // untouched
}

TEST(StoreSchema, RefusesAnSqliteDatabaseOfAnotherApplication) {
  TempDir tmp;
  const std::string path = tmp.path("other.db");
  raw_exec(path, "CREATE TABLE t(x); INSERT INTO t VALUES (1)");
  EXPECT_EQ(open_error(path), "'" + path + "' is an SQLite database but not an fsg database (application_id 0)");
}

TEST(StoreSchema, RefusesATruncatedDatabase) {
  TempDir tmp;
  const std::string path = tmp.path("cut.fsg");
  {
    Store s = create(path);
    const SceneId scene = s.add_scene(Scene{0, "s", {0, 0, 1}, std::nullopt, "", ""});
    Store::Transaction tx(s);
    for (int i = 0; i < 2000; ++i) s.add_node(sample_node(scene, i));
    tx.commit();
  }  // closing checkpoints the WAL into the main file
  const auto size = std::filesystem::file_size(path);
  ASSERT_GT(size, 40000u);
  std::filesystem::resize_file(path, size / 2);
  const std::string msg = open_error(path);
  EXPECT_NE(msg.find("'" + path + "' is truncated or corrupted: its header says"), std::string::npos) << msg;
  EXPECT_NE(msg.find("but the file has " + std::to_string(size / 2) + " bytes"), std::string::npos) << msg;
}

TEST(StoreSchema, RefusesAFileWithAMangledHeader) {
  TempDir tmp;
  const std::string path = tmp.path("short.fsg");
  fsg::test::write_text(path, std::string("SQLite format 3\0", 16) + "xx");
  EXPECT_EQ(open_error(path), "'" + path + "' is truncated: its SQLite header is incomplete (18 of 100 bytes)");
}

TEST(StoreSchema, MissingFileIsNotCreatedUnlessAsked) {
  TempDir tmp;
  const std::string path = tmp.path("absent.fsg");
  EXPECT_EQ(open_error(path), "no database at '" + path + "'");
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(StoreSchema, CorruptedPagesAreReportedAsCorruption) {
  TempDir tmp;
  const std::string path = tmp.path("bad.fsg");
  {
    Store s = create(path);
    const SceneId scene = s.add_scene(Scene{0, "s", {0, 0, 1}, std::nullopt, "", ""});
    Store::Transaction tx(s);
    for (int i = 0; i < 500; ++i) s.add_node(sample_node(scene, i));
    tx.commit();
  }
  // Overwrite every page after the first three with garbage, keeping the size.
  std::string bytes = fsg::test::read_text(path);
  for (std::size_t i = 3 * 4096; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 31 + 7);
  fsg::test::write_text(path, bytes);
  OpenOptions o;
  o.verify = true;
  try {
    Store s = Store::open(path, o);
    s.nodes(1);
    FAIL() << "corruption not detected";
  } catch (const StoreError& e) {
    EXPECT_EQ(e.kind(), StoreError::Kind::Corrupt) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

TEST(StoreSchema, MigratesVersionFourDatabaseToLabelVotesKeepingItsData) {
  // A v4 store (before label votes) with an ingested node: after migrating it
  // keeps its row and existence, has no votes (only its label is known), and
  // votes can be written and read back.
  TempDir tmp;
  const std::string path = tmp.path("v4.fsg");
  test::write_old_database(
      path, 4,
      {"INSERT INTO scenes(name, up_x, up_y, up_z) VALUES ('kitchen', 0, 0, 1)",
       "INSERT INTO nodes(scene_id, role, label, score, cx, cy, cz, min_x, min_y, min_z, max_x, max_y, max_z, "
       "observation_count, existence) VALUES (1, 0, 'stove', 0.8, 1, 1, 1, 0, 0, 0, 2, 2, 2, 6, 0.75)"});
  EXPECT_EQ(user_version(path), 4);
  EXPECT_EQ(open_error(path, OpenOptions::Mode::ReadOnly), older_schema_refusal(path, 4));
  Store s = Store::open(path);
  EXPECT_EQ(s.schema_version(), 7);
  EXPECT_EQ(user_version(path), 7);
  test::expect_migrated_stove_node_takes_votes(s);
  EXPECT_EQ(s.check_integrity(), "ok");
}

namespace {

std::string hex(const std::vector<std::uint8_t>& bytes) {
  static const char* digits = "0123456789ABCDEF";
  std::string s;
  for (std::uint8_t b : bytes) (s += digits[b >> 4]) += digits[b & 15];
  return s;
}

// "id|points|hex" per node of a file, in id order, read with plain SQL.
std::vector<std::string> stored_points(const std::string& path) {
  sql::Database db(path, sql::Database::Mode::ReadOnly);
  sql::Statement st = db.prepare(
      "SELECT id, geometry_points, CASE WHEN geometry IS NULL THEN 'NULL' ELSE hex(geometry) END FROM nodes "
      "ORDER BY id");
  std::vector<std::string> out;
  while (st.step())
    out.push_back(std::to_string(st.column_int64(0)) + "|" + std::to_string(st.column_int64(1)) + "|" +
                  st.column_text(2));
  return out;
}

}  // namespace

// A version-4 file (points in node_geometry, written with that version's DDL)
// migrates (through 5, to the latest): every node's blob moves into its row byte for byte, the old
// table is gone, and geometry and spatial look-ups answer as on a store
// written at the latest version from the same nodes and points.
TEST(StoreSchema, MigratesVersionFourPointsIntoTheNodeRows) {
  TempDir tmp;
  const std::string old_path = tmp.path("v4.fsg"), new_path = tmp.path("v5.fsg");
  PointCloud coloured, plain, big;
  coloured.xyz = {{1.0f, 2.0f, 3.0f}, {-0.5f, 0.0f, 0.25f}};
  coloured.rgb = {{1, 2, 3}, {250, 0, 7}};
  plain.xyz = {{1.5f, -2.0f, 4.0f}};
  for (int i = 0; i < 600; ++i) big.xyz.emplace_back(0.01f * i, 0.5f, 1.0f / (i + 1));  // over a page: overflow
  big.rgb.assign(big.xyz.size(), {9, 8, 7});
  const std::vector<std::pair<int, PointCloud>> clouds = {{1, coloured}, {2, plain}, {4, big}};
  std::vector<std::string> statements = {"INSERT INTO scenes(name, up_x, up_y, up_z) VALUES ('old', 0, 0, 1)"};
  std::vector<Node> nodes;
  for (int i = 1; i <= 4; ++i) {
    Node n = sample_node(1, i);
    n.point_count = 10 * i;  // the engine's fused count: not the stored points' count
    nodes.push_back(n);
    statements.push_back(
        "INSERT INTO nodes(id, scene_id, role, label, score, cx, cy, cz, min_x, min_y, min_z, max_x, max_y, max_z, "
        "point_count) VALUES (" + std::to_string(i) + ", 1, 2, '" + n.label + "', 0, " +
        std::to_string(n.centroid.x()) + ", " + std::to_string(n.centroid.y()) + ", " + std::to_string(n.centroid.z()) + ", " +
        std::to_string(n.box.min.x()) + ", 0, 0, " + std::to_string(n.box.max.x()) + ", 0.05, 0.05, " +
        std::to_string(10 * i) + ")");
  }
  for (const auto& [id, pc] : clouds)
    statements.push_back("INSERT INTO node_geometry VALUES (" + std::to_string(id) + ", " +
                         std::to_string(pc.xyz.size()) + ", x'" + hex(point_codec::encode(pc)) + "')");
  test::write_old_database(old_path, 4, statements);
  std::vector<std::string> before;
  {
    sql::Database db(old_path, sql::Database::Mode::ReadOnly);
    sql::Statement st = db.prepare(
        "SELECT n.id, ifnull(g.point_count, 0), CASE WHEN g.points IS NULL THEN 'NULL' ELSE hex(g.points) END "
        "FROM nodes n LEFT JOIN node_geometry g ON g.node_id = n.id ORDER BY n.id");
    while (st.step())
      before.push_back(std::to_string(st.column_int64(0)) + "|" + std::to_string(st.column_int64(1)) + "|" +
                       st.column_text(2));
  }
  ASSERT_EQ(before.size(), 4u);
  EXPECT_EQ(before[2], "3|0|NULL");
  EXPECT_EQ(open_error(old_path, OpenOptions::Mode::ReadOnly), older_schema_refusal(old_path, 4));

  Store migrated = Store::open(old_path);
  EXPECT_EQ(migrated.schema_version(), 7);
  EXPECT_EQ(user_version(old_path), 7);
  EXPECT_EQ(stored_points(old_path), before);  // byte for byte, counts too
  EXPECT_EQ(sql::Database(old_path, sql::Database::Mode::ReadOnly)
                .query_int64("SELECT count(*) FROM sqlite_master WHERE name = 'node_geometry'"),
            0);
  // The same nodes and points written at the latest version.
  Store fresh = create(new_path);
  const SceneId scene = fresh.add_scene(Scene{0, "old", {0, 0, 1}, std::nullopt, "", ""});
  for (Node& n : nodes) n.scene_id = scene;
  const std::vector<NodeId> ids = fresh.add_nodes(nodes);
  for (const auto& [id, pc] : clouds) fresh.set_geometry(ids[id - 1], pc);
  EXPECT_EQ(stored_points(new_path), before);
  const SceneId old_scene = migrated.get_scene("old").id;
  for (int i = 1; i <= 4; ++i) {
    const auto a = migrated.geometry(i), b = fresh.geometry(ids[i - 1]);
    ASSERT_EQ(a.has_value(), b.has_value()) << i;
    if (a) {
      EXPECT_EQ(*a, *b) << i;
    }
    EXPECT_EQ(migrated.get_node(i).point_count, 10 * i);
  }
  EXPECT_EQ(*migrated.geometry(4), big);
  EXPECT_FALSE(migrated.geometry(3));
  EXPECT_EQ(migrated.stats(old_scene).scenes[0].points, 603);
  EXPECT_EQ(fresh.stats(scene).scenes[0].points, 603);
  const Box3 probe{{0.17, 0, 0}, {0.32, 0.05, 0.05}};
  EXPECT_EQ(migrated.nodes_overlapping(old_scene, probe), (std::vector<NodeId>{2, 3}));
  EXPECT_EQ(fresh.nodes_overlapping(scene, probe), (std::vector<NodeId>{ids[1], ids[2]}));
  const auto near_old = migrated.nearest_nodes(old_scene, {0.0, 0.0, 0.0}, 2);
  const auto near_new = fresh.nearest_nodes(scene, {0.0, 0.0, 0.0}, 2);
  ASSERT_EQ(near_old.size(), 2u);
  ASSERT_EQ(near_new.size(), 2u);
  EXPECT_EQ(near_old[0].id, 1);
  EXPECT_EQ(near_old[1].id, 2);
  EXPECT_EQ(near_new[0].id, ids[0]);
  EXPECT_NEAR(near_old[1].distance, near_new[1].distance, 1e-9);
  // Writing points after the migration goes to the row, and a merge drops them.
  migrated.set_geometry(3, plain);
  EXPECT_EQ(*migrated.geometry(3), plain);
  EXPECT_EQ(migrated.stats(old_scene).scenes[0].points, 604);
  migrated.merge_node({3, 2, 5});
  EXPECT_FALSE(migrated.geometry(3));
  EXPECT_EQ(migrated.stats(old_scene).scenes[0].points, 603);
}

// Migration 7: the node role check as three comparisons instead of an IN list
// (which SQLite evaluates through a temporary B-tree built, filled and cleared
// for every inserted row). A version-6 file keeps its rows, still refuses a
// role outside 0-2 and accepts 0-2, and the connection that migrated it
// compiles an insert without that B-tree (the schema it read again).
TEST(StoreSchema, MigratesVersionSixRoleCheckToComparisonsThatRefuseTheSameRoles) {
  TempDir tmp;
  const std::string path = tmp.path("v6.fsg");
  const std::string insert =
      "INSERT INTO nodes(scene_id, role, label, score, cx, cy, cz, min_x, min_y, min_z, max_x, max_y, max_z) "
      "VALUES (1, ROLE, 'cabinet', 0.5, 1, 1, 1, 0, 0, 0, 2, 2, 2)";
  const auto with_role = [&](const std::string& role) {
    std::string s = insert;
    return s.replace(s.find("ROLE"), 4, role);
  };
  test::write_old_database(path, 6, {"INSERT INTO scenes(name, up_x, up_y, up_z) VALUES ('old', 0, 0, 1)", with_role("1")});
  const auto nodes_sql = [&] {
    sql::Database db(path, sql::Database::Mode::ReadOnly);
    sql::Statement st = db.prepare("SELECT sql FROM sqlite_master WHERE type = 'table' AND name = 'nodes'");
    return st.step() ? st.column_text(0) : std::string();
  };
  ASSERT_NE(nodes_sql().find("CHECK (role IN (0, 1, 2))"), std::string::npos);
  {
    sql::Database db(path, sql::Database::Mode::ReadWrite);
    // This connection's plan for an insert: the temporary B-tree, then none.
    const auto temporary_btrees = [&] {
      sql::Statement plan = db.prepare("EXPLAIN " + with_role("2"));
      int n = 0;
      while (plan.step()) n += plan.column_text(1) == "OpenEphemeral";
      return n;
    };
    EXPECT_EQ(temporary_btrees(), 1);
    schema::migrate(db, 6, 7);
    EXPECT_EQ(db.query_int64("PRAGMA user_version"), 7);
    EXPECT_EQ(temporary_btrees(), 0);
    db.exec(with_role("2"));
    EXPECT_EQ(db.query_int64("SELECT count(*) FROM nodes"), 2);
  }
  const std::string text = nodes_sql();
  EXPECT_EQ(text.find("role IN"), std::string::npos) << text;
  EXPECT_NE(text.find("NOT NULL CHECK (role = 0 OR role = 1 OR role = 2),"), std::string::npos) << text;
  EXPECT_NE(text.find("NOT NULL DEFAULT 0 CHECK (status IN (0, 1))"), std::string::npos) << text;
  // A new connection: the same roles refused and accepted as before.
  Store s = Store::open(path);
  EXPECT_EQ(s.schema_version(), 7);
  EXPECT_EQ(s.check_integrity(), "ok");
  for (const char* role : {"3", "-1", "1.5", "'unit'"}) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(db, with_role(role).c_str(), nullptr, nullptr, nullptr), SQLITE_CONSTRAINT) << role;
    EXPECT_NE(std::string(sqlite3_errmsg(db)).find("CHECK constraint failed: role = 0 OR role = 1 OR role = 2"),
              std::string::npos)
        << role << ": " << sqlite3_errmsg(db);
    sqlite3_close(db);
  }
  raw_exec(path, with_role("0") + "; " + with_role("'2'"));
  const auto nodes = s.nodes(s.get_scene("old").id);
  ASSERT_EQ(nodes.size(), 4u);
  EXPECT_EQ(nodes[0].role, Role::Carrier);
  EXPECT_EQ(nodes[1].role, Role::Unit);
  EXPECT_EQ(nodes[3].role, Role::Unit);
}
