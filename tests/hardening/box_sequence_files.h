// A fixture for tests that edit a small box-scene sequence on disk and feed it
// to `fsg validate` / `fsg ingest` (the hardening suites share it).
#pragma once

#include "io/json_reader.h"
#include "tests/ingest/box_sequence.h"
#include "tests/sequence/sequence_fixture.h"
#include "tests/test_support.h"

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
  TempDir tmp_;
};

}  // namespace fsg::test
