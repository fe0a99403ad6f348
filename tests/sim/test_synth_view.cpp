// `fsg synth view`: frames from a chosen pose appended to a synthetic
// sequence are the frames synth would have written there, and the extended
// sequence ingests (the closed loop of `fsg look`, docs/planning.md).
#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

namespace fsg::test {
namespace {

namespace fs = std::filesystem;

nlohmann::json manifest(const std::string& seq) { return nlohmann::json::parse(read_text(seq + "/manifest.json")); }

// The camera position and a point 1 m ahead of it, from a manifest frame's pose.
std::string view_args(const nlohmann::json& frame) {
  const auto& m = frame["camera_to_world"];
  char b[256];
  std::snprintf(b, sizeof b, "--from %.17g,%.17g,%.17g --at %.17g,%.17g,%.17g", m[0][3].get<double>(),
                m[1][3].get<double>(), m[2][3].get<double>(), m[0][3].get<double>() + m[0][2].get<double>(),
                m[1][3].get<double>() + m[1][2].get<double>(), m[2][3].get<double>() + m[2][2].get<double>());
  return b;
}

TEST(SynthView, AnAppendedFrameIsTheFrameSynthWouldHaveWritten) {
  TempDir tmp;
  const std::string a = tmp.path("a"), b = tmp.path("b");
  ASSERT_EQ(run_fsg("synth " + quoted(a) + " --scene kitchen --seed 4 --frames 4 --width 96 --height 72").exit_code, 0);
  // b: a without its last frame.
  fs::copy(a, b, fs::copy_options::recursive);
  nlohmann::json m = manifest(b);
  const nlohmann::json last = m["frames"].back();
  m["frames"].erase(m["frames"].size() - 1);
  write_text(b + "/manifest.json", m.dump(1) + "\n");
  for (const char* f : {"rgb/000003.png", "depth/000003.png", "detections/000003.json"}) fs::remove(b + "/" + f);

  const auto r = run_fsg("synth view " + quoted(b) + " " + view_args(last));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("rendered 1 frame(s) into ", 0), 0u) << r.out;
  EXPECT_EQ(manifest(b)["frames"].size(), 4u);
  EXPECT_EQ(manifest(b)["frames"].back()["id"], "000003");
  for (const char* f : {"rgb/000003.png", "depth/000003.png", "detections/000003.json"})
    EXPECT_TRUE(test::same_text(read_text(b + "/" + f), read_text(a + "/" + f))) << f;
  EXPECT_EQ(run_fsg("validate " + quoted(b)).exit_code, 0);
}

TEST(SynthView, TheExtendedSequenceIngestsWithItsNewFrames) {
  TempDir tmp;
  const std::string seq = tmp.path("s"), db = tmp.path("k.fsg");
  ASSERT_EQ(run_fsg("synth " + quoted(seq) + " --scene kitchen --seed 7 --frames 6 --width 96 --height 72").exit_code, 0);
  ASSERT_EQ(run_fsg("ingest " + quoted(db) + " " + quoted(seq) + " --quiet").exit_code, 0);
  const nlohmann::json first = manifest(seq)["frames"][0];
  const auto r = run_fsg("synth view " + quoted(seq) + " " + view_args(first) + " --frames 3 --sweep 30");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(manifest(seq)["frames"].size(), 9u);
  // A finished ingest is not resumed (its engine state is dropped at the end): the
  // extended sequence goes in as a scene of its own.
  const auto resumed = run_fsg("ingest " + quoted(db) + " " + quoted(seq) + " --resume --quiet");
  EXPECT_EQ(resumed.exit_code, 1);
  EXPECT_NE(resumed.err.find("its ingest already finished"), std::string::npos) << resumed.err;
  const auto again = run_fsg("ingest " + quoted(db) + " " + quoted(seq) + " --scene looked --quiet");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find(", 9 frames in "), std::string::npos) << again.out;
}

TEST(SynthView, RefusesWhatItCannotRender) {
  TempDir tmp;
  const std::string seq = tmp.path("s");
  ASSERT_EQ(run_fsg("synth " + quoted(seq) + " --scene tabletop --frames 2 --width 64 --height 48").exit_code, 0);
  auto r = run_fsg("synth view " + quoted(seq) + " --at 0,0,0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "fsg synth view: --from X,Y,Z is required\n");
  r = run_fsg("synth view " + quoted(seq) + " --from 1,2 --at 0,0,0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "fsg synth view: --from wants X,Y,Z in metres, got '1,2'\n");
  r = run_fsg("synth view " + quoted(seq) + " --from 1,2,3 --at 1,2,3");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("needs a position apart from its look-at point"), std::string::npos) << r.err;
  fs::create_directories(tmp.path("empty"));
  r = run_fsg("synth view " + quoted(tmp.path("empty")) + " --from 1,2,3 --at 0,0,0");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("is " + tmp.path("empty") + " a folder `fsg synth` wrote?"), std::string::npos) << r.err;
  EXPECT_EQ(manifest(seq)["frames"].size(), 2u);  // nothing appended by the refusals
}

}  // namespace
}  // namespace fsg::test
