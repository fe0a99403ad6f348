// `fsg ingest` / `fsg validate` of the reference front end's runs
// (ingest/sequence/hhofg_frontend.h): a simulated sequence written both as an
// fsg-sequence and as a front-end run (schema 3 and the v1 / v2 files the
// reference still reads) ingests to the same graph through both paths.
#include "ingest/sequence/hhofg_frontend.h"
#include "ingest/sequence/sequence_reader.h"
#include "tests/hhofg/hhofg_fixture.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace fsg {
namespace {

namespace fs = std::filesystem;
using test::sq;

test::CommandResult fsg(const std::string& args) { return test::run_fsg_as("timeout 300 ", args); }

// The graph part of an exported scene: nodes, edges, candidates (the
// posteriors) and their history; not the scene's source or config.
nlohmann::json graph_of(const std::string& db) {
  const test::CommandResult r = fsg("export " + sq(db) + " --scene k --format json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& s = j.at("scenes").at(0);
  return {{"nodes", s.at("nodes")},
          {"edges", s.value("edges", nlohmann::json::array())},
          {"candidates", s.value("candidates", nlohmann::json::array())},
          {"candidate_history", s.value("candidate_history", nlohmann::json::array())}};
}

void ingest(const std::string& db, const std::string& args) {
  const test::CommandResult r = fsg("ingest " + sq(db) + " " + args + " --scene k --quiet");
  ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.err;
}

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void spit(const std::string& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

class FrontEndRun : public ::testing::TestWithParam<int> {};

TEST_P(FrontEndRun, IngestsToTheSameGraphAsTheFsgSequence) {
  const std::string& seq = test::hhofg_kitchen();
  test::TempDir dir;
  const std::string run = dir.path("run");
  test::make_hhofg("frontend " + sq(seq) + " " + sq(run) + " --schema " + std::to_string(GetParam()));
  ingest(dir.path("a.fsg"), sq(seq));
  ingest(dir.path("b.fsg"), sq(run));                         // the run names its sequence
  ingest(dir.path("c.fsg"), sq(seq) + " --detections " + sq(run));  // or the sequence names the run
  const nlohmann::json a = graph_of(dir.path("a.fsg"));
  ASSERT_GT(a["nodes"].size(), 20u);
  ASSERT_GT(a["edges"].size(), 10u);
  ASSERT_GT(a["candidates"].size(), 10u);
  EXPECT_EQ(graph_of(dir.path("b.fsg")), a);
  EXPECT_EQ(graph_of(dir.path("c.fsg")), a);
}

INSTANTIATE_TEST_SUITE_P(Schemas, FrontEndRun, ::testing::Values(3, 2, 1),
                         [](const auto& info) { return "v" + std::to_string(info.param); });

// The same over a 7-Scenes folder (the frames copied into that layout): the
// run's keys are the colour files' stems (frame-000003.color), as the
// reference's folder loader names them.
TEST(FrontEndRun, OverASevenScenesFolderIngestsLikeItsDetectionsFolder) {
  const std::string& seq = test::hhofg_kitchen();
  test::TempDir dir;
  const std::string z = dir.path("7scenes"), dets = dir.path("dets"), run = dir.path("run");
  test::make_hhofg("seven-scenes " + sq(seq) + " " + sq(z) + " " + sq(dets));
  test::make_hhofg("frontend " + sq(seq) + " " + sq(run) + " --key-prefix frame- --key-suffix .color --sequence-root " +
                   sq(z));
  const test::CommandResult v = fsg("validate " + sq(run));
  EXPECT_EQ(v.out, "OK: 7scenes (hhofg-frontend+7scenes v1, 12 frames, 160x120)\n") << v.err;
  ingest(dir.path("a.fsg"), sq(z) + " --detections " + sq(dets));
  ingest(dir.path("b.fsg"), sq(run));
  const nlohmann::json a = graph_of(dir.path("a.fsg"));
  ASSERT_GT(a["edges"].size(), 10u);
  EXPECT_EQ(graph_of(dir.path("b.fsg")), a);
}

TEST(FrontEndRunValidate, ReportsTheLayoutAndEachBadFrame) {
  const std::string& seq = test::hhofg_kitchen();
  test::TempDir dir;
  const std::string run = dir.path("run");
  test::make_hhofg("frontend " + sq(seq) + " " + sq(run));
  const test::CommandResult ok = fsg("validate " + sq(run));
  EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
  EXPECT_EQ(ok.out, "OK: kitchen-s3 (hhofg-frontend+fsg-sequence v1, 12 frames, 160x120)\n");

  // One bad field per frame: each is reported with its file, frame and field.
  const std::string f1 = run + "/frames/000001.json", f2 = run + "/frames/000002.json";
  const std::string f3 = run + "/frames/000003.json";
  auto j1 = nlohmann::json::parse(slurp(f1));
  j1["detections"][0]["role"] = "X";
  spit(f1, j1.dump());
  auto j2 = nlohmann::json::parse(slurp(f2));
  ASSERT_FALSE(j2["local_relations_final"].empty());
  j2["local_relations_final"][0]["child_det_id"] = 99;
  spit(f2, j2.dump());
  auto j3 = nlohmann::json::parse(slurp(f3));
  j3["local_relations_final"][0]["edge_type"] = "U-O";
  spit(f3, j3.dump());
  const std::string npz4 = run + "/frames/000004.npz";
  const std::string z = slurp(npz4);
  spit(npz4, z.substr(0, z.size() / 2));
  const test::CommandResult bad = fsg("validate " + sq(run));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.out.find(f1 + ": frame 000001: detections[0].role: unknown role \"X\" (expected O, C or U)"),
            std::string::npos)
      << bad.out;
  EXPECT_NE(bad.out.find(f2 + ": frame 000002: local_relations_final[0].child_det_id: 99 is not a detection of "
                              "this frame"),
            std::string::npos)
      << bad.out;
  EXPECT_NE(bad.out.find(f3 + ": frame 000003: local_relations_final[0].edge_type: unknown edge_type \"U-O\" "
                              "(expected O-C, C-U or O-U)"),
            std::string::npos)
      << bad.out;
  EXPECT_NE(bad.out.find(npz4 + ": zip: not a readable zip archive"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("4 problem(s) in 12 frames"), std::string::npos) << bad.out;
}

TEST(FrontEndRunValidate, RefusesRunsThatDoNotMatchTheirSequence) {
  const std::string& seq = test::hhofg_kitchen();
  test::TempDir dir;
  const std::string run = dir.path("run");
  test::make_hhofg("frontend " + sq(seq) + " " + sq(run));
  // A frame the sequence does not have.
  fs::copy_file(run + "/frames/000001.json", run + "/frames/zz.json");
  fs::copy_file(run + "/frames/000001.npz", run + "/frames/zz.npz");
  auto j = nlohmann::json::parse(slurp(run + "/frames/zz.json"));
  j["frame_key"] = "999999";
  spit(run + "/frames/zz.json", j.dump());
  const test::CommandResult r = fsg("validate " + sq(run));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, run + "/frames/zz.json: frame_key: \"999999\" is not a frame of the sequence " + seq + "\n");
  // A run without run_config.json names no sequence.
  fs::remove(run + "/frames/zz.json");
  fs::remove(run + "/run_config.json");
  const test::CommandResult n = fsg("validate " + sq(run));
  EXPECT_EQ(n.exit_code, 1);
  EXPECT_NE(n.out.find(run + "/run_config.json: missing"), std::string::npos) << n.out;
  // ... but the sequence can name the run.
  const test::CommandResult d = fsg("validate " + sq(seq) + " --detections " + sq(run));
  EXPECT_EQ(d.exit_code, 0) << d.out;
}

// Inference-size masks alone (no raw arrays) are scaled back through the
// frame's image_transform: with downsample 2 raw pixel (x, y) takes the value
// of inference pixel (x / 2, y / 2), i.e. of raw pixel (x - x % 2, y - y % 2).
TEST(FrontEndRunFrame, InferenceMasksAreScaledBackThroughTheImageTransform) {
  const std::string& seq = test::hhofg_kitchen();
  test::TempDir dir;
  const std::string raw = dir.path("raw"), inf = dir.path("inf");
  test::make_hhofg("frontend " + sq(seq) + " " + sq(raw));
  test::make_hhofg("frontend " + sq(seq) + " " + sq(inf) + " --inference-only");
  int frames = 0, compared = 0;
  for (int f = 0; f < 12; ++f) {
    char key[8];
    std::snprintf(key, sizeof key, "%06d", f);
    const std::string rj = raw + "/frames/" + key + ".json", ij = inf + "/frames/" + key + ".json";
    const FrameDetections full = read_hhofg_frame(slurp(rj), rj, raw + "/frames/" + key + ".npz", 160, 120);
    FrameDetections scaled;
    try {
      scaled = read_hhofg_frame(slurp(ij), ij, inf + "/frames/" + key + ".npz", 160, 120);
    } catch (const SequenceError& e) {
      // A mask of only odd pixels vanishes at half resolution: refused, by name.
      EXPECT_NE(std::string(e.what()).find("no mask pixel lies inside the detection's box"), std::string::npos)
          << e.what();
      continue;
    }
    ++frames;
    ASSERT_EQ(scaled.detections.size(), full.detections.size());
    EXPECT_EQ(scaled.edge_scores.size(), full.edge_scores.size());
    for (std::size_t i = 0; i < full.detections.size(); ++i) {
      const Mask& m = scaled.detections[i].mask;
      const Mask& r = full.detections[i].mask;
      EXPECT_EQ(m.x0, r.x0);
      EXPECT_EQ(m.width, r.width);
      for (int y = m.y0; y < m.y0 + m.height; ++y)
        for (int x = m.x0; x < m.x0 + m.width; ++x, ++compared)
          ASSERT_EQ(m.contains(x, y), r.contains(x - x % 2, y - y % 2)) << key << " det " << i << " " << x << "," << y;
    }
  }
  EXPECT_GE(frames, 4);  // 5 of the 12 simulated frames keep every mask at half resolution
  EXPECT_GT(compared, 1000);
}

}  // namespace
}  // namespace fsg

namespace fsg {
namespace {

// The relation rules on one frame, edited: mask containment first, else box
// containment; 0 and 1 pulled into the open interval; no score: skipped; a
// pair listed twice keeps the larger score. And the JSON and NPZ must agree.
TEST(FrontEndRunFrame, RelationScoresFollowTheDocumentedRules) {
  const std::string& seq = test::hhofg_kitchen();
  test::TempDir dir;
  const std::string run = dir.path("run");
  test::make_hhofg("frontend " + sq(seq) + " " + sq(run));
  // A frame with at least three relations.
  std::string json, npz;
  nlohmann::json j;
  for (int f = 0; f < 12 && json.empty(); ++f) {
    char key[8];
    std::snprintf(key, sizeof key, "%06d", f);
    const std::string p = run + "/frames/" + key + ".json";
    j = nlohmann::json::parse(slurp(p));
    if (j["local_relations_final"].size() >= 3) {
      json = p;
      npz = run + "/frames/" + key + ".npz";
    }
  }
  ASSERT_FALSE(json.empty());
  auto& r = j["local_relations_final"];
  r[0]["mask_contain"] = nullptr;
  r[0]["contain"] = 1.0;  // box containment only, at the edge of [0, 1]
  r[1]["mask_contain"] = nullptr;
  r[1]["contain"] = nullptr;  // no score at all
  r[2]["mask_contain"] = 0.0;
  nlohmann::json twice = r[0];
  twice["contain"] = 0.4;  // the same pair again, lower
  r.push_back(twice);
  const FrameDetections d = read_hhofg_frame(j.dump(), json, npz, 160, 120);
  const auto id = [](const nlohmann::json& e, const char* k) { return std::to_string(e[k].get<int>()); };
  ASSERT_EQ(d.edge_scores.size(), r.size() - 2);  // r[1] skipped, the repeat merged
  EXPECT_EQ(d.edge_scores[0].parent_id, id(r[0], "parent_det_id"));
  EXPECT_EQ(d.edge_scores[0].child_id, id(r[0], "child_det_id"));
  EXPECT_EQ(d.edge_scores[0].score, 0.99);
  EXPECT_EQ(d.edge_scores[1].child_id, id(r[2], "child_det_id"));
  EXPECT_EQ(d.edge_scores[1].score, 0.01);
  for (std::size_t k = 3; k + 1 < r.size(); ++k) EXPECT_EQ(d.edge_scores[k - 1].score, r[k]["mask_contain"].get<double>());

  // A role that does not fit the edge type, a box and a score that disagree with the NPZ.
  auto bad = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json b = nlohmann::json::parse(slurp(json));
    edit(b);
    try {
      (void)read_hhofg_frame(b.dump(), json, npz, 160, 120);
    } catch (const SequenceError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string flip = bad([](nlohmann::json& b) {
    auto& e = b["local_relations_final"][0];
    const std::string t = e["edge_type"];
    e["edge_type"] = t == "O-C" ? "O-U" : t == "O-U" ? "O-C" : "O-U";
  });
  EXPECT_NE(flip.find(json + ": frame "), std::string::npos) << flip;
  EXPECT_NE(flip.find("local_relations_final[0]."), std::string::npos) << flip;
  EXPECT_NE(flip.find(", but edge_type "), std::string::npos) << flip;
  const std::string moved = bad([](nlohmann::json& b) { b["detections"][0]["box_xyxy"][2] = 2.0 + b["detections"][0]["box_xyxy"][0].get<double>(); });
  EXPECT_NE(moved.find(npz + ": boxes_raw: row 0: box differs from detections[0].box_xyxy"), std::string::npos) << moved;
  const std::string score = bad([](nlohmann::json& b) { b["detections"][0]["score"] = 0.123; });
  EXPECT_NE(score.find(npz + ": scores: element 0: "), std::string::npos) << score;
  const std::string size = bad([](nlohmann::json& b) { b["image_width"] = 320; });
  EXPECT_NE(size.find("image_width: the result is for a 320x120 image, the RGB-D frame is 160x120"), std::string::npos)
      << size;
  const std::string space = bad([](nlohmann::json& b) { b["coordinate_space"] = "inference"; });
  EXPECT_NE(space.find("coordinate_space: \"inference\" (expected \"raw\""), std::string::npos) << space;
  const std::string version = bad([](nlohmann::json& b) { b["schema_version"] = 4; });
  EXPECT_NE(version.find(json + ": schema_version: 4 is not supported (expected 1, 2 or 3)"), std::string::npos)
      << version;
}

}  // namespace
}  // namespace fsg

namespace fsg {
namespace {

// Mask pixels outside the detection's box window are dropped; a mask with
// none inside is refused, naming the archive and the mask.
TEST(FrontEndRunFrame, MaskPixelsOutsideTheBoxAreDroppedAndEmptyMasksRefused) {
  const std::string& seq = test::hhofg_kitchen();
  test::TempDir dir;
  const std::string run = dir.path("run");
  test::make_hhofg("frontend " + sq(seq) + " " + sq(run));
  const std::string json = run + "/frames/000002.json", npz = run + "/frames/000002.npz";
  const FrameDetections before = read_hhofg_frame(slurp(json), json, npz, 160, 120);
  ASSERT_FALSE(before.detections.empty());
  // Paint every pixel outside detection 0's box window into its mask (both raw arrays).
  const auto edit = [&](const std::string& py) {
    const test::CommandResult r = test::run_shell(
        "timeout 60 /usr/bin/python3 -c " +
        sq("import numpy as np, sys\n"
           "d = dict(np.load(sys.argv[1]))\n"
           "x0, y0, x1, y1 = [float(v) for v in d['boxes_raw'][0]]\n"
           "win = np.zeros(d['masks_raw'][0].shape, bool)\n"
           "win[int(np.floor(y0)):int(np.ceil(y1)), int(np.floor(x0)):int(np.ceil(x1))] = True\n" +
           py + "\nnp.savez_compressed(sys.argv[1], **d)\n") +
        " " + sq(npz));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  };
  edit("for k in ('masks', 'masks_raw'): d[k][0] |= ~win");
  const FrameDetections outside = read_hhofg_frame(slurp(json), json, npz, 160, 120);
  EXPECT_EQ(outside.detections[0].mask, before.detections[0].mask);
  edit("for k in ('masks', 'masks_raw'): d[k][0] &= ~win");
  try {
    (void)read_hhofg_frame(slurp(json), json, npz, 160, 120);
    ADD_FAILURE() << "an empty mask was accepted";
  } catch (const SequenceError& e) {
    EXPECT_EQ(std::string(e.what()), npz + ": masks_raw: mask 0: no mask pixel lies inside the detection's box");
  }
}

}  // namespace
}  // namespace fsg
