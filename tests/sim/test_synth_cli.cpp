// `fsg synth`: deterministic output that passes the sequence validator and imports.
#include "ingest/sequence/sequence_reader.h"
#include "storage/interchange/graph_json.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

namespace fsg::test {
namespace {

std::vector<std::string> files_of(const std::string& dir) {
  std::vector<std::string> v;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) v.push_back(std::filesystem::relative(e.path(), dir).string());
  std::sort(v.begin(), v.end());
  return v;
}

TEST(SynthCli, SameSeedGivesByteIdenticalOutput) {
  TempDir tmp;
  const std::string args = " --scene kitchen --seed 9 --frames 3 --width 96 --height 72";
  ASSERT_EQ(run_fsg("synth '" + tmp.path("a") + "'" + args).exit_code, 0);
  ASSERT_EQ(run_fsg("synth '" + tmp.path("b") + "'" + args + " --threads 2").exit_code, 0);
  ASSERT_EQ(run_fsg("synth '" + tmp.path("c") + "' --scene kitchen --seed 10 --frames 3 --width 96 --height 72").exit_code, 0);
  const auto files = files_of(tmp.path("a"));
  ASSERT_EQ(files, files_of(tmp.path("b")));
  EXPECT_EQ(files.size(), 3u * 3u + 3u);  // rgb, depth, detections per frame; manifest, gt, sim
  for (const std::string& f : files) EXPECT_TRUE(test::same_text(read_text(tmp.path("a/" + f)), read_text(tmp.path("b/" + f)))) << f;
  EXPECT_NE(read_text(tmp.path("a/rgb/000001.png")), read_text(tmp.path("c/rgb/000001.png")));
}

TEST(SynthCli, EverySceneKindPassesTheValidatorAndImports) {
  TempDir tmp;
  for (const char* kind : {"kitchen", "bedroom", "tabletop"}) {
    const std::string out = tmp.path(kind);
    const auto r = run_fsg(std::string("synth '") + out + "' --scene " + kind + " --seed 2 --frames 4 --width 120 --height 90");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto v = run_fsg("validate '" + out + "'");
    EXPECT_EQ(v.exit_code, 0) << v.out;
    EXPECT_EQ(v.out, std::string("OK: ") + kind + "-s2 (fsg-sequence v1, 4 frames, 120x90)\n");
    const auto reader = SequenceReader::open(out);
    EXPECT_EQ(reader->ground_truth_path(), out + "/gt.json");
    std::size_t detections = 0;
    for (std::size_t i = 0; i < 4; ++i) detections += reader->read_frame(i).detections.size();
    EXPECT_GT(detections, 8u) << kind;
    const auto graphs = read_graph_json_file(out + "/gt.json");
    ASSERT_EQ(graphs.size(), 1u);
    EXPECT_GT(graphs[0].nodes.size(), 20u);
    const auto imp = run_fsg("import '" + tmp.path("db.sqlite") + "' '" + out + "/gt.json'");
    EXPECT_EQ(imp.exit_code, 0) << imp.err;
  }
}

TEST(SynthCli, BadOptionsAreUsageErrors) {
  TempDir tmp;
  auto r = run_fsg("synth '" + tmp.path("x") + "' --scene garage");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "fsg synth: unknown --scene 'garage' (expected kitchen, bedroom or tabletop)\n");
  r = run_fsg("synth '" + tmp.path("x") + "' --set miss_rate=0.2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "fsg synth: unknown detector setting 'miss_rate' (see docs/simulator.md)\n");
  r = run_fsg("synth '" + tmp.path("x") + "' --frames 0");
  EXPECT_EQ(r.exit_code, 2);
  r = run_fsg("synth '" + tmp.path("x") + "' --profile v2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "fsg synth: --profile: unknown front-end profile 'v2' (expected realistic or v1)\n");
  r = run_fsg("synth '" + tmp.path("x") + "' --scene bedroom --from-graph g.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "fsg synth: --scene and --from-graph exclude each other\n");
}

// The profile is the realistic one unless asked, and sim.json says which.
TEST(SynthCli, TheDefaultProfileIsRealisticAndRecorded) {
  TempDir tmp;
  ASSERT_EQ(run_fsg("synth '" + tmp.path("r") + "' --scene tabletop --frames 1 --width 32 --height 24").exit_code, 0);
  ASSERT_EQ(run_fsg("synth '" + tmp.path("v") + "' --scene tabletop --frames 1 --width 32 --height 24 --profile v1").exit_code, 0);
  const auto r = nlohmann::json::parse(read_text(tmp.path("r/sim.json")));
  const auto v = nlohmann::json::parse(read_text(tmp.path("v/sim.json")));
  EXPECT_EQ(r["profile"], "realistic");
  EXPECT_EQ(r["detector"]["camera_distance"], 0.6);
  EXPECT_EQ(v["profile"], "v1");
  EXPECT_EQ(v["detector"]["camera_distance"], 0.0);
  EXPECT_NE(read_text(tmp.path("r/rgb/000000.png")), read_text(tmp.path("v/rgb/000000.png")));  // the camera is closer
}

}  // namespace
}  // namespace fsg::test

namespace fsg::test {
namespace {

TEST(SynthCli, ValidateReadsTheGroundTruth) {
  TempDir tmp;
  ASSERT_EQ(run_fsg("synth '" + tmp.path("s") + "' --scene tabletop --seed 1 --frames 1 --width 32 --height 24").exit_code, 0);
  write_text(tmp.path("s/gt.json"), "{\"format\": \"fsg-graph\"");
  const auto r = run_fsg("validate '" + tmp.path("s") + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out.rfind("ground truth: " + tmp.path("s/gt.json"), 0), 0u) << r.out;
  EXPECT_NE(r.out.find("1 problem(s) in 1 frames"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace fsg::test
