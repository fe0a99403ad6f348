// bench_store --server ADDRESS: the same bulk insert and look-ups on the
// SQLite file and on a PostgreSQL server in one run, printed as ratios
// (server time / SQLite time; docs/storage.md, "PostgreSQL: measured"). Both
// must give the same answers, else the run fails (exit 1).
#include "bench/store/bench_store_backends.h"
#include "bench/store/store_workload.h"

#include "storage/store.h"

#include <libpq-fe.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <random>

namespace fsg::bench {
namespace {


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
    for (std::int64_t i = b; i < std::min(n, b + kBatch); ++i) {
      batch.push_back(random_node(rng, scene, i));
      if (points > 0) clouds.push_back(random_points(rng, batch.back().box, points));
    }
    const auto t0 = Clock::now();
    const std::vector<NodeId> ids = store.add_nodes(batch, clouds);
    secs += seconds_since(t0);
    first = std::min(first, *std::min_element(ids.begin(), ids.end()));
  }
  const auto t0 = Clock::now();
  tx.commit();
  return {secs + seconds_since(t0), scene, first};
}

std::int64_t server_bytes(const std::string& address) {
  PGconn* c = PQconnectdb(address.c_str());
  std::int64_t bytes = -1;
  if (PQstatus(c) == CONNECTION_OK) {
    PGresult* r = PQexec(c, "SELECT pg_database_size(current_database())");
    if (PQresultStatus(r) == PGRES_TUPLES_OK) bytes = std::atoll(PQgetvalue(r, 0, 0));
    PQclear(r);
  }
  PQfinish(c);
  return bytes;
}

struct Latency {
  double lite{0}, server{0};
  bool agree{true};
  std::size_t hits{0};
};

void report(const char* what, std::int64_t n, int queries, const Latency& t) {
  std::printf("  %-18s N=%-8lld SQLite %8.1f us/q  server %8.1f us/q  server/SQLite %5.2fx  %s (%zu hits)\n", what,
              static_cast<long long>(n), 1e6 * t.lite / queries, 1e6 * t.server / queries,
              t.server / std::max(t.lite, 1e-12), t.agree ? "same answers" : "ANSWERS DIFFER", t.hits);
}

// Answers with ids made relative to the scene's first id (the server's ids
// come from its sequence, which other scenes may have moved on).
void shift(std::vector<NodeId>& ids, NodeId first) {
  for (NodeId& id : ids) id -= first;
}
void shift(std::vector<Neighbor>& ns, NodeId first) {
  for (Neighbor& n : ns) n.id -= first;
}

template <class F>
void time_both(Latency& t, const NodeId first[2], F query) {
  auto t0 = Clock::now();
  auto a = query(0);
  t.lite += seconds_since(t0);
  t0 = Clock::now();
  auto b = query(1);
  t.server += seconds_since(t0);
  shift(a, first[0]);
  shift(b, first[1]);
  t.agree = t.agree && a == b;
  t.hits += a.size();
}

}  // namespace

int compare_backends(const std::string& server, std::int64_t max_n, int points, int queries, const std::string& dir) {
  std::printf("bench_store --server: %d points per node, %d queries per look-up; ratio = server / SQLite (below 1: "
              "the server is faster)\n",
              points, queries);
  for (std::int64_t n = 100000; n <= max_n; n *= 10) {
    const std::string path = dir + "/bench_store_backends_" + std::to_string(n) + ".fsg";
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
    std::optional<Store> lite = Store::open(path, OpenOptions{OpenOptions::Mode::Create});
    std::optional<Store> pgs = Store::open(server, OpenOptions{OpenOptions::Mode::Create});
    const std::string name = "bench_store_" + std::to_string(n);
    if (auto old = pgs->find_scene(name)) pgs->delete_scene(old->id);
    const std::int64_t before = server_bytes(server);
    const Inserted li = insert(*lite, name, n, points);
    const Inserted pi = insert(*pgs, name, n, points);
    const double lite_s = li.seconds, pg_s = pi.seconds;
    const std::int64_t after = server_bytes(server);
    lite.reset();  // the checkpoint: the file's real size
    const auto file_bytes = std::filesystem::file_size(path);
    lite = Store::open(path);
    std::printf("N=%lld: bulk insert SQLite %.2f s (%.0f nodes/s, %.0f bytes/node), server %.2f s (%.0f nodes/s, "
                "%.0f bytes/node): server/SQLite %.2fx\n",
                static_cast<long long>(n), lite_s, n / lite_s, double(file_bytes) / n, pg_s, n / pg_s,
                before >= 0 && after >= 0 ? double(after - before) / n : -1.0, pg_s / lite_s);
    std::mt19937_64 rng(777);
    std::uniform_real_distribution<double> xy(0.0, 100.0), z(0.0, 3.0);
    std::vector<Eigen::Vector3d> probes;
    for (int q = 0; q < queries; ++q) probes.emplace_back(xy(rng), xy(rng), z(rng));
    Store* stores[2] = {&*lite, &*pgs};
    const SceneId scenes[2] = {li.scene, pi.scene};
    const NodeId first[2] = {li.first_id, pi.first_id};
    stores[0]->nearest_nodes(scenes[0], probes[0], 1);  // SQLite's k-d tree is built once, outside the timing
    Latency overlap, radius, knn;
    for (const auto& p : probes) {
      const Box3 qbox{p - Eigen::Vector3d::Constant(0.5), p + Eigen::Vector3d::Constant(0.5)};
      time_both(overlap, first, [&](int b) { return stores[b]->nodes_overlapping(scenes[b], qbox); });
      time_both(radius, first, [&](int b) { return stores[b]->nodes_within(scenes[b], p, 1.0); });
      time_both(knn, first, [&](int b) { return stores[b]->nearest_nodes(scenes[b], p, 10); });
    }
    report("box overlap (1 m)", n, queries, overlap);
    report("radius (1 m)", n, queries, radius);
    report("10-nearest", n, queries, knn);
    pgs->delete_scene(pi.scene);
    lite.reset();
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
    for (const Latency* t : {&overlap, &radius, &knn})
      if (!t->agree) {
        std::fprintf(stderr, "bench_store: SQLite and the server gave different answers at N=%lld\n",
                     static_cast<long long>(n));
        return 1;
      }
  }
  return 0;
}

}  // namespace fsg::bench
