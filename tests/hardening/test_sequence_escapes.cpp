// Issue 12 item 4: a reader never touches a file outside the sequence folder,
// whatever the manifest says and whatever links the folder holds.
#include "ingest/sequence/sequence_reader.h"
#include "tests/sequence/sequence_fixture.h"
#include "tests/test_support.h"

#include <filesystem>

namespace fsg::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class Escape : public ::testing::Test {
 protected:
  void SetUp() override {
    write_tiny_sequence(seq());
    fs::create_directories(outside());
  }
  std::string seq() const { return tmp_.path("seq"); }
  std::string outside() const { return tmp_.path("elsewhere"); }
  std::string file(const std::string& rel) const { return seq() + "/" + rel; }
  std::vector<std::string> problems() const { return SequenceReader::open(seq())->validate(); }
  std::string manifest_problem(const std::string& frame, const std::string& rest) const {
    return file("manifest.json") + ": frame " + frame + ": " + rest;
  }
  // Moves `rel` out of the folder and leaves a symbolic link to it in its place.
  std::string link_out(const std::string& rel) {
    const std::string target = outside() + "/" + fs::path(rel).filename().string();
    fs::rename(file(rel), target);
    fs::create_symlink(target, file(rel));
    return fs::canonical(target).string();
  }
  TempDir tmp_;
};

TEST_F(Escape, AnImageLinkedFromOutsideIsRefused) {
  const std::string target = link_out("rgb/f1.png");
  EXPECT_EQ(problems(), std::vector<std::string>{manifest_problem(
                            "f1", "rgb: \"rgb/f1.png\" leaves the folder through a symbolic link (to '" + target + "')")});
}

TEST_F(Escape, AFolderLinkedFromOutsideIsRefusedForEveryFrame) {
  fs::rename(file("depth"), outside() + "/depth");
  fs::create_directory_symlink(outside() + "/depth", file("depth"));
  const auto p = problems();
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0], manifest_problem("f0", "depth: \"depth/f0.png\" leaves the folder through a symbolic link (to '" +
                                             fs::canonical(outside()).string() + "/depth/f0.png')"));
}

TEST_F(Escape, ADetectionsFileLinkedFromOutsideIsRefused) {
  const std::string target = link_out("detections/f2.json");
  EXPECT_EQ(problems(), std::vector<std::string>{manifest_problem(
                            "f2", "detections: \"detections/f2.json\" leaves the folder through a symbolic link (to '" +
                                      target + "')")});
}

TEST_F(Escape, AManifestLinkedFromOutsideIsRefused) {
  const std::string target = link_out("manifest.json");
  try {
    SequenceReader::open(seq());
    FAIL() << "opened a manifest outside the folder";
  } catch (const SequenceError& e) {
    EXPECT_EQ(std::string(e.what()), file("manifest.json") +
                                         ": (file): cannot be read: leaves the folder through a symbolic link (to '" +
                                         target + "')");
  }
}

TEST_F(Escape, ALinkThatStaysInsideIsFine) {
  fs::remove(file("rgb/f1.png"));
  fs::create_symlink("f0.png", file("rgb/f1.png"));  // relative, inside rgb/
  EXPECT_EQ(problems(), std::vector<std::string>{});
}

TEST_F(Escape, ANulInAManifestPathIsRefused) {
  json m = read_json(file("manifest.json"));
  m["frames"][1]["rgb"] = std::string("rgb/f1.png\0.txt", 15);
  write_json(file("manifest.json"), m);
  EXPECT_EQ(problems(), std::vector<std::string>{manifest_problem("f1", "frames[1].rgb: contains a NUL character")});
}

TEST_F(Escape, ValidateSaysSoOnTheCommandLine) {
  link_out("rgb/f1.png");
  const auto r = run_fsg("validate '" + seq() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("rgb: \"rgb/f1.png\" leaves the folder through a symbolic link"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace fsg::test
