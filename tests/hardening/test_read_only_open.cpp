// Issue 12 item 2: read commands open the database read-only. They never
// create the schema in an empty file, never migrate an older one (and say
// which command does), and read a database in a folder they may not write.
#include "tests/test_support.h"

#include "storage/store.h"

#include <unistd.h>

#include <filesystem>

namespace fsg {
namespace {

namespace fs = std::filesystem;
using test::run_fsg;
using test::TempDir;

const auto q = fsg::test::quoted;  // 'text' for a shell command line
const std::string kExample = test::source_path("examples/kitchen-graph.json");

// Every read command, with the arguments it needs after DB.
std::vector<std::string> read_commands(const std::string& db, const std::string& gt) {
  return {"scenes " + q(db),
          "stats " + q(db),
          "show " + q(db) + " cab-1",
          "export " + q(db),
          "export " + q(db) + " --format dot",
          "export " + q(db) + " --format ply",
          "eval " + q(db) + " --gt " + q(gt),
          "query " + q(db) + " 'handle <- drawer'",
          "repl " + q(db)};
}

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ReadOnlyOpen, AnEmptyFileIsRefusedAndStaysEmpty) {
  TempDir tmp;
  fs::create_directories(tmp.path("d"));
  const std::string db = tmp.path("d/z.fsg");
  test::write_text(db, "");
  for (const std::string& cmd : read_commands(db, kExample)) {
    const auto r = run_fsg(cmd, "count handle;\n");
    EXPECT_EQ(r.exit_code, 1) << cmd << "\n" << r.out;
    EXPECT_NE(r.err.find("'" + db + "' is an empty file, not an fsg database (create one with `fsg init " + db + "`)"),
              std::string::npos)
        << cmd << "\n" << r.err;
    EXPECT_EQ(fs::file_size(db), 0u) << cmd;
    EXPECT_EQ(files_in(tmp.path("d")), std::vector<std::string>{"z.fsg"}) << cmd;  // no -wal, no -shm
  }
}

TEST(ReadOnlyOpen, AnOlderSchemaIsNotMigratedAndTheMessageNamesTheCommandThatDoes) {
  TempDir tmp;
  const std::string db = tmp.path("old.fsg");
  test::write_old_database(db, 1, {"INSERT INTO scenes(name, up_x, up_y, up_z) VALUES ('old', 0, 0, 1)"});
  const std::string before = test::read_text(db);
  for (const std::string& cmd : read_commands(db, kExample)) {
    const auto r = run_fsg(cmd, "count *;\n");
    EXPECT_EQ(r.exit_code, 1) << cmd;
    EXPECT_NE(r.err.find("database '" + db + "' has schema version 1, older than this fsg's " +
                         std::to_string(Store::code_schema_version()) +
                         "; read commands never write: migrate it with `fsg init " + db + "`"),
              std::string::npos)
        << cmd << "\n" << r.err;
    EXPECT_TRUE(test::same_text(test::read_text(db), before)) << cmd;
  }
  const auto init = run_fsg("init " + q(db));
  ASSERT_EQ(init.exit_code, 0) << init.err;
  const auto scenes = run_fsg("scenes " + q(db));
  EXPECT_EQ(scenes.exit_code, 0) << scenes.err;
  EXPECT_NE(scenes.out.find("old"), std::string::npos);
}

// A database in a folder this process may not write: SQLite cannot create the
// WAL index there, so the store reads it as immutable. Run as an unprivileged
// user (root may write anywhere).
class ReadOnlyFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    if (geteuid() == 0) {
      if (std::system("setpriv --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "root without setpriv";
      as_user_ = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
    }
    fs::permissions(tmp_.dir(), fs::perms::all);
    fs::create_directories(dir());
    ASSERT_EQ(run_fsg("import " + q(db()) + " " + q(kExample)).exit_code, 0);  // closing checkpoints the WAL
    fs::copy_file(kExample, dir() + "/gt.json");
  }
  void lock() {
    fs::permissions(db(), fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    fs::permissions(dir() + "/gt.json", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    fs::permissions(dir(), fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                               fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir(), fs::perms::all, ec);
  }
  std::string dir() const { return tmp_.path("ro"); }
  std::string db() const { return dir() + "/k.fsg"; }
  TempDir tmp_;
  std::string as_user_;
};

TEST_F(ReadOnlyFolder, EveryReadCommandWorks) {
  ASSERT_EQ(files_in(dir()), (std::vector<std::string>{"gt.json", "k.fsg"}));
  lock();
  const std::string before = test::read_text(db());
  for (const std::string& cmd : read_commands(db(), dir() + "/gt.json")) {
    const auto r = test::run_fsg_as(as_user_, cmd, "count handle <- drawer;\n");
    EXPECT_EQ(r.exit_code, 0) << cmd << "\n" << r.err;
    EXPECT_EQ(r.err.find("readonly"), std::string::npos) << cmd << "\n" << r.err;
  }
  const auto q1 = test::run_fsg_as(as_user_, "query " + q(db()) + " 'count handle <- drawer' --json");
  EXPECT_NE(q1.out.find("\"count\": 6"), std::string::npos) << q1.out << q1.err;
  EXPECT_TRUE(test::same_text(test::read_text(db()), before));
  EXPECT_EQ(files_in(dir()), (std::vector<std::string>{"gt.json", "k.fsg"}));
}

TEST_F(ReadOnlyFolder, ALeftoverWriteAheadLogIsNotSilentlyIgnored) {
  // A write-ahead log with commits not yet in the file (a writer still open
  // when the files were copied): reading immutably would miss them.
  const std::string live = tmp_.path("live.fsg");
  {
    Store w = Store::open(live, OpenOptions{OpenOptions::Mode::Create});
    Scene s;
    s.name = "late";
    w.add_scene(s);
    ASSERT_GT(fs::file_size(live + "-wal"), 0u);
    fs::remove(db());
    fs::copy_file(live, db());
    fs::copy_file(live + "-wal", db() + "-wal");
  }
  fs::permissions(db() + "-wal", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  lock();
  const auto r = test::run_fsg_as(as_user_, "scenes " + q(db()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("lies in a folder fsg cannot write and its write-ahead log '" + db() +
                       "-wal' holds commits not yet in the file; open it once where it can be written"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace fsg
