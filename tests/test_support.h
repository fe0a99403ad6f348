// Shared test helpers: temporary folders, the real-data folder, running fsg.
#pragma once

#include "engine/graph.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace fsg {
class Store;
}

namespace fsg::test {

// A fresh folder under the system temp dir, removed on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

// ../shared/data/<sub>, or "" when the shared folder is absent.
std::string shared_data(const std::string& sub);
std::string source_path(const std::string& rel);

// Skips the current test, visibly, when the real data is not there.
#define FSG_REQUIRE_SHARED(var, sub)                                                        \
  const std::string var = ::fsg::test::shared_data(sub);                                    \
  if (var.empty()) GTEST_SKIP() << "real data ../shared/data/" sub " is absent; skipping"

struct CommandResult {
  int exit_code{-1};
  std::string out;  // stdout
  std::string err;  // stderr
};
// Every child process a test starts has a time limit: a command that hangs
// (a server that never exits, a lock never released) fails its test instead
// of stalling the suite. Seconds; the commands' own tests take well under one.
constexpr int kChildTimeoutSeconds = 120;
// The exit code of a command that ran out of its time (that of timeout(1));
// its stderr then ends with "[killed: still running after N s]".
constexpr int kTimedOutExit = 124;

// Runs the built `fsg` with the given shell-quoted argument string.
CommandResult run_fsg(const std::string& args, const std::string& stdin_text = "",
                      int timeout_seconds = kChildTimeoutSeconds);
// Runs a shell command line, with the built fsg in $FSG: `FOO=1 "$FSG" query ...`.
// The whole process group is killed after `timeout_seconds`.
CommandResult run_shell(const std::string& command, const std::string& stdin_text = "",
                        int timeout_seconds = kChildTimeoutSeconds);
// Runs `prefix "$FSG" args` through sh (prefix: e.g. "ulimit -f 64;" or a
// command that drops privileges, ending with a space).
CommandResult run_fsg_as(const std::string& prefix, const std::string& args, const std::string& stdin_text = "",
                         int timeout_seconds = kChildTimeoutSeconds);
// Waits for a forked child; past `timeout_seconds` kills it (SIGKILL), fails
// the test naming `what`, and returns -1. Else its waitpid status.
int wait_for_child(int pid, int timeout_seconds, const std::string& what);
// `fsg ARGS`'s standard output; a nonzero exit fails the test (naming the
// command and its stderr) and returns "".
std::string fsg_out(const std::string& args);

// A database file at `path` with the schema of an older fsg (user_version
// `version`), holding what `statements` insert: the input of migration and
// read-only-refusal tests.
void write_old_database(const std::string& path, int version, const std::vector<std::string>& statements);

// The label-votes migration tests' check, the same on both backends: the
// version-4 store's one 'stove' node (6 observations, existence 0.75) kept its
// row, has no votes after migrating, and takes votes that read back.
void expect_migrated_stove_node_takes_votes(Store& s);

// A node with this axis-aligned box (centroid at its centre), no external id.
Node box_node(NodeId id, const std::string& label, Role role, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
// A part-of edge child -> parent at `posterior` (relation "turn"): the look
// tests' cabinets.
Edge part_edge(NodeId child, NodeId parent, double posterior, EdgeStatus status = EdgeStatus::Confirmed);
// A sighting of `node` in `frame` (score 0.9) from `camera` towards `target`.
Observation sighting(NodeId node, FrameIndex frame, const Eigen::Vector3d& camera, const Eigen::Vector3d& target);

// ---- a writer process killed inside a transaction (test_concurrency, test_postgres) ----
constexpr int kWriterBatch = 100;  // nodes per batch of run_stalling_writer
// Node `i` of that writer: label "node i", external id "ei", a 5 x 10 x 10 mm box at x = 0.01 i.
Node writer_node(SceneId scene, int i);
// In a forked child: opens `db` and commits batches of kWriterBatch writer
// nodes, writing 'C' on `fd` after each commit; inside the fourth batch (after
// half its nodes) it writes 'M' and stalls until killed. Exits 3 on an error.
[[noreturn]] void run_stalling_writer(const std::string& db, SceneId scene, int fd);

// ---- random rooms for the view planner (test_views, test_planning) ----
// `count` random boxes of a 4 x 4 m room: corners in [0, 4) x [0, 4) x [0, 1.2),
// sides 0.1-0.7 x 0.1-0.7 x 0.1-0.9 m, six draws of U(0, 1) from `rng` each.
std::vector<Box3> random_room_boxes(std::mt19937& rng, int count);

// The FormatError message of reading `text` as fsg-graph JSON named `source`
// ("(parsed)" when it reads).
std::string graph_json_error(const std::string& text, const std::string& source);
// `text` with the first `from` replaced by `to`; a missing `from` fails the test.
std::string with_replaced(std::string text, const std::string& from, const std::string& to);

// 'text' for a shell command line (no quote inside, as for temp paths).
std::string quoted(const std::string& text);
// A database in `dir` (k.fsg, or store_address's server database) holding the bundled hand-made kitchen
// (examples/kitchen-graph.json: scene demo_kitchen, 38 nodes); fails the test otherwise.
std::string import_kitchen(const TempDir& dir);

// ---- the store's two backends (docs/storage.md, "Running the tests on a server") ----
// FSG_TEST_BACKEND=postgres runs the storage suites on the throwaway server of
// scripts/pg-test-cluster.sh (its state folder in FSG_PG_STATE, set by ctest).
bool testing_postgres();
// Why no server can be used ("" when one can): the cluster did not start, or
// FSG_PG_STATE is unset.
std::string pg_unavailable_reason();
// A new, empty database on the test server, owned by fsg_admin; its address
// for `role` (fsg_admin, fsg_robot the writer, fsg_planner the reader), with no
// password in it (they come from the cluster's pgpass file).
std::string new_pg_database(const std::string& role = "fsg_admin");
// The address of that database for another role.
std::string pg_address_as(const std::string& address, const std::string& role);
// Runs SQL on the server as fsg_admin in the database of `address`; fails the test on an error.
void pg_admin_sql(const std::string& address, const std::string& sql);
// Where a test's store lives: `dir`/`name` on SQLite, a new database on the
// server (the same one again for the same `dir` and `name`, as a file path is).
// A suite run on the server when none is there skips all its tests, saying why.
std::string store_address(const TempDir& dir, const std::string& name);

// Skips the current test, visibly, when the server is needed and unavailable.
#define FSG_REQUIRE_PG()                                                                      \
  if (const std::string why_ = ::fsg::test::pg_unavailable_reason(); !why_.empty())           \
  GTEST_SKIP() << "no PostgreSQL test server (" << why_ << "); skipping"
// Skips a test about the SQLite file itself when the suite runs on the server.
#define FSG_SQLITE_ONLY()                                                                     \
  if (::fsg::test::testing_postgres()) GTEST_SKIP() << "about the SQLite file; not run on the PostgreSQL backend"
// At the start of a storage test: skips when it should run on a server that is not there.
#define FSG_REQUIRE_BACKEND()                                                                 \
  if (::fsg::test::testing_postgres()) FSG_REQUIRE_PG()

std::string read_text(const std::string& path);
void write_text(const std::string& path, const std::string& text);

// EXPECT_TRUE(test::same_text(actual, expected)): equality of two texts or
// files' bytes whose failure message stays small: the sizes, the first
// differing line's number and byte offset, and at most 120 bytes of each side
// there. A plain EXPECT_EQ prints both whole and gtest diffs them, which for
// a multi-MB graph export once grew a test past 16 GB and got it killed.
::testing::AssertionResult same_text(const std::string& actual, const std::string& expected);

}  // namespace fsg::test
