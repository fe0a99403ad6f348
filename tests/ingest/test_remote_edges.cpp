// Remote edges end to end: a simulated bedroom whose TV remote lies on the
// nightstand, far from the TV. The default map's remote section makes the
// pair a candidate without containment; the temporal optimisation decides it.
#include "ingest/pipeline/ingest_run.h"
#include "ingest/sequence/sequence_reader.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <tuple>

namespace fsg {
namespace {

TEST(RemoteEdges, TheRemoteControlOperatesTheTelevision) {
  test::TempDir dir;
  const std::string seq = dir.path("bedroom"), db = test::store_address(dir, "b.fsg");
  test::fsg_out("synth " + seq + " --scene bedroom --seed 1 --frames 20 --width 320 --height 240 --profile v1");
  test::fsg_out("ingest " + test::quoted(db) + " " + seq + " --quiet");
  const auto j = nlohmann::json::parse(test::fsg_out("query " + test::quoted(db) + " --json 'remote <-[remote] television'"));
  ASSERT_EQ(j["rows"].size(), 1u) << j.dump();
  EXPECT_EQ(j["rows"][0]["label"], "remote control");
  // The edge is stored as a remote edge with the map's relation, not as a part edge.
  const auto part = nlohmann::json::parse(test::fsg_out("query " + test::quoted(db) + " --json 'remote <-[part] television'"));
  EXPECT_EQ(part["rows"].size(), 0u) << part.dump();
  int remote_edges = 0;
  const auto graph = nlohmann::json::parse(test::fsg_out("export " + test::quoted(db) + " --format json"));
  for (const auto& e : graph["scenes"][0]["edges"])
    if (e["kind"] == "remote") {
      ++remote_edges;
      EXPECT_EQ(e["relation"], "turn on or turn off");
    }
  EXPECT_EQ(remote_edges, 1);
}

// Every edge by the engine's ids (external_id "engine:N"), which do not depend
// on the store's write order.
std::vector<std::tuple<std::string, std::string, int, double, double>> edges_of(const Store& store) {
  const SceneGraph g = store.read_scene_graph(store.scenes().front().id, false);
  std::map<NodeId, std::string> ext;
  for (const Node& n : g.nodes) ext[n.id] = n.external_id;
  std::vector<std::tuple<std::string, std::string, int, double, double>> out;
  for (const Edge& e : g.edges)
    out.emplace_back(ext[e.child_id], ext[e.parent_id], static_cast<int>(e.kind), e.posterior, e.log_odds);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RemoteEdges, ResumeKeepsTheRemoteEvidence) {
  test::TempDir dir;
  const std::string seq = dir.path("bedroom");
  test::fsg_out("synth " + seq + " --scene bedroom --seed 1 --frames 20 --width 320 --height 240 --profile v1");
  IngestRunOptions o;
  o.sequence = seq;
  o.batch_frames = 5;
  Store full = Store::open(test::store_address(dir, "full.fsg"), OpenOptions{OpenOptions::Mode::Create});
  run_ingest(full, o);
  // Interrupted after 13 frames (10 committed), then resumed.
  Store cut = Store::open(test::store_address(dir, "cut.fsg"), OpenOptions{OpenOptions::Mode::Create});
  {
    auto reader = SequenceReader::open(seq, ReadOptions{});
    IngestOptions io;
    io.scene_name = reader->info().name;
    io.sequence_path = seq;
    io.similarity = default_label_similarity();
    io.batch_frames = 5;
    IngestSession s(cut, reader->info(), io);
    for (std::size_t i = 0; i < 13; ++i) s.feed(reader->read_frame(i));
  }
  IngestRunOptions again = o;
  again.resume = true;
  EXPECT_EQ(run_ingest(cut, again).frames_processed, 10u);
  const auto a = edges_of(full), b = edges_of(cut);
  EXPECT_EQ(a, b);
  EXPECT_EQ(std::count_if(a.begin(), a.end(), [](const auto& e) { return std::get<2>(e) == 1; }), 1);
}

}  // namespace
}  // namespace fsg
