// The contract's "Bad input" section: each bad thing gives a message naming
// the file, the frame and the field; skipping bad frames; `fsg validate`.
#include "ingest/sequence/image_io.h"
#include "ingest/sequence/sequence_reader.h"
#include "tests/sequence/sequence_fixture.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace fsg::test {
namespace {

using nlohmann::json;

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override { write_tiny_sequence(seq()); }
  std::string seq() const { return tmp_.path("seq"); }
  std::string file(const std::string& rel) const { return seq() + "/" + rel; }

  // The single problem `validate()` reports (the other frames stay fine).
  std::string only_problem() const {
    const auto reader = SequenceReader::open(seq());
    const auto problems = reader->validate();
    if (problems.size() != 1) return "expected 1 problem, got " + std::to_string(problems.size());
    return problems.front();
  }
  void edit_manifest(const std::function<void(json&)>& f) {
    json m = read_json(file("manifest.json"));
    f(m);
    write_json(file("manifest.json"), m);
  }
  void edit_detections(const std::function<void(json&)>& f) {
    json d = read_json(file("detections/f1.json"));
    f(d);
    write_json(file("detections/f1.json"), d);
  }
  std::string manifest_problem(const std::string& rest) const { return file("manifest.json") + ": frame f1: " + rest; }
  std::string detection_problem(const std::string& rest) const {
    return file("detections/f1.json") + ": frame f1: " + rest;
  }

  TempDir tmp_;
};

TEST_F(BadInput, MissingDepthImage) {
  std::filesystem::remove(file("depth/f1.png"));
  EXPECT_EQ(only_problem(), manifest_problem("depth: \"depth/f1.png\" is missing"));
}

TEST_F(BadInput, UnreadableRgbImage) {
  write_text(file("rgb/f1.png"), "not a png");
  EXPECT_EQ(only_problem(), manifest_problem("rgb: \"rgb/f1.png\" cannot be read as an image"));
}

TEST_F(BadInput, DepthOfWrongType) {
  write_u8_png(file("depth/f1.png"), Image<std::uint8_t>(kW, kH, 9));
  EXPECT_EQ(only_problem(),
            manifest_problem("depth: \"depth/f1.png\" is 8-bit with 1 channel(s), expected 16-bit with 1 channel"));
}

TEST_F(BadInput, DepthOfWrongSize) {
  write_u16_png(file("depth/f1.png"), Image<std::uint16_t>(kW, kH + 1, 1000));
  EXPECT_EQ(only_problem(), manifest_problem("depth: \"depth/f1.png\" is 8x7, expected 8x6"));
}

TEST_F(BadInput, NonRigidPose) {
  edit_manifest([](json& m) {
    for (int r = 0; r < 3; ++r) m["frames"][1]["camera_to_world"][r][r] = 2.0;
  });
  EXPECT_EQ(only_problem(), manifest_problem("frames[1].camera_to_world: is not rigid: rotation part is not "
                                             "orthonormal (max |R^T R - I| = 3)"));
}

TEST_F(BadInput, NonFinitePose) {
  edit_manifest([](json& m) { m["frames"][1]["camera_to_world"][0][3] = nullptr; });
  EXPECT_EQ(only_problem(), manifest_problem("frames[1].camera_to_world: has a non-finite entry"));
}

TEST_F(BadInput, PathsThatLeaveTheFolder) {
  edit_manifest([](json& m) { m["frames"][1]["rgb"] = "rgb/../../secret.png"; });
  EXPECT_EQ(only_problem(), manifest_problem("frames[1].rgb: path \"rgb/../../secret.png\" contains '..'"));
  edit_manifest([](json& m) {
    m["frames"][1]["rgb"] = "rgb/f1.png";
    m["frames"][1]["detections"] = "/etc/passwd";
  });
  EXPECT_EQ(only_problem(), manifest_problem("frames[1].detections: path \"/etc/passwd\" is absolute"));
}

TEST_F(BadInput, DuplicateFrameIds) {
  edit_manifest([](json& m) { m["frames"][1]["id"] = "f0"; });
  EXPECT_EQ(only_problem(), file("manifest.json") + ": frame f0: frames[1].id: duplicate frame id");
}

TEST_F(BadInput, BoxOutsideImage) {
  edit_detections([](json& d) { d["detections"][0]["box"][2] = 9; });
  EXPECT_EQ(only_problem(), detection_problem("detections[0].box: [1, 1, 9, 5] is outside the 8x6 image or empty"));
}

TEST_F(BadInput, MaskOfWrongImageSize) {
  edit_detections([](json& d) { d["detections"][0]["mask"]["size"] = {5, 8}; });
  EXPECT_EQ(only_problem(),
            detection_problem("detections[0].mask.size: [5, 8] does not match the image (height 6, width 8)"));
}

TEST_F(BadInput, MaskOutsideItsBox) {
  edit_detections([](json& d) { d["detections"][1]["box"][3] = 3.0; });  // knob pixel (4, 3) now outside
  EXPECT_EQ(only_problem(), detection_problem("detections[1].mask: 1 mask pixels lie outside the box"));
}

// Run lengths are read straight from the parsed array (detections_json.cpp);
// a run that is not a 32-bit unsigned integer still names its element.
TEST_F(BadInput, RunLengthsThatAreNot32BitUnsignedIntegers) {
  edit_detections([](json& d) { d["detections"][1]["mask"]["counts"][1] = -3; });
  EXPECT_EQ(only_problem(), detection_problem("detections[1].mask.counts[1]: -3 is outside [0, 4294967295]"));
  edit_detections([](json& d) { d["detections"][1]["mask"]["counts"][1] = 4294967296ULL; });
  EXPECT_EQ(only_problem(), detection_problem("detections[1].mask.counts[1]: 4294967296 is outside [0, 4294967295]"));
  edit_detections([](json& d) { d["detections"][1]["mask"]["counts"][1] = 2.5; });
  EXPECT_EQ(only_problem(), detection_problem("detections[1].mask.counts[1]: 2.5 is not an integer"));
  edit_detections([](json& d) { d["detections"][1]["mask"]["counts"][0] = "7"; });
  EXPECT_EQ(only_problem(), detection_problem("detections[1].mask.counts[0]: expected an integer"));
}

TEST_F(BadInput, ScoresOutsideTheUnitInterval) {
  edit_detections([](json& d) { d["detections"][1]["score"] = 1.5; });
  EXPECT_EQ(only_problem(), detection_problem("detections[1].score: 1.5 is outside (0, 1]"));
  edit_detections([](json& d) {
    d["detections"][1]["score"] = 1.0;  // 1 is a valid detection score
    d["edge_scores"][0]["score"] = 1.0;
  });
  EXPECT_EQ(only_problem(), detection_problem("edge_scores[0].score: 1 is outside (0, 1)"));
}

TEST_F(BadInput, DuplicateDetectionIds) {
  edit_detections([](json& d) { d["detections"][1]["id"] = "d0"; });
  EXPECT_EQ(only_problem(), detection_problem("detections[1].id: duplicate id \"d0\""));
}

TEST_F(BadInput, UnknownRole) {
  edit_detections([](json& d) { d["detections"][1]["role"] = "button"; });
  EXPECT_EQ(only_problem(),
            detection_problem("detections[1].role: unknown role \"button\" (expected object, carrier or unit)"));
}

TEST_F(BadInput, EdgeScoreNamingAnUnknownDetection) {
  edit_detections([](json& d) { d["edge_scores"][0]["child"] = "d7"; });
  EXPECT_EQ(only_problem(), detection_problem("edge_scores[0].child: \"d7\" is not a detection of this frame"));
}

TEST_F(BadInput, BrokenManifestFailsAtOpen) {
  edit_manifest([](json& m) { m["version"] = 2; });
  try {
    SequenceReader::open(seq());
    FAIL() << "expected SequenceError";
  } catch (const SequenceError& e) {
    EXPECT_EQ(std::string(e.what()), file("manifest.json") + ": version: 2 is not supported (this reader reads version 1)");
  }
  edit_manifest([](json& m) {
    m["version"] = 1;
    m["intrinsics"].erase("fy");
  });
  EXPECT_THROW(SequenceReader::open(seq()), SequenceError);
}

TEST_F(BadInput, SkippingBadFramesWarnsAndKeepsTheRest) {
  std::filesystem::remove(file("depth/f1.png"));
  std::vector<std::string> warnings;
  ReadOptions o;
  o.skip_bad_frames = true;
  o.warn = [&](const std::string& w) { warnings.push_back(w); };
  const auto reader = SequenceReader::open(seq(), o);
  std::vector<std::string> read;
  for (std::size_t i = 0; i < reader->info().frame_count; ++i)
    if (auto f = reader->read_frame_or_skip(i)) read.push_back(f->frame_id);
  EXPECT_EQ(read, (std::vector<std::string>{"f0", "f2"}));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "skipping frame f1: " + manifest_problem("depth: \"depth/f1.png\" is missing"));
  // Without the option the same frame throws.
  EXPECT_THROW(SequenceReader::open(seq())->read_frame_or_skip(1), SequenceError);
}

TEST_F(BadInput, ValidateCommandPrintsOkOrTheProblems) {
  auto ok = run_fsg("validate '" + seq() + "'");
  EXPECT_EQ(ok.exit_code, 0);
  EXPECT_EQ(ok.out, "OK: tiny (fsg-sequence v1, 3 frames, 8x6)\n");
  edit_detections([](json& d) { d["detections"][1]["role"] = "button"; });
  auto bad = run_fsg("validate '" + seq() + "'");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.out, detection_problem("detections[1].role: unknown role \"button\" (expected object, carrier or unit)") +
                         "\n1 problem(s) in 3 frames\n");
  auto missing = run_fsg("validate '" + tmp_.path("nowhere") + "'");
  EXPECT_EQ(missing.exit_code, 1);
  // Issue 20 item 22: no folder there is an error on stderr with the command's prefix.
  EXPECT_EQ(missing.out, "");
  EXPECT_EQ(missing.err, "fsg validate: '" + tmp_.path("nowhere") + "' does not exist\n");
  write_text(tmp_.path("a-file"), "x");
  auto file = run_fsg("validate '" + tmp_.path("a-file") + "'");
  EXPECT_EQ(file.exit_code, 1);
  EXPECT_EQ(file.err, "fsg validate: '" + tmp_.path("a-file") + "' is not a folder\n");
}

}  // namespace
}  // namespace fsg::test
