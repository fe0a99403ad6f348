// The ingest driver: CLI, online API, store contents, kill-and-resume.
#include "ingest/pipeline/ingest_run.h"
#include "ingest/pipeline/ingest_session.h"
#include "ingest/sequence/sequence_reader.h"
#include "tests/ingest/box_sequence.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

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
  return f;
}

void expect_same(const Flat& a, const Flat& b) {
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.candidates, b.candidates);
  EXPECT_EQ(a.history, b.history);
  EXPECT_EQ(a.observations, b.observations);
  EXPECT_EQ(a.geometry, b.geometry);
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
  const auto r = test::run_fsg("ingest " + dir.path("g.fsg") + " " + dir.path("seq") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ingested scene 'kitchen': 7 nodes, 5 edges, 8 frames"), std::string::npos) << r.out;
  Store store = Store::open(dir.path("g.fsg"), OpenOptions{OpenOptions::Mode::ReadOnly});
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
  // The finished ingest cannot be resumed, and the scene name is taken.
  auto again = test::run_fsg("ingest " + dir.path("g.fsg") + " " + dir.path("seq") + " --quiet");
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("scene 'kitchen' already exists"), std::string::npos) << again.err;
  again = test::run_fsg("ingest " + dir.path("g.fsg") + " " + dir.path("seq") + " --quiet --resume");
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("the ingest of scene 'kitchen' already finished"), std::string::npos) << again.err;
}

TEST(Ingest, StrideAndAblationAreRecorded) {
  TempDir dir;
  test::write_box_sequence(dir.path("seq"), "kitchen", test::small_kitchen(), test::box_camera(160, 120), 8);
  const auto r = test::run_fsg("ingest " + dir.path("g.fsg") + " " + dir.path("seq") +
                               " --quiet --stride 3 --scene k3 --ablation no-go-count");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ingested scene 'k3': 7 nodes, 5 edges, 3 frames"), std::string::npos) << r.out;  // 0, 3, 6
  Store store = Store::open(dir.path("g.fsg"), OpenOptions{OpenOptions::Mode::ReadOnly});
  const Scene s = store.get_scene("k3");
  EXPECT_NE(s.config_json.find("\"ablation\": \"no-go-count\""), std::string::npos);
  std::set<FrameIndex> frames;
  for (const Observation& o : store.scene_observations(s.id)) frames.insert(o.frame);
  EXPECT_EQ(frames, (std::set<FrameIndex>{0, 3, 6}));
}

TEST(Ingest, CliRejectsBadOptions) {
  TempDir dir;
  auto r = test::run_fsg("ingest " + dir.path("g.fsg") + " " + dir.path("nowhere") + " --stride 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--stride must be at least 1"), std::string::npos);
  r = test::run_fsg("ingest " + dir.path("g.fsg") + " " + dir.path("nowhere") + " --ablation fancy");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown ablation 'fancy'"), std::string::npos);
  r = test::run_fsg("ingest " + dir.path("g.fsg") + " " + dir.path("nowhere"));
  EXPECT_EQ(r.exit_code, 1);
  test::write_text(dir.path("bad.json"), R"({"association": {"tau": 1}})");
  TempDir seq;
  test::write_box_sequence(seq.path("s"), "k", test::small_kitchen(), test::box_camera(160, 120), 2);
  r = test::run_fsg("ingest " + dir.path("g2.fsg") + " " + seq.path("s") + " --config " + dir.path("bad.json"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg ingest: " + dir.path("bad.json") + ": association.tau: unknown setting\n");
}

TEST(Ingest, OnlineApiTheStoreIsQueryableBetweenFrames) {
  TempDir dir;
  Store store = Store::open(dir.path("g.fsg"), OpenOptions{OpenOptions::Mode::Create});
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
    Store reader = Store::open(dir.path("g.fsg"), OpenOptions{OpenOptions::Mode::ReadOnly});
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

TEST(Ingest, ResumeAfterAnInterruptedSessionGivesTheSameGraph) {
  TempDir dir;
  const auto K = test::box_camera(160, 120);
  test::write_box_sequence(dir.path("seq"), "kitchen", test::small_kitchen(), K, 12);
  IngestRunOptions o;
  o.sequence = dir.path("seq");
  o.batch_frames = 3;
  Store full = Store::open(dir.path("full.fsg"), OpenOptions{OpenOptions::Mode::Create});
  run_ingest(full, o);
  // An interrupted run: 7 frames fed, 6 committed (two batches), never finished.
  Store cut = Store::open(dir.path("cut.fsg"), OpenOptions{OpenOptions::Mode::Create});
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
  expect_same(flatten(full, 1), flatten(cut, 1));
}

TEST(Ingest, SigkillMidIngestThenResumeGivesTheSameGraph) {
  TempDir dir;
  const auto K = test::box_camera(320, 240);
  const int frames = 48;
  test::write_box_sequence(dir.path("seq"), "kitchen", test::small_kitchen(), K, frames);
  const auto ok = test::run_fsg("ingest " + dir.path("full.fsg") + " " + dir.path("seq") + " --quiet --batch 2");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;

  const std::string db = dir.path("killed.fsg"), seq = dir.path("seq");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execl(FSG_BINARY, FSG_BINARY, "ingest", db.c_str(), seq.c_str(), "--quiet", "--batch", "2", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill as soon as a few batches are committed.
  FrameIndex seen = kNoFrame;
  for (int i = 0; i < 20000 && seen < 5; ++i) {
    std::this_thread::sleep_for(std::chrono::microseconds(500));
    try {
      Store s = Store::open(db, OpenOptions{OpenOptions::Mode::ReadOnly});
      if (const auto st = s.ingest_state(1)) seen = st->last_committed_frame;
    } catch (const StoreError&) {
      // not created yet, or busy: poll again
    }
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the ingest finished before it could be killed";
  {
    Store s = Store::open(db, OpenOptions{OpenOptions::Mode::ReadOnly});
    const auto st = s.ingest_state(1);
    ASSERT_TRUE(st);
    EXPECT_LT(st->last_committed_frame, frames - 1);
    EXPECT_FALSE(st->engine_state.empty());
    EXPECT_EQ(s.check_integrity(), "ok");
  }
  const auto r = test::run_fsg("ingest " + db + " " + seq + " --quiet --batch 2 --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(resumed)"), std::string::npos);
  Store a = Store::open(dir.path("full.fsg"), OpenOptions{OpenOptions::Mode::ReadOnly});
  Store b = Store::open(db, OpenOptions{OpenOptions::Mode::ReadOnly});
  expect_same(flatten(a, 1), flatten(b, 1));
}

TEST(Ingest, ResumeRefusesAnotherSequenceOrConfig) {
  TempDir dir;
  const auto K = test::box_camera(160, 120);
  test::write_box_sequence(dir.path("seq"), "kitchen", test::small_kitchen(), K, 4);
  Store store = Store::open(dir.path("g.fsg"), OpenOptions{OpenOptions::Mode::Create});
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
    EXPECT_STREQ(e.what(), "ingest --resume: scene 'other' does not exist");
  }
}

}  // namespace
}  // namespace fsg
