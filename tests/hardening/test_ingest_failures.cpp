// Issue 12 items 5 and 6: `fsg validate` finds everything `fsg ingest` would
// reject, ingest errors name the file and the frame, and a failed ingest
// leaves the database as it was (no committed empty scene; nothing written to
// a corrupted file).
#include "ingest/sequence/sequence_reader.h"
#include "storage/store.h"
#include "tests/hardening/box_sequence_files.h"
#include "tests/ingest/box_sequence.h"
#include "tests/sequence/sequence_fixture.h"
#include "tests/test_support.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace fsg::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const auto q = fsg::test::quoted;  // 'text' for a shell command line

class IngestFailure : public BoxSequenceFiles {
 protected:
  // The database as bytes, with its write-ahead log checkpointed first.
  std::string bytes() const {
    { Store s = Store::open(db(), OpenOptions{OpenOptions::Mode::ReadWrite}); }
    return read_text(db());
  }
};

TEST_F(IngestFailure, AnEnormousTranslationFailsValidateAndIngestAlikeNamingFileAndFrame) {
  edit_manifest([](json& m) { m["frames"][2]["camera_to_world"][0][3] = 1e308; });
  const std::string problem = manifest() + ": frame " + frame_id(2) +
                              ": frames[2].camera_to_world: translation 1e+308 m is beyond the 1e+07 m this reader accepts";
  both_refuse_the_frame(problem);  // the database was created by this run and never committed to
  const auto skip = ingest(" --skip-bad-frames");
  EXPECT_EQ(skip.exit_code, 0) << skip.err;
  EXPECT_EQ(skip.err, "warning: skipping frame " + frame_id(2) + ": " + problem + "\n");
  EXPECT_NE(skip.out.find("5 frames, 1 bad frames skipped"), std::string::npos) << skip.out;
}

TEST_F(IngestFailure, ABrokenInteractabilityMapFailsValidateAndIngestBeforeAnyWrite) {
  edit_manifest([](json& m) { m["interactability"] = "map.json"; });
  write_text(seq() + "/map.json", R"({"objects": {"cabinet": {"units": ["knob"], "drawers": ["x"]}}})");
  const std::string unknown = seq() + "/map.json: objects.cabinet.drawers: unknown key";
  auto v = run_fsg("validate " + q(seq()));
  EXPECT_EQ(v.exit_code, 1);
  EXPECT_EQ(v.out, unknown + "\n");
  auto i = ingest();
  EXPECT_EQ(i.exit_code, 1);
  EXPECT_EQ(i.err, "fsg ingest: " + unknown + "\n");
  write_text(seq() + "/map.json", R"({"remotes": {"clicker": {"relation": "press"}}})");
  v = run_fsg("validate " + q(seq()));
  EXPECT_EQ(v.exit_code, 1);
  EXPECT_EQ(v.out, seq() + "/map.json: remotes.clicker: missing \"targets\"\n");
  write_text(seq() + "/map.json", R"({"gadgets": {}})");
  v = run_fsg("validate " + q(seq()));
  EXPECT_EQ(v.out, seq() + "/map.json: gadgets: unknown section (expected objects, carriers, units, remotes or part_words)\n");
  EXPECT_FALSE(fs::exists(db()));
}

TEST_F(IngestFailure, AFailedFirstBatchLeavesAnExistingDatabaseAsItWasAndARerunWorks) {
  ASSERT_EQ(run_fsg("import " + q(db()) + " " + q(source_path("examples/kitchen-graph.json"))).exit_code, 0);
  const std::string before = bytes();
  const std::string depth = seq() + "/" + frames()[3]["depth"].get<std::string>();
  fs::rename(depth, depth + ".away");
  const auto r = ingest();  // frames 0-2 read fine, frame 3 fails inside the first batch of 20
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg ingest: " + manifest() + ": frame " + frame_id(3) + ": depth: \"" +
                       frames()[3]["depth"].get<std::string>() + "\" is missing\n");
  EXPECT_EQ(bytes(), before);
  {
    Store s = Store::open(db(), OpenOptions{OpenOptions::Mode::ReadOnly});
    ASSERT_EQ(s.scenes().size(), 1u);  // no committed empty 'kitchen'
  }
  fs::rename(depth + ".away", depth);
  const auto again = ingest();  // a plain re-run, no --resume needed
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("ingested scene 'kitchen'"), std::string::npos);
}

TEST_F(IngestFailure, ACorruptedDatabaseIsRefusedBeforeAnythingIsWritten) {
  ASSERT_EQ(run_fsg("import " + q(db()) + " " + q(source_path("examples/kitchen-graph.json"))).exit_code, 0);
  std::string raw = bytes();
  ASSERT_GT(raw.size(), 4u * 4096);
  // Garbage over the third page (a b-tree page of the schema's tables).
  for (std::size_t k = 2 * 4096 + 100; k < 3 * 4096; ++k) raw[k] = static_cast<char>(k * 7);
  write_text(db(), raw);
  const auto r = ingest();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("database '" + db() + "' is corrupted"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nothing was written"), std::string::npos) << r.err;
  EXPECT_TRUE(test::same_text(read_text(db()), raw));
  const auto imp = run_fsg("import " + q(db()) + " " + q(source_path("examples/kitchen-graph.json")) + " --replace");
  EXPECT_EQ(imp.exit_code, 1);
  EXPECT_TRUE(test::same_text(read_text(db()), raw));
}

// An error of the store (here: the file size limit reached by the first
// batch's write) names the sequence and the frame too, and rolls back.
TEST_F(IngestFailure, AStoreErrorNamesTheSequenceAndTheFrame) {
  ASSERT_EQ(run_fsg("init " + q(db())).exit_code, 0);
  const std::string before = bytes();
  const auto limit = std::to_string(fs::file_size(db()) / 1024 + 16);
  const auto r = run_fsg_as("trap '' XFSZ; ulimit -f " + limit + "; ", "ingest " + q(db()) + " " + q(seq()) + " --quiet --batch 2");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg ingest: " + seq() + ": frame " + frame_id(1) + ": database '" + db() + "': disk I/O error\n");
  EXPECT_EQ(bytes(), before);
}

// Issue 12 item 7: libpng's own "libpng error: Read Error" reached stderr
// before fsg's message. The reason is now in the message, and only there.
TEST_F(IngestFailure, ABrokenPngIsReportedInTheMessageAndNothingElseIsPrinted) {
  const std::string rgb = frames()[1]["rgb"].get<std::string>();
  const std::string depth = frames()[2]["depth"].get<std::string>();
  const std::string rgb_bytes = read_text(seq() + "/" + rgb);
  write_text(seq() + "/" + rgb, rgb_bytes.substr(0, rgb_bytes.size() / 2));  // truncated inside IDAT
  std::string depth_bytes = read_text(seq() + "/" + depth);
  depth_bytes[depth_bytes.size() / 2] ^= 0x55;  // a flipped byte: a CRC or zlib error
  write_text(seq() + "/" + depth, depth_bytes);
  const auto v = run_fsg("validate " + q(seq()));
  EXPECT_EQ(v.exit_code, 1);
  EXPECT_EQ(v.err, "");
  EXPECT_NE(v.out.find(manifest() + ": frame " + frame_id(1) + ": rgb: \"" + rgb +
                       "\" is not a valid PNG image (the file ends too early (truncated))"),
            std::string::npos)
      << v.out;
  EXPECT_NE(v.out.find(manifest() + ": frame " + frame_id(2) + ": depth: \"" + depth + "\" is not a valid PNG image ("),
            std::string::npos)
      << v.out;
  const auto i = ingest();
  EXPECT_EQ(i.exit_code, 1);
  EXPECT_EQ(i.err.find("libpng"), std::string::npos) << i.err;
  EXPECT_EQ(std::count(i.err.begin(), i.err.end(), '\n'), 1) << i.err;  // one message
}

}  // namespace
}  // namespace fsg::test
