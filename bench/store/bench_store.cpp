// Store benchmark: insert N nodes with geometry (Store::add_nodes, batches of
// 10^5 in one transaction), beside raw SQLite's bulk insert of rows of the same
// shape in the same run (the anchor ../shared/bench/sqlite_raw_insert.sql,
// reproduced below with N rows), then box-overlap, radius and k-nearest
// look-ups through the store's indexes, each against a brute-force scan of the
// same data in the same run. Prints times, the ratios and the bytes per node
// on disk. Exits 1 when an index answer differs from the brute force (a
// benchmark of a wrong answer measures nothing).
//
//   bench_store [--max N] [--points P] [--queries Q] [--dir DIR] [--check-gate] [--server ADDRESS
//               [--pg-index cube|postgis|both] [--sqlite side|no] [--min N] [--teardown delete|keep]]
// N runs over 10^3, 10^4, ... up to --max (default 10^6). --server then runs
// the SQLite file against a PostgreSQL database (bench_store_backends.h).
// The two inserts each run in a fresh process of their own, children of the
// benchmark (so both grow their page cache from untouched memory):
// --store-insert-child N --file PATH [--points P] is the store's insert,
// --raw-anchor-child N --dir DIR the raw anchor; each prints its wall and CPU
// seconds and page faults (the store's child also the scene and the new ids).
#include "bench/store/bench_store_backends.h"
#include "bench/store/store_workload.h"
#include "storage/store.h"

#include <spawn.h>
#include <sqlite3.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace fsg;
using namespace fsg::bench;

namespace {

// CPU seconds of this process (user + system). On a loaded machine a
// single-threaded insert's wall time is mostly waiting for a core; its CPU
// time is what the store and raw SQLite each cost.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Page faults of this process so far (minor: memory touched for the first
// time; on this virtual machine each costs microseconds).
long page_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt + u.ru_majflt;
}

struct Cost {
  double wall{0}, cpu{0};
  long faults{0};
};

// ../shared/bench/sqlite_raw_insert.sql with N rows (its only change): node-
// shaped rows (label, role, score, centroid, box, a 480-byte blob), a unique
// and a label index, an R*Tree row each, one transaction, WAL.
Cost raw_sqlite_insert_cost(const std::string& path, std::int64_t n) {
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
  const std::string script =
      "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA cache_size=-65536;"
      "CREATE TABLE nodes(id INTEGER PRIMARY KEY, scene INTEGER, external_id TEXT, label TEXT, role INTEGER, "
      "score REAL, cx REAL, cy REAL, cz REAL, minx REAL, miny REAL, minz REAL, maxx REAL, maxy REAL, maxz REAL, "
      "points BLOB, UNIQUE(scene, external_id));"
      "CREATE INDEX nodes_label ON nodes(scene, label);"
      "CREATE VIRTUAL TABLE rt USING rtree(id, minx, maxx, miny, maxy, minz, maxz);"
      "BEGIN;"
      "WITH RECURSIVE c(i) AS (SELECT 1 UNION ALL SELECT i+1 FROM c WHERE i < " + std::to_string(n) + ") "
      "INSERT INTO nodes SELECT i, 1, 'n'||i, 'label'||(i%50), i%3, 0.9, "
      "x, y, z, x-0.1, y-0.1, z-0.1, x+0.1, y+0.1, z+0.1, randomblob(480) "
      "FROM (SELECT i, ((i*7919)%100000)/1000.0 AS x, ((i*104729)%100000)/1000.0 AS y, "
      "((i*15485863)%3000)/1000.0 AS z FROM c);"
      "INSERT INTO rt SELECT id, minx, maxx, miny, maxy, minz, maxz FROM nodes;"
      "COMMIT;";
  sqlite3* db = nullptr;
  const long f0 = page_faults();
  const double c0 = cpu_seconds();
  const auto t0 = Clock::now();
  if (sqlite3_open(path.c_str(), &db) != SQLITE_OK || sqlite3_exec(db, script.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK) {
    std::fprintf(stderr, "bench_store: raw SQLite insert failed: %s\n", db ? sqlite3_errmsg(db) : "open");
    std::exit(1);
  }
  sqlite3_close(db);  // the last connection: checkpoints, as the store's close does
  const Cost cost{seconds_since(t0), cpu_seconds() - c0, page_faults() - f0};
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
  return cost;
}

// Runs this program again with `args` (a child of the benchmark: the store's
// insert or the raw anchor, each in a fresh process) and returns what it
// printed, or nothing when it could not run or failed.
std::optional<std::string> run_self(const std::vector<std::string>& args) {
  int out[2];
  if (pipe(out) != 0) return std::nullopt;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  std::vector<char*> argv{const_cast<char*>("bench_store")};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out[1]);
  std::optional<std::string> result;
  if (rc == 0) {
    std::string text;
    char buf[1 << 16];
    for (ssize_t got; (got = read(out[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(got));
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) result = std::move(text);
  }
  close(out[0]);
  return result;
}

// The raw anchor in a process of its own (this program, --raw-anchor-child
// N), as the anchor's README times it (`sqlite3 raw.db < ...`). The child
// times the insert itself (its start is not counted) and prints "WALL CPU
// FAULTS". Wall -1 when it could not run.
Cost raw_sqlite_insert_cost_in_child(const std::string& dir, std::int64_t n) {
  const std::optional<std::string> text = run_self({"--raw-anchor-child", std::to_string(n), "--dir", dir});
  Cost got;
  if (!text || std::sscanf(text->c_str(), "%lf %lf %ld", &got.wall, &got.cpu, &got.faults) != 3) return {-1, -1, 0};
  return got;
}

// The store's side of the comparison, in a process of its own as the anchor
// is (--store-insert-child): both sides then grow their 64 MiB page cache
// from memory the process has never touched. In the benchmark's own process
// the side that runs second reuses the memory the first one freed and takes
// about 17 500 fewer page faults at 10^5 (about 0.2-0.9 s of CPU on this
// virtual machine: docs/benchmarks.md, 2026-12-18 store25).
struct StoreInsert {
  Cost cost;
  SceneId scene{0};
  std::vector<NodeId> ids;  // in the order the rows were made
};

constexpr std::int64_t kBatch = 100000;  // nodes per add_nodes call

// The child: makes N nodes (and their points) from the benchmark's seed and
// inserts them through Store::add_nodes, in batches of 10^5 inside one
// transaction, into a new store at `path`. The rows are made before the clock
// runs (the raw anchor makes its own inside SQLite, at a cost far below the
// insert's). Prints "WALL CPU FAULTS SCENE", then the new ids one per line.
int store_insert_child(const std::string& path, std::int64_t n, int points) {
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
  std::mt19937_64 rng(12345);
  OpenOptions o;
  o.mode = OpenOptions::Mode::Create;
  Cost cost;
  std::vector<NodeId> all_ids;
  all_ids.reserve(static_cast<std::size_t>(n));
  std::optional<Store> opened = Store::open(path, o);
  Store& store = *opened;
  const SceneId scene = store.add_scene(Scene{0, "bench", {0, 0, 1}, std::nullopt, "", ""});
  const auto timed = [&](auto&& f) {
    const long f0 = page_faults();
    const double c0 = cpu_seconds();
    const auto t0 = Clock::now();
    f();
    cost.wall += seconds_since(t0);
    cost.cpu += cpu_seconds() - c0;
    cost.faults += page_faults() - f0;
  };
  {
    Store::Transaction tx(store);
    for (std::int64_t b = 0; b < n; b += kBatch) {
      std::vector<Node> batch;
      std::vector<PointCloud> clouds;
      random_batch(rng, scene, b, std::min(n, b + kBatch), points, batch, clouds);
      timed([&] {
        const std::vector<NodeId> ids = store.add_nodes(batch, clouds);
        all_ids.insert(all_ids.end(), ids.begin(), ids.end());
      });
    }
    // Commit and close (the checkpoint: the file size is then the real size)
    // are timed, as the anchor's COMMIT and close are.
    timed([&] {
      tx.commit();
      opened.reset();
    });
  }
  std::string out = std::to_string(cost.wall) + " " + std::to_string(cost.cpu) + " " + std::to_string(cost.faults) +
                    " " + std::to_string(scene) + "\n";
  for (const NodeId id : all_ids) out += std::to_string(id) + "\n";
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}

// Runs store_insert_child in a process of its own and reads what it printed.
StoreInsert store_insert_in_child(const std::string& path, std::int64_t n, int points) {
  const std::optional<std::string> text =
      run_self({"--store-insert-child", std::to_string(n), "--file", path, "--points", std::to_string(points)});
  if (!text) throw std::runtime_error("the store's insert of " + std::to_string(n) + " nodes (a child process) failed");
  StoreInsert got;
  std::istringstream in(*text);
  in >> got.cost.wall >> got.cost.cpu >> got.cost.faults >> got.scene;
  got.ids.resize(static_cast<std::size_t>(n));
  for (NodeId& id : got.ids) in >> id;
  if (!in) throw std::runtime_error("the store's insert of " + std::to_string(n) + " nodes printed no ids");
  return got;
}

bool by_distance(const Neighbor& a, const Neighbor& b) {
  return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
}

struct Timing {
  double indexed{0}, brute{0};
  std::size_t hits{0};
  bool agree{true};
};

void report(const char* what, std::int64_t n, int queries, const Timing& t) {
  std::printf("  %-18s N=%-8lld %6d queries  indexed %9.1f us/q  brute %10.1f us/q  ratio %7.1fx  %s (%zu hits)\n",
              what, static_cast<long long>(n), queries, 1e6 * t.indexed / queries, 1e6 * t.brute / queries,
              t.brute / std::max(t.indexed, 1e-12), t.agree ? "same answers" : "ANSWERS DIFFER", t.hits);
}

}  // namespace

int run(int argc, char** argv) {
  std::int64_t max_n = 1000000;
  int points = 32, queries = 200;
  std::string dir = std::filesystem::temp_directory_path().string();
  // Each run's files carry its process id: two runs at once (ctest -j2 runs
  // the benchmark's two gate tests together) must not share a database.
  const std::string run_tag = std::to_string(::getpid()) + "_";
  bool check_gate = false;  // --check-gate: add a false brute-force hit, so the run must fail
  std::string server;       // --server: also both backends side by side
  // Every argument is checked first: a misspelt flag (or --help) must not
  // start a run of many minutes with the defaults.
  const char* usage =
      "usage: bench_store [--max N] [--points P] [--queries Q] [--dir DIR] [--check-gate] [--server ADDRESS\n"
      "                   [--pg-index cube|postgis|both] [--sqlite side|no] [--min N] [--teardown delete|keep]]\n";
  for (int i = 1; i < argc; ++i) {
    static const char* const with_value[] = {"--max",    "--points", "--queries", "--dir",     "--server",
                                             "--pg-index", "--sqlite", "--min",    "--teardown", "--raw-anchor-child",
                                             "--store-insert-child", "--file"};
    const bool takes_value = std::any_of(std::begin(with_value), std::end(with_value),
                                         [&](const char* f) { return !std::strcmp(argv[i], f); });
    if (takes_value && i + 1 < argc) {
      ++i;
      continue;
    }
    if (!std::strcmp(argv[i], "--check-gate")) continue;
    const bool help = !std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h");
    if (!help) std::fprintf(stderr, "bench_store: %s '%s'\n", takes_value ? "no value after" : "unknown argument", argv[i]);
    std::fputs(usage, help ? stdout : stderr);
    return help ? 0 : 2;
  }
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--max")) max_n = std::atoll(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--points")) points = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--queries")) queries = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--dir")) dir = argv[i + 1];
    else if (!std::strcmp(argv[i], "--server")) server = argv[i + 1];
  }
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--check-gate")) check_gate = true;
  for (int i = 1; i + 1 < argc; i += 2)
    if (!std::strcmp(argv[i], "--raw-anchor-child")) {  // the anchor alone (raw_sqlite_insert_cost_in_child)
      const Cost c = raw_sqlite_insert_cost(dir + "/bench_store_raw_" + run_tag + "child.db", std::atoll(argv[i + 1]));
      std::printf("%.6f %.6f %ld\n", c.wall, c.cpu, c.faults);
      return 0;
    }
  for (int i = 1; i + 1 < argc; i += 2)
    if (!std::strcmp(argv[i], "--store-insert-child")) {  // the store's insert alone (store_insert_in_child)
      const char* file = nullptr;
      for (int j = 1; j + 1 < argc; j += 2)
        if (!std::strcmp(argv[j], "--file")) file = argv[j + 1];
      if (!file) {
        std::fputs("bench_store: --store-insert-child needs --file\n", stderr);
        return 2;
      }
      return store_insert_child(file, std::atoll(argv[i + 1]), points);
    }
  if (!server.empty() && bench::skip_sqlite_figures(argc, argv))
    return bench::compare_backends(server, max_n, points, queries, dir, argc, argv);
  std::printf("bench_store: %d points per node, %d queries per look-up; brute = scan of all nodes in memory\n",
              points, queries);
  for (std::int64_t n = 1000; n <= max_n; n *= 10) {
    const std::string path = dir + "/bench_store_" + run_tag + std::to_string(n) + ".fsg";
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
    // Both sides in processes of their own (store_insert_in_child): the
    // store's insert, then the raw anchor.
    const StoreInsert inserted = store_insert_in_child(path, n, points);
    const Cost& ins = inserted.cost;
    const SceneId scene = inserted.scene;
    const auto bytes = std::filesystem::file_size(path);
    const Cost raw = raw_sqlite_insert_cost_in_child(dir, n);
    if (raw.wall < 0) throw std::runtime_error("raw SQLite's insert of " + std::to_string(n) + " rows (a child process) failed");
    std::printf("N=%lld: insert %.2f s (%.0f nodes/s), %.0f bytes/node on disk (%.1f MB); raw SQLite, same shape, "
                "same run: %.2f s (%.0f nodes/s): store at %.0f%% of raw SQLite; CPU store %.2f s, raw %.2f s: "
                "%.0f%%\n",
                static_cast<long long>(n), ins.wall, n / ins.wall, double(bytes) / n, bytes / 1e6, raw.wall,
                n / raw.wall, 100.0 * raw.wall / ins.wall, ins.cpu, raw.cpu, 100.0 * raw.cpu / ins.cpu);
    std::printf("  each in a process of its own; page faults: store %ld, raw %ld\n", ins.faults, raw.faults);

    // The same nodes again, from the same seed (the child made them so), with
    // the ids the store gave them, for the brute force.
    std::mt19937_64 rng(12345);
    std::vector<Node> nodes;
    nodes.reserve(static_cast<std::size_t>(n));
    for (std::int64_t i = 0; i < n; ++i) {
      nodes.push_back(random_node(rng, scene, i));
      nodes.back().id = inserted.ids[static_cast<std::size_t>(i)];
      if (points > 0) random_points(rng, nodes.back().box, points);  // the rng's draws, as in the child
    }
    std::sort(nodes.begin(), nodes.end(), [](const Node& a, const Node& b) { return a.id < b.id; });

    Store store = Store::open(path);
    std::uniform_real_distribution<double> xy(0.0, 100.0), z(0.0, 3.0);
    std::vector<Eigen::Vector3d> probes;
    for (int q = 0; q < queries; ++q) probes.emplace_back(xy(rng), xy(rng), z(rng));
    store.nearest_nodes(scene, probes[0], 1);  // build the k-d tree outside the timing

    Timing overlap;
    for (const auto& p : probes) {
      const Box3 qbox{p - Eigen::Vector3d::Constant(0.5), p + Eigen::Vector3d::Constant(0.5)};
      auto t0 = Clock::now();
      const auto got = store.nodes_overlapping(scene, qbox);
      overlap.indexed += seconds_since(t0);
      t0 = Clock::now();
      std::vector<NodeId> want;
      for (const Node& node : nodes)
        if (boxes_overlap(node.box, qbox)) want.push_back(node.id);
      overlap.brute += seconds_since(t0);
      overlap.agree = overlap.agree && got == want;
      overlap.hits += got.size();
    }
    report("box overlap (1 m)", n, queries, overlap);

    Timing radius, knn;
    for (const auto& p : probes) {
      auto t0 = Clock::now();
      const auto got = store.nodes_within(scene, p, 1.0);
      radius.indexed += seconds_since(t0);
      t0 = Clock::now();
      std::vector<Neighbor> want;
      for (const Node& node : nodes) {
        const double d = (node.centroid - p).norm();
        if (d <= 1.0) want.push_back({node.id, d});
      }
      std::sort(want.begin(), want.end(), by_distance);
      if (check_gate) want.push_back({kNoNode, 0.0});
      radius.brute += seconds_since(t0);
      radius.agree = radius.agree && got == want;
      radius.hits += got.size();

      t0 = Clock::now();
      const auto got_k = store.nearest_nodes(scene, p, 10);
      knn.indexed += seconds_since(t0);
      // Each brute force pays for its own pass over every node: the
      // distances are not shared between the radius and k-nearest baselines.
      t0 = Clock::now();
      std::vector<Neighbor> all;
      all.reserve(nodes.size());
      for (const Node& node : nodes) all.push_back({node.id, (node.centroid - p).norm()});
      std::partial_sort(all.begin(), all.begin() + std::min<std::size_t>(10, all.size()), all.end(), by_distance);
      all.resize(std::min<std::size_t>(10, all.size()));
      knn.brute += seconds_since(t0);
      knn.agree = knn.agree && got_k == all;
      knn.hits += got_k.size();
    }
    report("radius (1 m)", n, queries, radius);
    report("10-nearest", n, queries, knn);
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
    for (const Timing* t : {&overlap, &radius, &knn})
      if (!t->agree) {
        std::fprintf(stderr, "bench_store: the index and the brute force gave different answers at N=%lld\n",
                     static_cast<long long>(n));
        return 1;
      }
  }
  if (!server.empty()) return bench::compare_backends(server, max_n, points, queries, dir, argc, argv);
  return 0;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_store: %s\n", e.what());
    return 1;
  }
}
