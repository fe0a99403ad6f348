// Opening, creating, migrating and refusing databases.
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
    EXPECT_EQ(Store::code_schema_version(), 5);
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
  EXPECT_EQ(open_error(path, OpenOptions::Mode::ReadOnly),
            "database '" + path + "' has schema version 1, older than this fsg's 5; read commands never write: "
            "migrate it with `fsg init " + path + "`");
  Store s = Store::open(path);
  EXPECT_EQ(s.schema_version(), 5);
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
                                  "' has schema version 99, newer than this fsg supports (5); upgrade fsg to open it");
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
  EXPECT_EQ(s.schema_version(), 5);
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
  EXPECT_EQ(open_error(path, OpenOptions::Mode::ReadOnly),
            "database '" + path + "' has schema version 4, older than this fsg's 5; read commands never write: "
            "migrate it with `fsg init " + path + "`");
  Store s = Store::open(path);
  EXPECT_EQ(s.schema_version(), 5);
  EXPECT_EQ(user_version(path), 5);
  const SceneId scene = s.get_scene("kitchen").id;
  const auto nodes = s.nodes(scene);
  ASSERT_EQ(nodes.size(), 1u);
  EXPECT_EQ(nodes[0].label, "stove");
  EXPECT_EQ(nodes[0].observation_count, 6);
  EXPECT_EQ(*nodes[0].existence, 0.75);
  EXPECT_TRUE(s.scene_label_votes(scene).empty());
  s.set_label_votes(nodes[0].id, {{"oven", 2.0}, {"stove", 3.0}});
  EXPECT_EQ(s.scene_label_votes(scene),
            (std::vector<std::pair<NodeId, LabelVotes>>{{nodes[0].id, {{"oven", 2.0}, {"stove", 3.0}}}}));
  EXPECT_EQ(s.check_integrity(), "ok");
}
