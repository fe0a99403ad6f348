// The ingest driver: CLI, online API, store contents, kill-and-resume.
#include "ingest/pipeline/ingest_run.h"
#include "ingest/pipeline/ingest_session.h"
#include "ingest/sequence/sequence_reader.h"
#include "tests/ingest/box_sequence.h"
#include "tests/ingest/stopped_ingest.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <set>
#include <thread>

namespace fsg {
namespace {

using test::TempDir;

// Everything of a stored scene except row ids that depend on write order.
struct Flat {
  std::vector<Node> nodes;
  std::vector<std::tuple<NodeId, NodeId, std::string, double, double, double, int>> edges;
  std::vector<Candidate> candidates;
  std::vector<CandidateSnapshot> history;
  std::vector<Observation> observations;
  std::vector<std::pair<NodeId, PointCloud>> geometry;
  std::vector<NodeMerge> merges;
  std::vector<std::pair<NodeId, LabelVotes>> label_votes;
};

Flat flatten(const Store& store, SceneId scene) {
  const SceneGraph g = store.read_scene_graph(scene, true);
  Flat f;
  f.nodes = g.nodes;
  for (auto& n : f.nodes) n.scene_id = 0;
  for (const Edge& e : g.edges)
    f.edges.emplace_back(e.child_id, e.parent_id, e.relation, e.posterior, e.log_odds, e.decision, int(e.status));
  std::sort(f.edges.begin(), f.edges.end());
  f.candidates = g.candidates;
  f.history = g.candidate_history;
  f.observations = g.observations;
  f.geometry = g.geometry;
  f.merges = store.merges(scene);
  f.label_votes = g.label_votes;
  return f;
}

void expect_same(const Flat& a, const Flat& b) {
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.candidates, b.candidates);
  EXPECT_EQ(a.history, b.history);
  EXPECT_EQ(a.observations, b.observations);
  EXPECT_EQ(a.geometry, b.geometry);
  EXPECT_EQ(a.merges, b.merges);
  EXPECT_EQ(a.label_votes, b.label_votes);
  EXPECT_FALSE(a.nodes.empty());
  EXPECT_FALSE(a.edges.empty());
}

std::map<std::string, std::vector<const Node*>> by_label(const std::vector<Node>& nodes) {
  std::map<std::string, std::vector<const Node*>> out;
  for (const Node& n : nodes) out[n.label].push_back(&n);
  return out;
}

TEST(Ingest, CliBuildsTheGroundTruthGraphAndEchoesItsConfig) {
  TempDir dir;
  const auto K = test::box_camera(160, 120);
  test::write_box_sequence(dir.path("seq"), "kitchen", test::small_kitchen(), K, 8);
  const auto r = test::run_fsg("ingest " + test::quoted(test::store_address(dir, "g.fsg")) + " " + dir.path("seq") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ingested scene 'kitchen': 7 nodes (7 active, 0 tentative, 0 retired), 5 edges, 8 frames"), std::string::npos) << r.out;
  Store store = Store::open(test::store_address(dir, "g.fsg"), OpenOptions{OpenOptions::Mode::ReadOnly});
  const Scene s = store.get_scene("kitchen");
  EXPECT_NE(s.config_json.find("\"fsg-engine-config\""), std::string::npos);
  EXPECT_NE(s.config_json.find("\"fsg-interactability\""), std::string::npos);
  EXPECT_EQ(s.source, "ingest:" + dir.path("seq"));
  const auto nodes = store.nodes(s.id);
  const auto labels = by_label(nodes);
  ASSERT_EQ(labels.at("handle").size(), 2u);
  ASSERT_EQ(labels.at("drawer").size(), 2u);
  // Each handle's parent is the drawer at its height; each drawer's is the cabinet.
  for (const Node* h : labels.at("handle")) {
    const auto pe = store.parent_edges(h->id);
    ASSERT_EQ(pe.size(), 1u);
    const Node parent = store.get_node(pe[0].parent_id);
    EXPECT_EQ(parent.label, "drawer");
    EXPECT_NEAR(parent.centroid.z(), h->centroid.z(), 0.1);
    EXPECT_EQ(pe[0].relation, "pull to open or close");
  }
  for (const Node* d : labels.at("drawer"))
    EXPECT_EQ(store.get_node(store.parent_edges(d->id).at(0).parent_id).label, "cabinet");
  EXPECT_EQ(store.get_node(store.parent_edges(labels.at("cap")[0]->id).at(0).parent_id).label, "bottle");
  // Candidate distributions with history were stored.
  const auto cands = store.candidates(labels.at("cap")[0]->id);
  ASSERT_EQ(cands.size(), 2u);  // the bottle and the null parent
  EXPECT_FALSE(store.candidate_history(labels.at("cap")[0]->id).empty());
  // Every node's label votes are stored: one label each here (the boxes'
  // detections carry one), holding the sum of its detections' scores.
  std::map<NodeId, LabelVotes> votes;
  for (auto& [id, v] : store.scene_label_votes(s.id)) votes[id] = v;
  ASSERT_EQ(votes.size(), nodes.size());
  for (const Node& n : nodes) {
    ASSERT_EQ(votes[n.id].size(), 1u) << n.label;
    EXPECT_EQ(votes[n.id].begin()->first, n.label);
    EXPECT_NEAR(votes[n.id].begin()->second, n.score * double(n.observation_count), 1e-9) << n.label;
  }
  // The finished ingest cannot be resumed, and the scene name is taken.
  auto again = test::run_fsg("ingest " + test::quoted(test::store_address(dir, "g.fsg")) + " " + dir.path("seq") + " --quiet");
  EXPECT_EQ(again.exit_code, 1);
  // One prefix: the library's message carries no "ingest: " of its own (issue 24).
  EXPECT_EQ(again.err, "fsg ingest: scene 'kitchen' already exists (choose another --scene, or --resume an interrupted "
                       "ingest)\n");
  again = test::run_fsg("ingest " + test::quoted(test::store_address(dir, "g.fsg")) + " " + dir.path("seq") + " --quiet --resume");
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("cannot resume scene 'kitchen': its ingest already finished"), std::string::npos) << again.err;
}

TEST(Ingest, StrideAndAblationAreRecorded) {
  TempDir dir;
  test::write_box_sequence(dir.path("seq"), "kitchen", test::small_kitchen(), test::box_camera(160, 120), 8);
  const auto r = test::run_fsg("ingest " + test::quoted(test::store_address(dir, "g.fsg")) + " " + dir.path("seq") +
                               " --quiet --stride 3 --scene k3 --ablation no-go-count");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ingested scene 'k3': 7 nodes (7 active, 0 tentative, 0 retired), 5 edges, 3 frames"), std::string::npos) << r.out;  // 0, 3, 6
  Store store = Store::open(test::store_address(dir, "g.fsg"), OpenOptions{OpenOptions::Mode::ReadOnly});
  const Scene s = store.get_scene("k3");
  EXPECT_NE(s.config_json.find("\"ablation\": \"no-go-count\""), std::string::npos);
  std::set<FrameIndex> frames;
  for (const Observation& o : store.scene_observations(s.id)) frames.insert(o.frame);
  EXPECT_EQ(frames, (std::set<FrameIndex>{0, 3, 6}));
}

TEST(Ingest, CliRejectsBadOptions) {
  TempDir dir;
  auto r = test::run_fsg("ingest " + test::quoted(test::store_address(dir, "g.fsg")) + " " + dir.path("nowhere") + " --stride 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--stride must be at least 1"), std::string::npos);
  r = test::run_fsg("ingest " + test::quoted(test::store_address(dir, "g.fsg")) + " " + dir.path("nowhere") + " --ablation fancy");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown ablation 'fancy'"), std::string::npos);
  r = test::run_fsg("ingest " + test::quoted(test::store_address(dir, "g.fsg")) + " " + dir.path("nowhere"));
  EXPECT_EQ(r.exit_code, 1);
  test::write_text(dir.path("bad.json"), R"({"association": {"tau": 1}})");
  TempDir seq;
  test::write_box_sequence(seq.path("s"), "k", test::small_kitchen(), test::box_camera(160, 120), 2);
  r = test::run_fsg("ingest " + test::quoted(test::store_address(dir, "g2.fsg")) + " " + seq.path("s") + " --config " + dir.path("bad.json"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg ingest: " + dir.path("bad.json") + ": association.tau: unknown setting\n");
}

TEST(Ingest, OnlineApiTheStoreIsQueryableBetweenFrames) {
  TempDir dir;
  Store store = Store::open(test::store_address(dir, "g.fsg"), OpenOptions{OpenOptions::Mode::Create});
  const auto K = test::box_camera(160, 120);
  SequenceInfo info;
  info.intrinsics = K;
  IngestOptions o;
  o.scene_name = "live";
  o.sequence_path = "robot";
  o.batch_frames = 1;
  IngestSession session(store, info, o);
  for (const Frame& f : test::box_frames(test::small_kitchen(), K, 5)) {
    session.feed(f);
    // Another connection sees every committed frame.
    Store reader = Store::open(test::store_address(dir, "g.fsg"), OpenOptions{OpenOptions::Mode::ReadOnly});
    EXPECT_EQ(reader.nodes(session.scene_id()).size(), session.mapper().node_count());
    EXPECT_EQ(reader.ingest_state(session.scene_id())->last_committed_frame, f.index);
    EXPECT_EQ(reader.scene_observations(session.scene_id()).size(), 7u * static_cast<std::size_t>(f.index + 1));
  }
  // Before stage 4 the handles hang from the cabinet.
  const auto nodes = store.nodes(session.scene_id());
  for (const Node& n : nodes) {
    if (n.label == "handle") {
      EXPECT_EQ(store.get_node(store.parent_edges(n.id).at(0).parent_id).label, "cabinet");
    }
  }
  session.finish();
  for (const Node& n : nodes) {
    if (n.label == "handle") {
      EXPECT_EQ(store.get_node(store.parent_edges(n.id).at(0).parent_id).label, "drawer");
    }
  }
  EXPECT_TRUE(store.ingest_state(session.scene_id())->engine_state.empty());
}

// The top drawer's mask cut to its left or right 30% in frames 3-5 of every
// 8 (sides alternating): each time a slice node starts (its centroid is 25
// cm from the drawer's), and reconciliation (every 5 frames, and at the end)
// merges it into the drawer, so merges happen all through the ingest.
void cut_the_top_drawer(Frame& f) {
  if (f.index % 8 < 3 || f.index % 8 > 5) return;
  const bool left = (f.index / 8) % 2 == 0;
  for (Detection& d : f.detections)
    if (d.id == "d1") test::crop_columns(d, left ? 0.0 : 0.7, left ? 0.3 : 1.0);
}

TEST(Ingest, ResumeAfterAnInterruptedSessionGivesTheSameGraph) {
  TempDir dir;
  const auto K = test::box_camera(160, 120);
  // Slices of the top drawer in frames 3-5 and 11: the run stops after frame
  // 6 with a merge committed and the next slice not merged yet.
  test::write_box_sequence(dir.path("seq"), "kitchen", test::small_kitchen(), K, 12, cut_the_top_drawer);
  IngestRunOptions o;
  o.sequence = dir.path("seq");
  o.batch_frames = 3;
  Store full = Store::open(test::store_address(dir, "full.fsg"), OpenOptions{OpenOptions::Mode::Create});
  run_ingest(full, o);
  // An interrupted run: 7 frames fed, 6 committed (two batches), never finished.
  Store cut = Store::open(test::store_address(dir, "cut.fsg"), OpenOptions{OpenOptions::Mode::Create});
  {
    IngestRunOptions first = o;
    first.max_frames = 7;
    ReadOptions ro;
    auto reader = SequenceReader::open(o.sequence, ro);
    IngestOptions io;
    io.scene_name = "kitchen";
    io.sequence_path = o.sequence;
    io.similarity = default_label_similarity();
    io.batch_frames = 3;
    IngestSession s(cut, reader->info(), io);
    for (std::size_t i = 0; i < 7; ++i) s.feed(reader->read_frame(i));
  }
  EXPECT_EQ(cut.ingest_state(1)->last_committed_frame, 5);
  IngestRunOptions again = o;
  again.resume = true;
  const IngestSummary s = run_ingest(cut, again);
  EXPECT_EQ(s.frames_processed, 6u);  // frames 6..11
  // Merges after frames 4 (committed before the stop), 9 and 11 (the end).
  const auto merges = full.merges(1);
  ASSERT_EQ(merges.size(), 3u);
  EXPECT_EQ(merges[0].frame, 4);
  EXPECT_EQ(merges[2].frame, 11);
  expect_same(flatten(full, 1), flatten(cut, 1));
}

// Reading frames ahead on other threads (the default: two) stores the same
// graph, bit for bit, as reading each frame on the ingest thread, whatever the
// depth and the number of reading threads; so does a resumed run, which reads
// only the frames after the last committed one.
TEST(Ingest, PrefetchedFramesGiveTheSameGraphAsReadingOnTheIngestThread) {
  TempDir dir;
  test::write_box_sequence(dir.path("seq"), "kitchen", test::small_kitchen(), test::box_camera(160, 120), 16,
                           cut_the_top_drawer);
  IngestRunOptions o;
  o.sequence = dir.path("seq");
  o.batch_frames = 3;
  o.prefetch_frames = 0;
  Store serial = Store::open(test::store_address(dir, "serial.fsg"), OpenOptions{OpenOptions::Mode::Create});
  const IngestSummary a = run_ingest(serial, o);
  for (const auto& [depth, threads] : {std::pair<std::size_t, std::size_t>{1, 1}, {3, 1}, {1, 2}, {4, 2}, {2, 3}}) {
    IngestRunOptions p = o;
    p.prefetch_frames = depth;
    p.prefetch_threads = threads;
    const std::string name = "prefetch" + std::to_string(depth) + "x" + std::to_string(threads) + ".fsg";
    Store ahead = Store::open(dir.path(name), OpenOptions{OpenOptions::Mode::Create});
    const IngestSummary b = run_ingest(ahead, p);
    EXPECT_EQ(b.frames_processed, 16u);
    EXPECT_EQ(b.nodes, a.nodes);
    EXPECT_EQ(b.edges, a.edges);
    expect_same(flatten(serial, 1), flatten(ahead, 1));
  }
  // An interrupted run (7 frames fed, 6 committed), resumed with prefetch:
  // only frames 6..15 are read, and the graph is the serial run's.
  Store cut = Store::open(test::store_address(dir, "cut.fsg"), OpenOptions{OpenOptions::Mode::Create});
  {
    auto reader = SequenceReader::open(o.sequence);
    IngestOptions io;
    io.scene_name = "kitchen";
    io.sequence_path = o.sequence;
    io.similarity = default_label_similarity();
    io.batch_frames = 3;
    IngestSession session(cut, reader->info(), io);
    for (std::size_t i = 0; i < 7; ++i) session.feed(reader->read_frame(i));
  }
  IngestRunOptions again = o;
  again.resume = true;
  again.prefetch_frames = 2;
  EXPECT_EQ(run_ingest(cut, again).frames_processed, 10u);
  Store& full = serial;
  expect_same(flatten(full, 1), flatten(cut, 1));
}

// A SIGKILLed ingest process with a merge made and not yet committed: the
// batches before it are intact, the merge is not stored, and `--resume`
// gives the lone run's graph. The writer stops at a frame it reports itself
// (tests/ingest/stopped_ingest.h): killing after polling the database for a
// committed frame raced the ingest, which could run on to its end first.
TEST(Ingest, SigkillMidIngestWithMergesInFlightThenResumeGivesTheSameGraph) {
  TempDir dir;
  const auto K = test::box_camera(320, 240);
  const int frames = 48;
  const std::size_t batch = 2;
  test::write_box_sequence(dir.path("seq"), "kitchen", test::small_kitchen(), K, frames, cut_the_top_drawer);
  const auto ok = test::run_fsg("ingest " + test::quoted(test::store_address(dir, "full.fsg")) + " " + dir.path("seq") + " --quiet --batch 2");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  std::vector<NodeMerge> all_merges;
  {
    Store full = Store::open(test::store_address(dir, "full.fsg"), OpenOptions{OpenOptions::Mode::ReadOnly});
    all_merges = full.merges(1);
    ASSERT_GE(all_merges.size(), 4u);  // slices of several episodes
    EXPECT_LT(all_merges.front().frame, 10);
    EXPECT_GT(all_merges.back().frame, 30);
    for (const NodeMerge& m : all_merges) EXPECT_EQ(full.get_node(m.old_id).status, NodeStatus::Retired);
  }
  // Stop right after a frame that merged and opened a batch (its merge made
  // in memory, not committed), after the first merge's batch was committed.
  FrameIndex stop = kNoFrame;
  for (const NodeMerge& m : all_merges)
    if (m.frame > all_merges.front().frame + 1 && m.frame % FrameIndex(batch) == 0 && m.frame < frames - 2) {
      stop = m.frame;
      break;
    }
  ASSERT_NE(stop, kNoFrame) << "no merge opens a batch in this sequence";
  std::vector<NodeMerge> committed;
  for (const NodeMerge& m : all_merges)
    if (m.frame < stop) committed.push_back(m);

  const std::string db = test::store_address(dir, "killed.fsg"), seq = dir.path("seq");
  const pid_t pid = test::start_ingest_stopped_after(db, seq, batch, stop);
  ASSERT_GT(pid, 0);
  kill(pid, SIGKILL);
  const int status = test::wait_for_child(pid, 60, "the stopped ingest");
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
  {
    Store s = Store::open(db, OpenOptions{OpenOptions::Mode::ReadOnly});
    const auto st = s.ingest_state(1);
    ASSERT_TRUE(st);
    EXPECT_EQ(st->last_committed_frame, stop - 1);  // every batch before the stop, none after
    EXPECT_FALSE(st->engine_state.empty());
    EXPECT_EQ(s.check_integrity(), "ok");
    EXPECT_EQ(s.merges(1), committed) << "killed after frame " << stop;  // the stop's merge was in flight: lost
  }
  const auto r = test::run_fsg("ingest " + test::quoted(db) + " " + seq + " --quiet --batch 2 --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(resumed)"), std::string::npos);
  EXPECT_NE(r.out.find(std::to_string(frames - stop) + " frames (resumed)"), std::string::npos) << r.out;
  Store a = Store::open(test::store_address(dir, "full.fsg"), OpenOptions{OpenOptions::Mode::ReadOnly});
  Store b = Store::open(db, OpenOptions{OpenOptions::Mode::ReadOnly});
  expect_same(flatten(a, 1), flatten(b, 1));
}

NodeId merges_first_survivor(const std::string& db, NodeId old_id) {
  Store s = Store::open(db, OpenOptions{OpenOptions::Mode::ReadOnly});
  return s.merged_into(old_id)->survivor_id;
}

TEST(Ingest, ShowSaysWhereAMergedNodeWent) {
  // The slices of the cut drawer are merged into it; `fsg show` of a slice's
  // id names the drawer and the frame, and the drawer holds the slice's sightings.
  TempDir dir;
  const auto K = test::box_camera(160, 120);
  test::write_box_sequence(dir.path("seq"), "kitchen", test::small_kitchen(), K, 12, cut_the_top_drawer);
  ASSERT_EQ(test::run_fsg("ingest " + test::quoted(test::store_address(dir, "g.fsg")) + " " + dir.path("seq") + " --quiet").exit_code, 0);
  NodeId old_id = kNoNode, survivor = kNoNode;
  FrameIndex frame = kNoFrame;
  {
    Store s = Store::open(test::store_address(dir, "g.fsg"), OpenOptions{OpenOptions::Mode::ReadOnly});
    const auto merges = s.merges(1);
    ASSERT_FALSE(merges.empty());
    old_id = merges.front().old_id;
    survivor = s.merge_chain(old_id).back().survivor_id;
    frame = merges.front().frame;
    EXPECT_EQ(s.get_node(survivor).label, "drawer");
    EXPECT_TRUE(s.observations(old_id).empty());
    EXPECT_EQ(s.observations(survivor).size(), 12u);  // every frame, the slices' included
  }
  const auto r = test::run_fsg("show " + test::quoted(test::store_address(dir, "g.fsg")) + " " + std::to_string(old_id));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("status    retired"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("merged    into #" + std::to_string(merges_first_survivor(test::store_address(dir, "g.fsg"), old_id)) +
                       " drawer (carrier) after frame " + std::to_string(frame)),
            std::string::npos)
      << r.out;
  const auto j = nlohmann::json::parse(test::fsg_out("show " + test::quoted(test::store_address(dir, "g.fsg")) + " " + std::to_string(old_id) + " --json"));
  EXPECT_EQ(j["status"], "retired");
  EXPECT_EQ(j["merged_into"]["frame"], frame);
  EXPECT_EQ(j["merged_into"]["now"], survivor);
  // The survivor itself went nowhere.
  const auto k = nlohmann::json::parse(test::fsg_out("show " + test::quoted(test::store_address(dir, "g.fsg")) + " " + std::to_string(survivor) + " --json"));
  EXPECT_TRUE(k["merged_into"].is_null());
  // Seen in every frame: raw P(exists) above 0.99, stored through the calibration map.
  EXPECT_GE(k["existence"].get<double>(), default_calibration().existence.apply(0.99));
  EXPECT_EQ(k["tentative"], false);
}

TEST(Ingest, ResumeRefusesAnotherSequenceOrConfig) {
  TempDir dir;
  const auto K = test::box_camera(160, 120);
  test::write_box_sequence(dir.path("seq"), "kitchen", test::small_kitchen(), K, 4);
  Store store = Store::open(test::store_address(dir, "g.fsg"), OpenOptions{OpenOptions::Mode::Create});
  {
    auto reader = SequenceReader::open(dir.path("seq"));
    IngestOptions io;
    io.scene_name = "kitchen";
    io.sequence_path = dir.path("seq");
    IngestSession s(store, reader->info(), io);
    s.feed(reader->read_frame(0));
    s.commit();
  }
  IngestRunOptions o;
  o.sequence = dir.path("seq");
  o.resume = true;
  o.ablation = Ablation::NoGoCount;
  try {
    run_ingest(store, o);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("was started with another configuration"), std::string::npos) << e.what();
  }
  o.ablation.reset();
  o.scene = "other";
  try {
    run_ingest(store, o);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cannot resume scene 'other': it does not exist");
  }
}

}  // namespace
}  // namespace fsg
