// Issue 20 items 6, 10, 19, 20 and 22: the sequence readers refuse values
// outside sane ranges and `fsg validate` refuses exactly what ingest refuses;
// a scene's default name; a failed later batch says what is committed;
// control characters in quoted input are escaped; a folder is not "missing".
#include "io/json_reader.h"
#include "storage/store.h"
#include "tests/hardening/box_sequence_files.h"
#include "tests/ingest/box_sequence.h"
#include "tests/sequence/sequence_fixture.h"
#include "tests/test_support.h"

#include <filesystem>

namespace fsg::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const auto q = fsg::test::quoted;

class SequenceValues : public BoxSequenceFiles {
 protected:
  std::string field(int i, const char* key) const { return frames()[static_cast<std::size_t>(i)][key]; }
};

TEST_F(SequenceValues, ADepthScaleThatMakesEveryReadingInfinite) {
  edit_manifest([](json& m) { m["depth_scale"] = 1e-300; });
  both_refuse_the_sequence(manifest() + ": depth_scale: 1e-300 is outside [0.01, 1e+06] raw units per metre");
  edit_manifest([](json& m) { m["depth_scale"] = 1e7; });
  both_refuse_the_sequence(manifest() + ": depth_scale: 1e+07 is outside [0.01, 1e+06] raw units per metre");
}

TEST_F(SequenceValues, APrincipalPointOutsideTheImage) {
  edit_manifest([](json& m) { m["intrinsics"]["cx"] = 1e9; });
  both_refuse_the_sequence(manifest() +
                           ": intrinsics.cx: 1e+09 is outside [0, 160] pixels (the principal point must lie in the image)");
  edit_manifest([](json& m) {
    m["intrinsics"]["cx"] = 80;
    m["intrinsics"]["cy"] = -1;
  });
  both_refuse_the_sequence(manifest() +
                           ": intrinsics.cy: -1 is outside [0, 120] pixels (the principal point must lie in the image)");
  edit_manifest([](json& m) {
    m["intrinsics"]["cy"] = 60;
    m["intrinsics"]["fx"] = 0.5;
  });
  both_refuse_the_sequence(manifest() + ": intrinsics.fx: 0.5 is outside [1, 1e+07] pixels");
}

TEST_F(SequenceValues, ADetectionsFileWrittenForAnotherFrame) {
  const std::string file = seq() + "/" + field(2, "detections");
  json d = read_json(file);
  ASSERT_EQ(d["frame"], frame_id(2));  // what the writer puts there
  d["frame"] = frame_id(3);
  write_json(file, d);
  both_refuse_the_frame(file + ": frame " + frame_id(2) + ": frame: \"" + frame_id(3) +
                        "\" does not match the frame it is read for (\"" + frame_id(2) + "\")");
}

TEST_F(SequenceValues, TimestampsThatGoBack) {
  const double t2 = frames()[2]["timestamp"];
  edit_manifest([&](json& m) { m["frames"][3]["timestamp"] = t2 - 0.25; });
  both_refuse_the_frame(manifest() + ": frame " + frame_id(3) + ": frames[3].timestamp: " + fsg::io::format_number(t2 - 0.25) +
                        " s is before frame " + frame_id(2) + "'s " + fsg::io::format_number(t2) +
                        " s (frames are in temporal order)");
  // Equal timestamps are in order.
  edit_manifest([&](json& m) { m["frames"][3]["timestamp"] = t2; });
  EXPECT_EQ(run_fsg("validate " + q(seq())).exit_code, 0);
}

// Item 10: an empty name is refused by validate as by ingest; without a name
// the scene is the folder's own name however the folder is written.
TEST_F(SequenceValues, AnEmptyNameAndTheDefaultName) {
  edit_manifest([](json& m) { m["name"] = ""; });
  both_refuse_the_sequence(manifest() + ": name: is empty");
  edit_manifest([](json& m) { m.erase("name"); });
  for (const std::string& how : {std::string("."), std::string("./"), seq(), seq() + "/", seq() + "/."}) {
    const auto v = run_shell("cd " + q(seq()) + " && \"$FSG\" validate " + q(how));
    EXPECT_EQ(v.exit_code, 0) << how << ": " << v.err;
    EXPECT_EQ(v.out.rfind("OK: seq (", 0), 0u) << how << ": " << v.out;
  }
  const auto i = run_shell("cd " + q(seq()) + " && \"$FSG\" ingest " + q(db()) + " . --quiet");
  ASSERT_EQ(i.exit_code, 0) << i.err;
  EXPECT_EQ(i.out.rfind("ingested scene 'seq': ", 0), 0u) << i.out;
}

// Item 19: a batch after the first fails: its message says what stays committed.
TEST_F(SequenceValues, ALaterBatchFailureSaysWhatIsCommittedAndHowToGoOn) {
  const std::string depth = seq() + "/" + field(3, "depth");
  fs::rename(depth, depth + ".away");
  const auto r = ingest(" --batch 2");  // frames 0-1 commit, frame 2 is pending, frame 3 fails
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg ingest: " + manifest() + ": frame " + frame_id(3) + ": depth: \"" + field(3, "depth") +
                       "\" is missing (frames up to " + frame_id(1) +
                       " are committed; `fsg ingest --resume` continues)\n");
  fs::rename(depth + ".away", depth);
  const auto again = ingest(" --batch 2 --resume");
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("(resumed)"), std::string::npos) << again.out;
}

// Item 20: ESC and BEL in a manifest path reach the terminal escaped.
TEST_F(SequenceValues, ControlCharactersInQuotedInputAreEscaped) {
  edit_manifest([](json& m) { m["frames"][1]["rgb"] = "rgb/\x1b]0;owned\x07\x1b[31mred\x7f.png"; });
  const std::string shown = "rgb/\\x1b]0;owned\\x07\\x1b[31mred\\x7f.png";
  const std::string problem = manifest() + ": frame " + frame_id(1) + ": rgb: \"" + shown + "\" is missing";
  const auto v = run_fsg("validate " + q(seq()));
  EXPECT_EQ(v.out, problem + "\n1 problem(s) in 6 frames\n");
  const auto i = ingest();
  EXPECT_EQ(i.err, "fsg ingest: " + problem + "\n");
  const auto w = ingest(" --skip-bad-frames");
  EXPECT_EQ(w.exit_code, 0) << w.err;
  EXPECT_EQ(w.err, "warning: skipping frame " + frame_id(1) + ": " + problem + "\n");
  // Nothing unescaped anywhere: one helper formats every message.
  for (const std::string* text : {&v.out, &i.err, &w.err})
    for (char c : *text) EXPECT_TRUE(c == '\n' || (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f)) << *text;
  const auto unknown = run_fsg(q("\x1b[2Jwipe"));
  EXPECT_EQ(unknown.err.rfind("fsg: unknown command '\\x1b[2Jwipe'", 0), 0u) << unknown.err;
}

// Item 22: a path naming a folder says so (it is not missing).
TEST_F(SequenceValues, AFolderWhereAFileShouldBe) {
  edit_manifest([](json& m) { m["frames"][1]["rgb"] = "rgb"; });
  both_refuse_the_frame(manifest() + ": frame " + frame_id(1) + ": rgb: \"rgb\" is a folder, not a file");
  edit_manifest([&](json& m) {
    m["frames"][1]["rgb"] = field(0, "rgb");
    m["ground_truth"] = "rgb";
  });
  both_refuse_the_sequence(manifest() + ": ground_truth: \"rgb\" is a folder, not a file");
}

}  // namespace
}  // namespace fsg::test
