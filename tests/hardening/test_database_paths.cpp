// Issue 20 items 4, 7 and 13: a database argument is a plain file path (no
// SQLite URI, no in-memory or temporary database that keeps nothing); two
// processes creating the same new database both succeed; a read-only file
// system or file is named as such.
#include "tests/test_support.h"

#include "storage/store.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <set>

namespace fsg {
namespace {

namespace fs = std::filesystem;
using test::run_fsg;
using test::TempDir;

const auto q = fsg::test::quoted;
const std::string kExample = test::source_path("examples/kitchen-graph.json");

// Runs `body` with the working directory `dir` (relative names land there).
template <class F>
void in_directory(const fs::path& dir, F body) {
  const fs::path old = fs::current_path();
  fs::current_path(dir);
  try {
    body();
  } catch (...) {
    fs::current_path(old);
    throw;
  }
  fs::current_path(old);
}

TEST(DatabasePaths, SqlitesSpecialNamesAreRefusedByEveryCommand) {
  TempDir tmp;
  for (const std::string& name : {std::string(":memory:"), std::string()}) {
    for (const std::string cmd : {"init", "import", "scenes", "query", "ingest"}) {
      std::string args = std::string(cmd) + " " + q(name);
      if (std::string(cmd) == "import") args += " " + q(kExample);
      if (std::string(cmd) == "query") args += " 'count *'";
      if (std::string(cmd) == "ingest") args += " " + q(test::source_path("examples/kitchen-sequence")) + " --quiet";
      const auto r = run_fsg(args);
      EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.out;
      EXPECT_NE(r.err.find(name.empty() ? "the database path is empty" : "':memory:' is SQLite's in-memory database, which keeps nothing"),
                std::string::npos)
          << args << "\n" << r.err;
      EXPECT_EQ(r.out.find("imported"), std::string::npos) << args;
    }
  }
  OpenOptions create;
  create.mode = OpenOptions::Mode::Create;
  try {
    Store::open(":memory:", create);
    ADD_FAILURE() << "opened :memory:";
  } catch (const StoreError& e) {
    EXPECT_EQ(e.kind(), StoreError::Kind::Invalid);
  }
  // A file of that name is fine when it is spelled as a path.
  in_directory(tmp.dir(), [&] {
    EXPECT_EQ(run_fsg("init ./:memory:").exit_code, 0);
    EXPECT_TRUE(fs::is_regular_file(":memory:"));
  });
}

TEST(DatabasePaths, AFileUriIsAPlainFileNameForWritersAndReaders) {
  TempDir tmp;
  in_directory(tmp.dir(), [&] {
    for (const std::string name : {"file:k2.fsg", "file:k3.fsg?mode=memory", "file::memory:", "k4.fsg?mode=ro",
                                    "file:k5.fsg?cache=shared&immutable=1", "file:%41.fsg"}) {
      const auto imported = run_fsg("import " + q(name) + " " + q(kExample));
      ASSERT_EQ(imported.exit_code, 0) << name << "\n" << imported.err;
      // The file is there under exactly that name, and nothing else was made.
      EXPECT_TRUE(fs::is_regular_file(name)) << name;
      EXPECT_FALSE(fs::exists("k2.fsg")) << name;
      EXPECT_FALSE(fs::exists("A.fsg")) << name;
      // Readers find it under the same name.
      const auto scenes = run_fsg("scenes " + q(name));
      EXPECT_EQ(scenes.exit_code, 0) << name << "\n" << scenes.err;
      EXPECT_NE(scenes.out.find("demo_kitchen"), std::string::npos) << name;
      const auto count = run_fsg("query " + q(name) + " 'count cabinet' --json");
      EXPECT_EQ(count.exit_code, 0) << name << "\n" << count.err;
    }
  });
}

// The rule as a property over generated names: Store::open either refuses a
// name with Invalid (exactly "" and ":memory:") or keeps what it writes in the
// file that name denotes as a plain path, found again by a read-only open of
// the same name and by a second name for the same file (a symlink).
TEST(DatabasePaths, PropertyEveryNameIsAPlainPathOrRefused) {
  TempDir tmp;
  const std::vector<std::string> pieces{"file:", ":memory:", "?mode=memory", "?mode=ro", "&cache=shared", "%2F", "%41",
                                        "#", "k", ".fsg", "./", "sub/", ":", "?", "=", " ", "file", "mode",
                                        "vfs=unix-none", "~"};
  std::mt19937 rng(20);
  std::set<std::string> tried;
  fs::create_directories(tmp.path("sub"));
  in_directory(tmp.dir(), [&] {
    for (int i = 0; i < 300; ++i) {
      std::string name;
      const int n = static_cast<int>(rng() % 4);
      for (int k = 0; k <= n; ++k) name += pieces[rng() % pieces.size()];
      if (i < 3) name = i == 0 ? "" : i == 1 ? ":memory:" : "file::memory:?cache=shared";
      if (!tried.insert(name).second) continue;
      // Names that cannot be a new file here for the file system's reasons.
      std::error_code ec;
      if (!name.empty() && (name.back() == '/' || fs::exists(name, ec))) continue;
      const fs::path parent = fs::path(name).parent_path();
      if (!parent.empty() && !fs::is_directory(parent, ec)) continue;
      SCOPED_TRACE("name '" + name + "'");
      OpenOptions create;
      create.mode = OpenOptions::Mode::Create;
      if (name.empty() || name == ":memory:") {
        try {
          Store::open(name, create);
          ADD_FAILURE() << "opened";
        } catch (const StoreError& e) {
          EXPECT_EQ(e.kind(), StoreError::Kind::Invalid) << e.what();
        }
        continue;
      }
      const std::string scene = "s" + std::to_string(i);
      {
        Store s = Store::open(name, create);
        Scene sc;
        sc.name = scene;
        s.add_scene(sc);
      }
      ASSERT_TRUE(fs::is_regular_file(name)) << "nothing kept under the name";
      OpenOptions ro;
      ro.mode = OpenOptions::Mode::ReadOnly;
      EXPECT_TRUE(Store::open(name, ro).find_scene(scene));
      const std::string link = "link" + std::to_string(i);
      fs::create_symlink(fs::absolute(name), link);
      EXPECT_TRUE(Store::open(link, ro).find_scene(scene));
      // Writing an export over it under any of its names is refused.
      if (i % 10 != 0) continue;
      const auto over = run_fsg("export " + q(link) + " -o " + q(fs::absolute(name).string()));
      EXPECT_EQ(over.exit_code, 1) << over.err;
      EXPECT_NE(over.err.find("is the same file as the input"), std::string::npos) << over.err;
      EXPECT_TRUE(Store::open(name, ro).find_scene(scene));
    }
  });
  EXPECT_GT(tried.size(), 100u);
}

// `fsg init r.fsg & fsg init r.fsg` (and two imports): before the schema was
// created under the write lock, most pairs failed with a raw SQLite message.
TEST(DatabasePaths, TwoProcessesCreatingOneDatabaseBothSucceed) {
  TempDir tmp;
  const std::string db = tmp.path("r.fsg");
  const std::string fsg = "timeout -k 2 30 \"$FSG\"";
  const std::string script =
      "fails=0; for i in $(seq 15); do rm -f " + q(db) + "*; " + fsg + " init " + q(db) + " >/dev/null 2>" +
      q(tmp.path("e1")) + " & " + fsg + " init " + q(db) + " >/dev/null 2>" + q(tmp.path("e2")) +
      " || { fails=$((fails+1)); cat " + q(tmp.path("e2")) + " >&2; }; wait $! || { fails=$((fails+1)); cat " +
      q(tmp.path("e1")) + " >&2; }; done; echo init $fails; "
      "for i in $(seq 6); do rm -f " + q(db) + "*; " + fsg + " import " + q(db) + " " + q(kExample) +
      " --scene a >/dev/null 2>" + q(tmp.path("e1")) + " & " + fsg + " import " + q(db) + " " + q(kExample) +
      " --scene b >/dev/null 2>" + q(tmp.path("e2")) + " || { fails=$((fails+1)); cat " + q(tmp.path("e2")) +
      " >&2; }; wait $! || { fails=$((fails+1)); cat " + q(tmp.path("e1")) + " >&2; }; done; echo import $fails";
  const auto r = test::run_shell(script, "", 300);
  EXPECT_EQ(r.out, "init 0\nimport 0\n") << r.err;
  // The last pair's database holds both scenes.
  const std::string scenes = test::fsg_out("scenes " + q(db));
  EXPECT_NE(scenes.find("a"), std::string::npos);
  EXPECT_NE(scenes.find("b"), std::string::npos);
}

// A read-only file system: a private mount namespace (unshare) with a
// read-only tmpfs; skipped where namespaces are not allowed.
TEST(DatabasePaths, AReadOnlyFileSystemIsNamed) {
  if (std::system("unshare -rm true >/dev/null 2>&1") != 0) GTEST_SKIP() << "no unshare -rm (mount namespaces) here";
  TempDir tmp;
  const std::string ro = tmp.path("ro");
  fs::create_directories(ro);
  // A database made on a writable tmpfs, then the tmpfs remounted read-only.
  const std::string db = ro + "/k.fsg";
  const std::string script = "unshare -rm sh -c 'mount -t tmpfs none " + ro + " && \"$FSG\" import " + db + " " +
                             kExample + " >/dev/null && mount -o remount,ro " + ro + " && \"$FSG\" init " + ro +
                             "/new.fsg; echo \"new $?\"; \"$FSG\" import " + db + " " + kExample +
                             " --scene again; echo \"existing $?\"; \"$FSG\" scenes " + db + " >/dev/null; echo \"read $?\"'";
  const auto r = test::run_shell(script);
  EXPECT_EQ(r.out, "new 1\nexisting 1\nread 0\n") << r.err;
  EXPECT_NE(r.err.find("fsg init: cannot create database '" + ro + "/new.fsg': its folder '" + ro +
                       "' is on a read-only file system"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("fsg import: database '" + db + "' is on a read-only file system"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("unable to open database file"), std::string::npos) << r.err;
}

// A file this process may not write (an unprivileged user; root writes any
// file whatever its mode, so the test drops to nobody with setpriv).
TEST(DatabasePaths, AFileThisProcessMayNotWriteIsNamedReadOnly) {
  std::string as_user;
  if (geteuid() == 0) {
    if (std::system("setpriv --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "root without setpriv";
    as_user = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
  }
  TempDir tmp;
  fs::permissions(tmp.dir(), fs::perms::all);
  const std::string db = tmp.path("k.fsg");
  ASSERT_EQ(run_fsg("import " + q(db) + " " + q(kExample)).exit_code, 0);
  fs::permissions(db, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  fs::create_directories(tmp.path("locked"));
  fs::permissions(tmp.path("locked"), fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                          fs::perms::others_read | fs::perms::others_exec);
  const auto existing = test::run_fsg_as(as_user, "import " + q(db) + " " + q(kExample) + " --scene again");
  EXPECT_EQ(existing.exit_code, 1);
  EXPECT_EQ(existing.err, "fsg import: database '" + db + "' is read-only to this process (no write permission)\n");
  const auto created = test::run_fsg_as(as_user, "init " + q(tmp.path("locked/new.fsg")));
  EXPECT_EQ(created.exit_code, 1);
  EXPECT_EQ(created.err, "fsg init: cannot create database '" + tmp.path("locked/new.fsg") + "': its folder '" +
                             tmp.path("locked") + "' is read-only to this process (no write permission)\n");
  // Reading it stays fine.
  EXPECT_EQ(test::run_fsg_as(as_user, "scenes " + q(db)).exit_code, 0);
}

}  // namespace
}  // namespace fsg
