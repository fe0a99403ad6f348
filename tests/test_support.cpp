#include "tests/test_support.h"

#include "storage/interchange/graph_json.h"
#include "storage/internal/schema.h"
#include "storage/internal/sqlite.h"
#include "storage/store.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

namespace fsg::test {

TempDir::TempDir() {
  std::random_device rd;
  dir_ = std::filesystem::temp_directory_path() /
         ("fsg-test-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
  std::filesystem::create_directories(dir_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

std::string shared_data(const std::string& sub) {
  const std::filesystem::path p = std::filesystem::path(FSG_SHARED_DIR) / "data" / sub;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

std::string source_path(const std::string& rel) { return (std::filesystem::path(FSG_SOURCE_DIR) / rel).string(); }

std::string fsg_out(const std::string& args) {
  const CommandResult r = run_fsg(args);
  if (r.exit_code == 0) return r.out;
  ADD_FAILURE() << "fsg " << args << " exited " << r.exit_code << ": " << r.err;
  return "";
}

Node box_node(NodeId id, const std::string& label, Role role, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Node n;
  n.id = id;
  n.label = label;
  n.role = role;
  n.box = Box3::from_min_max(lo, hi);
  n.centroid = n.box.center();
  return n;
}

Edge part_edge(NodeId child, NodeId parent, double posterior, EdgeStatus status) {
  Edge e;
  e.child_id = child;
  e.parent_id = parent;
  e.posterior = posterior;
  e.relation = "turn";
  e.status = status;
  return e;
}

Observation sighting(NodeId node, FrameIndex frame, const Eigen::Vector3d& camera, const Eigen::Vector3d& target) {
  Observation o;
  o.node_id = node;
  o.frame = frame;
  o.score = 0.9;
  o.camera_position = camera;
  o.view_direction = (target - camera).normalized();
  return o;
}

Node writer_node(SceneId scene, int i) {
  Node n = box_node(kNoNode, "node " + std::to_string(i), Role::Object, {0.01 * i, 0, 0}, {0.01 * i + 0.005, 0.01, 0.01});
  n.scene_id = scene;
  n.external_id = "e" + std::to_string(i);
  return n;
}

void run_stalling_writer(const std::string& db, SceneId scene, int fd) {
  try {
    Store s = Store::open(db);
    for (int batch = 0;; ++batch) {
      Store::Transaction tx(s);
      for (int i = 0; i < kWriterBatch; ++i) {
        s.add_node(writer_node(scene, batch * kWriterBatch + i));
        if (batch == 3 && i == kWriterBatch / 2) {
          const char m = 'M';
          (void)!write(fd, &m, 1);
          for (;;) pause();  // killed here, mid-transaction
        }
      }
      tx.commit();
      const char c = 'C';
      (void)!write(fd, &c, 1);
    }
  } catch (...) {
    _exit(3);
  }
}

std::vector<Box3> random_room_boxes(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Box3> out;
  for (int i = 0; i < count; ++i) {
    // The tests' own expressions, as they were: the order in which a compiler
    // evaluates the arguments decides which draw lands where.
    const Eigen::Vector3d lo(4 * u(rng), 4 * u(rng), 1.2 * u(rng));
    const Eigen::Vector3d size(0.1 + 0.6 * u(rng), 0.1 + 0.6 * u(rng), 0.1 + 0.8 * u(rng));
    out.push_back(Box3::from_min_max(lo, lo + size));
  }
  return out;
}

std::string graph_json_error(const std::string& text, const std::string& source) {
  try {
    read_graph_json(text, source);
  } catch (const FormatError& e) {
    return e.what();
  }
  return "(parsed)";
}

std::string with_replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "'" << from << "' is not in the text";
    return text;
  }
  return text.replace(at, from.size(), to);
}

void expect_migrated_stove_node_takes_votes(Store& s) {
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
}

void write_old_database(const std::string& path, int version, const std::vector<std::string>& statements) {
  sql::Database db(path, sql::Database::Mode::ReadWriteCreate);
  schema::migrate(db, 0, version);
  for (const std::string& s : statements) db.exec(s);
}

std::string quoted(const std::string& text) { return "'" + text + "'"; }

std::string import_kitchen(const TempDir& dir) {
  const std::string db = store_address(dir, "k.fsg");  // or a database on the test server
  const CommandResult r = run_fsg("import " + quoted(db) + " " + quoted(source_path("examples/kitchen-graph.json")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return db;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

::testing::AssertionResult same_text(const std::string& actual, const std::string& expected) {
  if (actual == expected) return ::testing::AssertionSuccess();
  const auto a = std::mismatch(actual.begin(), actual.end(), expected.begin(), expected.end()).first;
  const std::size_t at = static_cast<std::size_t>(a - actual.begin());
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(actual.begin(), a, '\n'));
  const std::size_t line_break = at == 0 ? std::string::npos : actual.rfind('\n', at - 1);
  const std::size_t line_start = line_break == std::string::npos ? 0 : line_break + 1;
  const std::size_t from = std::max(line_start, at >= 60 ? at - 60 : 0);
  const auto excerpt = [from](const std::string& s) {
    if (from >= s.size()) return std::string("(ends here)");
    std::string cut = s.substr(from, 120);
    for (char& c : cut)
      if (static_cast<unsigned char>(c) < 0x20 && c != '\n') c = '?';
    return cut;
  };
  return ::testing::AssertionFailure() << "texts differ: " << actual.size() << " bytes against " << expected.size()
                                       << " expected; first difference at byte " << at << ", line " << line
                                       << "\n  actual:   ..." << excerpt(actual) << "\n  expected: ..."
                                       << excerpt(expected);
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

CommandResult run_fsg(const std::string& args, const std::string& stdin_text, int timeout_seconds) {
  return run_fsg_as("", args, stdin_text, timeout_seconds);
}

CommandResult run_fsg_as(const std::string& prefix, const std::string& args, const std::string& stdin_text,
                         int timeout_seconds) {
  return run_shell(prefix + "\"$FSG\" " + args, stdin_text, timeout_seconds);
}

CommandResult run_shell(const std::string& command, const std::string& stdin_text, int timeout_seconds) {
  TempDir tmp;
  const std::string in = tmp.path("stdin"), out = tmp.path("stdout"), err = tmp.path("stderr");
  const std::string script = tmp.path("command.sh");
  write_text(in, stdin_text);
  write_text(script, command + "\n");
  // The temporary folder must be usable by a command that dropped privileges.
  std::filesystem::permissions(tmp.dir(), std::filesystem::perms::all);
  std::filesystem::permissions(in, std::filesystem::perms::all);
  std::filesystem::permissions(script, std::filesystem::perms::all);
  // timeout(1) runs the script in a process group of its own and signals the
  // whole group, so an fsg the script started dies with it.
  const std::string cmd = std::string("FSG='") + FSG_BINARY + "'; export FSG; timeout -k 5 " +
                          std::to_string(timeout_seconds) + " sh '" + script + "' <'" + in + "' >'" + out + "' 2>'" +
                          err + "'";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  if (r.exit_code == kTimedOutExit || r.exit_code == 128 + 9) {
    r.exit_code = kTimedOutExit;
    r.err += "[killed: still running after " + std::to_string(timeout_seconds) + " s]";
    ADD_FAILURE() << "command still running after " << timeout_seconds << " s, killed: " << command;
  }
#ifdef FSG_SANITIZER_EXIT_CODE
  // The sanitizer build: a report in the child is a failure of this test, even
  // of one that expects the child to fail (tests/sanitizer_defaults.cpp).
  if (r.exit_code == FSG_SANITIZER_EXIT_CODE)
    ADD_FAILURE() << "a sanitizer report in a child process (exit status " << FSG_SANITIZER_EXIT_CODE
                  << "): " << command << "\n" << r.err;
#endif
  return r;
}

int wait_for_child(int pid, int timeout_seconds, const std::string& what) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_seconds);
  int status = 0;
  while (true) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) return status;
    if (done < 0 && errno != EINTR) return -1;
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      ADD_FAILURE() << what << ": still running after " << timeout_seconds << " s, killed";
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace fsg::test
