// Query latency: chain, ordinal and `near` queries through the engine (label
// index, planner, k-d tree / R*Tree probes, graph walks) against a brute-force
// evaluation of the same query (full scans, all-pairs box tests) in the same
// run, on synthetic kitchens of 10^3, 10^5 and 10^6 nodes. Prints p50/p99 and
// the ratio, and checks both give the same answer set. Two scenes per N: one
// with a kettle in every 200th cell (the answers grow with N) and a
// "small-answer" one with 10 kettles in all, where the 3-term chain + `near`
// has 40 answers at every N (the latency a planner asking for one grasp target
// sees in a large map; goal: p50 < 5 ms at 10^6).
//
//   bench_query [--max N] [--only N] [--reps R] [--dir DIR]
#include "bench/query/synthetic_kitchens.h"
#include "fsg/query.h"
#include "storage/store.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

using namespace fsg;
using Clock = std::chrono::steady_clock;

namespace {

// The brute force: the same meaning, evaluated by scanning everything.
struct Brute {
  const SceneGraph& g;
  std::unordered_map<NodeId, std::vector<const Edge*>> parents, children;
  std::unordered_map<NodeId, const Node*> by_id;
  explicit Brute(const SceneGraph& graph) : g(graph) {
    for (const Edge& e : g.edges) parents[e.child_id].push_back(&e), children[e.parent_id].push_back(&e);
    for (const Node& n : g.nodes) by_id[n.id] = &n;
  }
  const Node& node(NodeId id) const { return *by_id.at(id); }
  std::set<NodeId> near_kettle_cabinets() const {
    std::set<NodeId> out;
    std::vector<const Node*> kettles;
    for (const Node& k : g.nodes)
      if (k.label == "kettle") kettles.push_back(&k);
    for (const Node& c : g.nodes) {
      if (c.label != "cabinet") continue;
      for (const Node* k : kettles)
        if (box_gap(c.box, k->box) <= 0.5) {
          out.insert(c.id);
          break;
        }
    }
    return out;
  }
  std::set<NodeId> chain(bool second_from_top) const {
    const std::set<NodeId> cabs = near_kettle_cabinets();
    std::set<NodeId> out;
    for (const Node& h : g.nodes) {
      if (h.label != "handle") continue;
      for (const Edge* e : parents.at(h.id)) {
        const Node& d = node(e->parent_id);
        if (d.label != "drawer") continue;
        for (const Edge* e2 : parents.at(d.id)) {
          if (!cabs.count(e2->parent_id)) continue;
          if (second_from_top) {
            std::vector<double> zs;
            for (const Edge* s : children.at(e2->parent_id))
              if (node(s->child_id).label == "drawer") zs.push_back(node(s->child_id).centroid.z());
            std::sort(zs.rbegin(), zs.rend());
            if (zs.size() < 2 || std::abs(d.centroid.z() - zs[1]) > 1e-9) continue;
          }
          out.insert(h.id);
        }
      }
    }
    return out;
  }
};

struct Stats {
  double p50, p99;
};
Stats time_it(int reps, const std::function<std::size_t()>& f, std::size_t& answer) {
  std::vector<double> ms;
  for (int i = 0; i < reps; ++i) {
    const auto t0 = Clock::now();
    answer = f();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms[std::min(ms.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(ms.size())))]};
}

}  // namespace

int main(int argc, char** argv) {
  std::int64_t max_n = 1000000, only = 0;
  int reps = 200;
  std::string dir = std::filesystem::temp_directory_path().string();
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--max")) max_n = std::atoll(argv[i + 1]);
    if (!std::strcmp(argv[i], "--reps")) reps = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--dir")) dir = argv[i + 1];
    if (!std::strcmp(argv[i], "--only")) only = std::atoll(argv[i + 1]);
  }
  std::printf("%-9s %-12s %-44s %7s %10s %10s %12s %12s %8s\n", "nodes", "scene", "query", "answers", "p50 ms", "p99 ms",
              "brute p50", "brute p99", "speed-up");
  for (std::int64_t n : {1000LL, 100000LL, 1000000LL}) {
    if (n > max_n) break;
    if (only && n != only) continue;
   for (const std::int64_t kettles : {std::int64_t{0}, std::int64_t{10}}) {
    const std::string path = dir + "/fsg_bench_query_" + std::to_string(n) + ".fsg";
    std::filesystem::remove(path);
    const SceneGraph g = bench::synthetic_kitchens(n, kettles);
    const char* scene_kind = kettles ? "small-answer" : "kettle/200";
    {
      OpenOptions o;
      o.mode = OpenOptions::Mode::Create;
      Store s = Store::open(path, o);
      s.write_scene_graph(g);
    }
    const Brute brute(g);
    ql::Connection conn = ql::Database::open(path).connect();
    struct Q {
      const char* text;
      std::function<std::set<NodeId>()> brute;
    };
    std::vector<Q> queries = {
        {"handle <- drawer <- cabinet near kettle", [&] { return brute.chain(false); }},
    };
    if (!kettles) {
      queries.push_back({"handle <- drawer[2 from top] <- cabinet near kettle", [&] { return brute.chain(true); }});
      queries.push_back({"cabinet near kettle", [&] { return brute.near_kettle_cabinets(); }});
    }
    const int r = n >= 1000000 ? std::max(5, reps / 10) : reps;
    for (const Q& q : queries) {
      const ql::Result first = conn.execute(q.text);  // loads the scene snapshot once
      if (!first.ok()) {
        std::fprintf(stderr, "%s\n", first.error().c_str());
        return 1;
      }
      std::set<NodeId> engine_ids;
      for (const ql::Row& row : first.rows()) engine_ids.insert(row.id);
      const std::set<NodeId> brute_ids = q.brute();
      if (engine_ids != brute_ids) {
        std::fprintf(stderr, "MISMATCH on '%s': engine %zu, brute %zu\n", q.text, engine_ids.size(), brute_ids.size());
        return 1;
      }
      std::size_t a = 0, b = 0;
      const Stats se = time_it(r, [&] { return conn.execute(q.text).rows().size(); }, a);
      const Stats sb = time_it(std::max(3, r / 20), [&] { return q.brute().size(); }, b);
      std::printf("%-9lld %-12s %-44s %7zu %10.3f %10.3f %12.3f %12.3f %7.1fx\n",
                  static_cast<long long>(g.nodes.size()), scene_kind, q.text, a, se.p50, se.p99, sb.p50, sb.p99,
                  sb.p50 / se.p50);
    }
    std::filesystem::remove(path);
    std::filesystem::remove(path + "-wal");
    std::filesystem::remove(path + "-shm");
   }
  }
  return 0;
}
