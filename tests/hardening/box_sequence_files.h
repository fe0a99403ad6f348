// A fixture for tests that edit a small box-scene sequence on disk and feed it
// to `fsg validate` / `fsg ingest` (the hardening suites share it).
#pragma once

#include "io/json_reader.h"
#include "tests/ingest/box_sequence.h"
#include "tests/sequence/sequence_fixture.h"
#include "tests/test_support.h"

#include <filesystem>
#include <functional>
#include <string>

namespace fsg::test {

class BoxSequenceFiles : public ::testing::Test {
 protected:
  void SetUp() override { write_box_sequence(seq(), "kitchen", small_kitchen(), box_camera(160, 120), 6); }
  std::string seq() const { return tmp_.path("seq"); }
  std::string db() const { return tmp_.path("g.fsg"); }
  std::string manifest() const { return seq() + "/manifest.json"; }
  nlohmann::json frames() const { return read_json(manifest())["frames"]; }
  std::string frame_id(int i) const { return frames()[static_cast<std::size_t>(i)]["id"]; }
  void edit_manifest(const std::function<void(nlohmann::json&)>& f) const {
    nlohmann::json m = read_json(manifest());
    f(m);
    write_json(manifest(), m);
  }
  CommandResult ingest(const std::string& extra = "") const {
    return run_fsg("ingest " + quoted(db()) + " " + quoted(seq()) + " --quiet" + extra);
  }
  // A problem of the manifest as a whole: validate reports it, ingest fails
  // on it, and nothing is created.
  void both_refuse_the_sequence(const std::string& problem) const {
    const auto v = run_fsg("validate " + quoted(seq()));
    EXPECT_EQ(v.exit_code, 1);
    EXPECT_EQ(v.out, problem + "\n");
    EXPECT_EQ(v.err, "");
    const auto i = ingest();
    EXPECT_EQ(i.exit_code, 1);
    EXPECT_EQ(i.err, "fsg ingest: " + problem + "\n");
    EXPECT_FALSE(std::filesystem::exists(db()));
  }
  // A problem of one frame: validate lists it, ingest fails on it.
  void both_refuse_the_frame(const std::string& problem) const {
    const auto v = run_fsg("validate " + quoted(seq()));
    EXPECT_EQ(v.exit_code, 1);
    EXPECT_EQ(v.out, problem + "\n1 problem(s) in 6 frames\n");
    const auto i = ingest();
    EXPECT_EQ(i.exit_code, 1);
    EXPECT_EQ(i.err, "fsg ingest: " + problem + "\n");
    EXPECT_FALSE(std::filesystem::exists(db()));
  }
  TempDir tmp_;
};

}  // namespace fsg::test
