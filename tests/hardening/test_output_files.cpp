// Issue 20 items 2, 3, 5, 14 and 22 (-o causes): a command never writes over
// one of its inputs (the same file by device and inode, through symlinks and
// hard links too); `fsg export -o` replaces its output whole or not at all;
// a failed write names the OS cause; a file-size limit is a write error, not
// a silent SIGXFSZ death.
#include "tests/test_support.h"

#include "cli/common.h"
#include "cli/output_file.h"
#include "storage/store.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

namespace fsg {
namespace {

namespace fs = std::filesystem;
using test::run_fsg;
using test::TempDir;

const auto q = fsg::test::quoted;

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

const std::vector<std::string> kFormats{"json", "dot", "ply"};

TEST(OutputFiles, ExportRefusesToWriteOverItsDatabaseByAnyName) {
  TempDir tmp;
  const std::string db = test::import_kitchen(tmp);
  fs::create_symlink(db, tmp.path("link.fsg"));
  fs::create_hard_link(db, tmp.path("hard.fsg"));
  const std::string before = test::read_text(db);
  for (const std::string& format : kFormats)
    for (const std::string& out : {db, tmp.path("link.fsg"), tmp.path("hard.fsg"), tmp.dir().string() + "/./k.fsg"}) {
      const auto r = run_fsg("export " + q(db) + " --format " + format + " -o " + q(out));
      EXPECT_EQ(r.exit_code, 1) << format << " " << out;
      EXPECT_NE(r.err.find("fsg export: refusing to write '" + out + "': it is the same file as the input '" + db +
                           "', which writing would destroy"),
                std::string::npos)
          << r.err;
      EXPECT_TRUE(test::read_text(db) == before) << format << " " << out;
    }
  // Reading through the symlink: the output is still the database.
  const auto via_link = run_fsg("export " + q(tmp.path("link.fsg")) + " -o " + q(db));
  EXPECT_EQ(via_link.exit_code, 1);
  EXPECT_NE(via_link.err.find("refusing to write '" + db + "'"), std::string::npos) << via_link.err;
  EXPECT_TRUE(test::read_text(db) == before);
  // The database still opens and holds its scene.
  EXPECT_NE(test::fsg_out("scenes " + q(db)).find("demo_kitchen"), std::string::npos);
}

TEST(OutputFiles, ExportRefusesTheDatabasesWriteAheadLog) {
  TempDir tmp;
  const std::string db = test::import_kitchen(tmp);
  test::write_text(db + "-wal", "");  // as a writer still open would leave it
  const auto r = run_fsg("export " + q(db) + " -o " + q(db + "-wal"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("it is the same file as the input '" + db + "-wal'"), std::string::npos) << r.err;
}

TEST(OutputFiles, ReplOutputAndOnceRefuseTheOpenDatabase) {
  TempDir tmp;
  const std::string db = test::import_kitchen(tmp);
  fs::create_symlink(db, tmp.path("link.fsg"));
  const std::string before = test::read_text(db);
  for (const std::string cmd : {".output", ".once"})
    for (const std::string& target : {db, tmp.path("link.fsg")}) {
      const auto r = run_fsg("repl " + q(db), cmd + " " + target + "\ncount cabinet;\n");
      EXPECT_EQ(r.exit_code, 1) << cmd << " " << target;
      EXPECT_NE(r.err.find("error near line 1: refusing to write '" + target + "': it is the same file as the input '" +
                           db + "'"),
                std::string::npos)
          << r.err;
      EXPECT_TRUE(test::read_text(db) == before) << cmd << " " << target;
      // The statement after it still ran, to standard output.
      EXPECT_EQ(r.out, "2\n");
    }
  // A script being read is an input too.
  const std::string script = tmp.path("s.fsgq");
  test::write_text(script, ".output " + script + "\ncount cabinet;\n");
  const auto r = run_fsg("repl " + q(db), ".read " + script + "\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("refusing to write '" + script + "'"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_text(script), ".output " + script + "\ncount cabinet;\n");
  // An ordinary file is still fine, and its open failure names the cause.
  const auto ok = run_fsg("repl " + q(db), ".once " + tmp.path("out.txt") + "\ncount cabinet;\n");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(test::read_text(tmp.path("out.txt")), "2\n");
  const auto missing = run_fsg("repl " + q(db), ".output " + tmp.path("no/such/dir/out.txt") + "\n");
  EXPECT_NE(missing.err.find("cannot write '" + tmp.path("no/such/dir/out.txt") + "': No such file or directory"),
            std::string::npos)
      << missing.err;
}

TEST(OutputFiles, TheSameFileRuleComparesInodesNotNames) {
  TempDir tmp;
  test::write_text(tmp.path("a"), "a");
  test::write_text(tmp.path("b"), "b");
  fs::create_symlink(tmp.path("a"), tmp.path("to-a"));
  fs::create_symlink("to-a", tmp.path("to-to-a"));
  fs::create_hard_link(tmp.path("a"), tmp.path("a2"));
  const std::vector<std::string> inputs{tmp.path("a"), tmp.path("missing")};
  for (const std::string& same : {tmp.path("a"), tmp.path("to-a"), tmp.path("to-to-a"), tmp.path("a2"),
                                  tmp.dir().string() + "//a", tmp.dir().string() + "/../" +
                                                                  tmp.dir().filename().string() + "/a"})
    EXPECT_THROW(cli::refuse_output_over_input(same, inputs), cli::CommandError) << same;
  for (const std::string& other : {tmp.path("b"), tmp.path("missing"), tmp.path("new")})
    EXPECT_NO_THROW(cli::refuse_output_over_input(other, inputs)) << other;
  EXPECT_EQ(cli::database_files("d.fsg"), (std::vector<std::string>{"d.fsg", "d.fsg-wal", "d.fsg-shm", "d.fsg-journal"}));
}

TEST(OutputFiles, ExportReplacesTheOutputWholeKeepingItsModeAndSymlink) {
  TempDir tmp;
  const std::string db = test::import_kitchen(tmp);
  const std::string expected = test::fsg_out("export " + q(db));
  fs::create_directories(tmp.path("out"));
  const std::string out = tmp.path("out/k.json");
  test::write_text(out, "old");
  ::chmod(out.c_str(), 0640);
  fs::create_symlink(out, tmp.path("out/link.json"));
  ASSERT_EQ(run_fsg("export " + q(db) + " -o " + q(tmp.path("out/link.json"))).exit_code, 0);
  EXPECT_TRUE(fs::is_symlink(tmp.path("out/link.json")));  // the link stays; its target is replaced
  EXPECT_EQ(test::read_text(out), expected);
  struct stat st {};
  ASSERT_EQ(::stat(out.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_EQ(files_in(tmp.path("out")), (std::vector<std::string>{"k.json", "link.json"}));  // no temporary file left
  // A device is written in place, not replaced.
  ASSERT_EQ(run_fsg("export " + q(db) + " -o /dev/null").exit_code, 0);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(OutputFiles, AFailedWriteNamesItsCause) {
  TempDir tmp;
  const std::string db = test::import_kitchen(tmp);
  for (const std::string& format : kFormats) {
    const auto full = run_fsg("export " + q(db) + " --format " + format + " -o /dev/full");
    EXPECT_EQ(full.exit_code, 1) << format;
    EXPECT_EQ(full.err, "fsg export: cannot write '/dev/full': No space left on device\n") << format;
  }
  const std::string nowhere = tmp.path("no/such/dir/k.json");
  const auto missing = run_fsg("export " + q(db) + " -o " + q(nowhere));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(missing.err, "fsg export: cannot write '" + nowhere + "': No such file or directory\n");
}

// `ulimit -f` stops a write at a size fsg does not reach by itself: the old
// file survives, the message says why (EFBIG), and no partial file is left.
TEST(OutputFiles, AFileSizeLimitKeepsTheOldFileAndNamesEfbig) {
  TempDir tmp;
  const std::string db = test::import_kitchen(tmp);
  // An open reader keeps the database's 32 KiB WAL index (-shm) in place: the
  // child, which reads beside it, then writes nothing but its output.
  OpenOptions ro;
  ro.mode = OpenOptions::Mode::ReadOnly;
  const Store reader = Store::open(db, ro);
  ASSERT_TRUE(fs::exists(db + "-shm"));
  fs::create_directories(tmp.path("out"));
  for (const std::string& format : kFormats) {
    const std::string out = tmp.path("out/k." + format);
    test::write_text(out, "the previous export\n");
    // 8 blocks (4 KiB in dash's 512-byte blocks, 8 KiB in bash's): every format
    // of the kitchen is larger (json 23 KB, ply 8.3 KB, dot 5.4 KB).
    const auto r = test::run_fsg_as("ulimit -f 8; ", "export " + q(db) + " --format " + format + " --geometry -o " + q(out));
    EXPECT_EQ(r.exit_code, 1) << format << " (153 is a SIGXFSZ death)";
    EXPECT_EQ(r.err, "fsg export: cannot write '" + out + "': File too large\n") << format;
    EXPECT_EQ(test::read_text(out), "the previous export\n") << format;
    EXPECT_EQ(files_in(tmp.path("out")), std::vector<std::string>{"k." + format}) << format;
    fs::remove(out);
  }
  // Standard output under the same limit: an error, not a signal.
  const auto r = test::run_fsg_as("ulimit -f 8; ", "export " + q(db) + " --geometry > " + q(tmp.path("stdout.json")));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace fsg
