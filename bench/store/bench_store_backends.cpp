// bench_store --server ADDRESS: the same bulk insert and look-ups on the
// SQLite file and on a PostgreSQL server in one run, printed as ratios
// (server time / SQLite time; docs/storage.md, "PostgreSQL: measured"), in one
// or both of the server's spatial index layouts (cube, PostGIS). All must give
// the same answers, else the run fails (exit 1).
#include "bench/store/bench_store_backends.h"
#include "bench/store/store_workload.h"

#include "storage/postgres/pg_spatial_index.h"
#include "storage/store.h"

#include <libpq-fe.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <random>

namespace fsg::bench {
namespace {

using Layout = pg_spatial_index::Layout;

const char* arg(int argc, char** argv, const char* name) {
  for (int i = 1; i + 1 < argc; i += 2)
    if (!std::strcmp(argv[i], name)) return argv[i + 1];
  return nullptr;
}

struct Inserted {
  double seconds{0};
  SceneId scene{0};
  NodeId first_id{0};
};

// Inserts n nodes in batches of 10^5 in one transaction into scene `name`:
// the seconds (commit included), the scene and its smallest node id.
Inserted insert(Store& store, const std::string& name, std::int64_t n, int points) {
  if (auto old = store.find_scene(name)) store.delete_scene(old->id);
  const SceneId scene = store.add_scene(Scene{0, name, {0, 0, 1}, std::nullopt, "", ""});
  std::mt19937_64 rng(12345);
  double secs = 0;
  NodeId first = std::numeric_limits<NodeId>::max();
  Store::Transaction tx(store);
  constexpr std::int64_t kBatch = 100000;
  for (std::int64_t b = 0; b < n; b += kBatch) {
    std::vector<Node> batch;
    std::vector<PointCloud> clouds;
    random_batch(rng, scene, b, std::min(n, b + kBatch), points, batch, clouds);
    const auto t0 = Clock::now();
    const std::vector<NodeId> ids = store.add_nodes(batch, clouds);
    secs += seconds_since(t0);
    first = std::min(first, *std::min_element(ids.begin(), ids.end()));
  }
  const auto t0 = Clock::now();
  tx.commit();
  return {secs + seconds_since(t0), scene, first};
}

// Runs SQL on the server outside any transaction (VACUUM, ANALYZE); the first
// value, or -1 on failure (printed).
std::int64_t server_sql(const std::string& address, const char* sql) {
  PGconn* c = PQconnectdb(address.c_str());
  std::int64_t value = -1;
  if (PQstatus(c) == CONNECTION_OK) {
    PGresult* r = PQexec(c, sql);
    if (PQresultStatus(r) == PGRES_TUPLES_OK && PQntuples(r) > 0) value = std::atoll(PQgetvalue(r, 0, 0));
    else if (PQresultStatus(r) == PGRES_COMMAND_OK) value = 0;
    else std::fprintf(stderr, "bench_store: %s: %s", sql, PQresultErrorMessage(r));
    PQclear(r);
  } else {
    std::fprintf(stderr, "bench_store: %s", PQerrorMessage(c));
  }
  PQfinish(c);
  return value;
}

// The nodes' bytes on the server: the two tables with their indexes and TOAST.
std::int64_t node_bytes(const std::string& address) {
  return server_sql(address, "SELECT pg_total_relation_size('nodes') + pg_total_relation_size('node_geometry')");
}

// Per look-up kind: each probe's seconds and answer (ids relative to the scene's first id).
struct Timed {
  std::vector<double> seconds;
  std::vector<std::vector<NodeId>> ids;
  std::vector<std::vector<Neighbor>> neighbors;
  double mean() const {
    double s = 0;
    for (double t : seconds) s += t;
    return seconds.empty() ? 0 : s / seconds.size();
  }
  double p50() const {
    if (seconds.empty()) return 0;
    std::vector<double> v = seconds;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  }
  bool same_answers(const Timed& o) const { return ids == o.ids && neighbors == o.neighbors; }
  std::size_t hits() const {
    std::size_t h = 0;
    for (const auto& a : ids) h += a.size();
    for (const auto& a : neighbors) h += a.size();
    return h;
  }
};

struct Run {
  std::string name;  // SQLite, cube, postgis
  double insert_s{0};
  double bytes_per_node{-1};
  Timed overlap, radius, knn;
};

// The three look-ups at every probe, one kind after another (a warm-up call first: SQLite's k-d tree is built once).
void time_lookups(Store& store, SceneId scene, NodeId first, const std::vector<Eigen::Vector3d>& probes, Run& run) {
  store.nearest_nodes(scene, probes[0], 1);
  for (const auto& p : probes) {
    const Box3 qbox{p - Eigen::Vector3d::Constant(0.5), p + Eigen::Vector3d::Constant(0.5)};
    auto t0 = Clock::now();
    std::vector<NodeId> ids = store.nodes_overlapping(scene, qbox);
    run.overlap.seconds.push_back(seconds_since(t0));
    for (NodeId& id : ids) id -= first;
    run.overlap.ids.push_back(std::move(ids));
    t0 = Clock::now();
    std::vector<Neighbor> within = store.nodes_within(scene, p, 1.0);
    run.radius.seconds.push_back(seconds_since(t0));
    for (Neighbor& n : within) n.id -= first;
    run.radius.neighbors.push_back(std::move(within));
    t0 = Clock::now();
    std::vector<Neighbor> near = store.nearest_nodes(scene, p, 10);
    run.knn.seconds.push_back(seconds_since(t0));
    for (Neighbor& n : near) n.id -= first;
    run.knn.neighbors.push_back(std::move(near));
  }
}

// One look-up kind across the runs; runs[0] is the reference (SQLite, or the first layout).
bool report(const char* what, std::int64_t n, const std::vector<Run>& runs, Timed Run::*kind) {
  const Timed& ref = runs[0].*kind;
  std::printf("  %-18s N=%-8lld", what, static_cast<long long>(n));
  bool agree = true;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Timed& t = runs[i].*kind;
    std::printf("  %s p50 %.1f us (mean %.1f)", runs[i].name.c_str(), 1e6 * t.p50(), 1e6 * t.mean());
    if (i > 0) std::printf(" %s/%s %.2fx", runs[i].name.c_str(), runs[0].name.c_str(), t.p50() / std::max(ref.p50(), 1e-12));
    agree = agree && t.same_answers(ref);
  }
  std::printf("  %s (%zu hits)\n", agree ? "same answers" : "ANSWERS DIFFER", ref.hits());
  return agree;
}

}  // namespace

bool skip_sqlite_figures(int argc, char** argv) { return arg(argc, argv, "--sqlite") != nullptr; }

int compare_backends(const std::string& server, std::int64_t max_n, int points, int queries, const std::string& dir,
                     int argc, char** argv) {
  const char* index = arg(argc, argv, "--pg-index");
  std::vector<Layout> layouts;
  if (!index || !std::strcmp(index, "cube")) layouts = {Layout::Cube};
  else if (!std::strcmp(index, "postgis")) layouts = {Layout::Postgis};
  else if (!std::strcmp(index, "both")) layouts = {Layout::Cube, Layout::Postgis};
  else {
    std::fprintf(stderr, "bench_store: --pg-index takes cube, postgis or both, not '%s'\n", index);
    return 1;
  }
  const char* sqlite = arg(argc, argv, "--sqlite");
  if (sqlite && std::strcmp(sqlite, "side") && std::strcmp(sqlite, "no")) {
    std::fprintf(stderr, "bench_store: --sqlite takes side or no, not '%s'\n", sqlite);
    return 1;
  }
  const bool with_sqlite = !sqlite || !std::strcmp(sqlite, "side");
  const char* teardown = arg(argc, argv, "--teardown");
  if (teardown && std::strcmp(teardown, "delete") && std::strcmp(teardown, "keep")) {
    std::fprintf(stderr, "bench_store: --teardown takes delete or keep, not '%s'\n", teardown);
    return 1;
  }
  const bool delete_scenes = !teardown || !std::strcmp(teardown, "delete");
  const char* min_arg = arg(argc, argv, "--min");
  const std::int64_t min_n = min_arg ? std::atoll(min_arg) : 100000;
  if (min_n < 1 || queries < 1) {
    std::fprintf(stderr, "bench_store: --min and --queries must be at least 1\n");
    return 1;
  }
  std::printf("bench_store --server: %d points per node, %d queries per look-up; ratio = p50 / the first column's p50 "
              "(below 1: faster); insert, then ANALYZE (untimed) on the server\n",
              points, queries);
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> xy(0.0, 100.0), z(0.0, 3.0);
  std::vector<Eigen::Vector3d> probes;
  for (int q = 0; q < queries; ++q) probes.emplace_back(xy(rng), xy(rng), z(rng));
  for (std::int64_t n = min_n; n <= max_n; n *= 10) {
    const std::string name = "bench_store_" + std::to_string(n);
    std::vector<Run> runs;
    if (with_sqlite) {
      const std::string path = dir + "/bench_store_backends_" + std::to_string(n) + ".fsg";
      for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
      Run run;
      run.name = "SQLite";
      Inserted li;
      {
        Store lite = Store::open(path, OpenOptions{OpenOptions::Mode::Create});
        li = insert(lite, name, n, points);
      }  // closed: the checkpoint, the file's real size
      run.insert_s = li.seconds;
      run.bytes_per_node = double(std::filesystem::file_size(path)) / n;
      Store lite = Store::open(path);
      time_lookups(lite, li.scene, li.first_id, probes, run);
      runs.push_back(std::move(run));
      for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
    }
    for (Layout layout : layouts) {
      Run run;
      run.name = layout == Layout::Cube ? "cube" : "postgis";
      {
        Store init = Store::open(server, OpenOptions{OpenOptions::Mode::Create});  // the schema, if new
        if (auto old = init.find_scene(name)) init.delete_scene(old->id);
      }
      pg_spatial_index::convert(server, layout);
      // Leftovers of earlier runs would hide this one's size. (This leaves the
      // table's statistics saying "empty": add_nodes' ANALYZE then matters.)
      server_sql(server, "VACUUM FULL nodes");
      server_sql(server, "VACUUM FULL node_geometry");
      const std::int64_t before = node_bytes(server);
      Store pgs = Store::open(server, OpenOptions{OpenOptions::Mode::Create});
      const Inserted pi = insert(pgs, name, n, points);
      run.insert_s = pi.seconds;
      const std::int64_t after = node_bytes(server);
      if (before >= 0 && after >= 0) run.bytes_per_node = double(after - before) / n;
      server_sql(server, "ANALYZE nodes");
      time_lookups(pgs, pi.scene, pi.first_id, probes, run);
      runs.push_back(std::move(run));
      std::printf("  (N=%lld %s: database %.1f MB)\n", static_cast<long long>(n), runs.back().name.c_str(),
                  server_sql(server, "SELECT pg_database_size(current_database())") / 1e6);
      // The scene's rows go with it (a cascade over nine foreign keys per node: 12 minutes at
      // 3*10^6), unless --teardown keep leaves them for the caller to drop the database.
      if (delete_scenes) pgs.delete_scene(pi.scene);
    }
    std::printf("N=%lld: bulk insert", static_cast<long long>(n));
    for (std::size_t i = 0; i < runs.size(); ++i) {
      std::printf("%s %s %.2f s (%.0f nodes/s, %.0f bytes/node)", i ? "," : "", runs[i].name.c_str(), runs[i].insert_s,
                  n / runs[i].insert_s, runs[i].bytes_per_node);
      if (i > 0) std::printf(" %s/%s %.2fx", runs[i].name.c_str(), runs[0].name.c_str(), runs[i].insert_s / runs[0].insert_s);
    }
    std::printf("\n");
    bool agree = report("box overlap (1 m)", n, runs, &Run::overlap);
    agree = report("radius (1 m)", n, runs, &Run::radius) && agree;
    agree = report("10-nearest", n, runs, &Run::knn) && agree;
    std::fflush(stdout);
    if (!agree) {
      std::fprintf(stderr, "bench_store: the backends or layouts gave different answers at N=%lld\n",
                   static_cast<long long>(n));
      return 1;
    }
  }
  return 0;
}

}  // namespace fsg::bench
