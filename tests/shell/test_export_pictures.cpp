// `fsg export --format dot` is readable when rendered (objects as clusters, no
// endless strip), and svg / png come from Graphviz when it is installed.
#include "tests/test_support.h"

#include <regex>

using fsg::test::run_fsg;
const auto q = fsg::test::quoted;  // 'text' for a shell command line
using fsg::test::run_shell;
using fsg::test::TempDir;

namespace {

bool have_graphviz() { return run_shell("command -v dot").exit_code == 0; }

#define REQUIRE_GRAPHVIZ() \
  if (!have_graphviz()) GTEST_SKIP() << "Graphviz's dot is not installed (apt install graphviz); skipping"

// Width / height of an SVG rendering, from its <svg width="Wpt" height="Hpt">.
double aspect(const std::string& svg) {
  std::smatch m;
  if (!std::regex_search(svg, m, std::regex("<svg width=\"([0-9.]+)pt\" height=\"([0-9.]+)pt\""))) return -1;
  return std::stod(m[1]) / std::stod(m[2]);
}

}  // namespace

TEST(ExportPictures, BundledIngestRendersAtMostThreeToOne) {
  REQUIRE_GRAPHVIZ();
  TempDir tmp;
  const std::string db = tmp.path("k.fsg"), dot = tmp.path("k.dot");
  ASSERT_EQ(run_fsg("ingest " + q(db) + " " + q(fsg::test::source_path("examples/kitchen-sequence")) + " --quiet").exit_code, 0);
  ASSERT_EQ(run_fsg("export " + q(db) + " --format dot -o " + q(dot)).exit_code, 0);
  const auto svg = run_shell("dot -Tsvg " + q(dot));
  ASSERT_EQ(svg.exit_code, 0) << svg.err;
  const double a = aspect(svg.out);
  // Before the clusters were packed in rows this was 8602 x 300 px (28.7 : 1).
  EXPECT_LE(a, 3.0) << svg.out.substr(0, 400);
  EXPECT_GE(a, 1.0 / 3.0) << svg.out.substr(0, 400);
}

TEST(ExportPictures, HandMadeKitchenRendersAtMostThreeToOne) {
  REQUIRE_GRAPHVIZ();
  TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const auto r = run_fsg("export " + q(db) + " --format svg");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("<?xml", 0), 0u);
  const double a = aspect(r.out);
  EXPECT_LE(a, 3.0);
  EXPECT_GE(a, 1.0 / 3.0);
}

TEST(ExportPictures, PngToAFile) {
  REQUIRE_GRAPHVIZ();
  TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp), png = tmp.path("k.png");
  const auto r = run_fsg("export " + q(db) + " --format png -o " + q(png));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "exported scene 'demo_kitchen' (38 nodes) to " + png + "\n");
  EXPECT_EQ(fsg::test::read_text(png).substr(0, 8), "\x89PNG\r\n\x1a\n");
  // dot's own failure (a folder that is not there) is fsg's failure.
  const auto bad = run_fsg("export " + q(db) + " --format png -o " + q(tmp.path("no/such/k.png")));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("fsg export: Graphviz's dot failed rendering png"), std::string::npos) << bad.err;
}

TEST(ExportPictures, WithoutGraphvizSvgSaysWhatToInstall) {
  TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const auto r = run_shell("PATH=" + q(tmp.path("empty")) + " \"$FSG\" export " + q(db) + " --format svg");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "fsg export: --format svg needs Graphviz's `dot` on PATH (Debian: apt install graphviz); --format dot "
            "writes the DOT text without it\n");
  EXPECT_EQ(r.out, "");
}
