// The README's main command ingests examples/kitchen-sequence and queries it:
// the same steps here, with the answers checked against the example's own
// ground truth (examples/make-kitchen-sequence.sh writes both).
#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fsg {
namespace {

TEST(BundledExample, IngestRecoversEveryGroundTruthNodeAndAnswersTheDemoQueries) {
  test::TempDir dir;
  const std::string db = dir.path("demo.fsg");
  const std::string seq = test::source_path("examples/kitchen-sequence");
  auto r = test::run_fsg("ingest " + db + " " + seq + " --scene kitchen_sim --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ingested scene 'kitchen_sim'"), std::string::npos) << r.out;

  r = test::run_fsg("eval " + db + " --gt " + seq + "/gt.json --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // Every object, carrier and unit is found (51 of 51) ...
  EXPECT_EQ(j["nodes"]["overall"]["total"], 51);
  EXPECT_EQ(j["nodes"]["overall"]["hits"], 51);
  // ... and most triplets; the measured value is 36 of 39 (docs/ingest.md).
  EXPECT_EQ(j["triplets"]["overall"]["total"], 39);
  EXPECT_GE(j["triplets"]["overall"]["hits"].get<int>(), 33);

  // The demo's queries (scripts/demo.sh) have answers.
  r = test::run_fsg("query " + db + " --scene kitchen_sim 'count handle <- drawer <- cabinet'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GE(std::stoi(r.out), 2) << r.out;
  r = test::run_fsg("query " + db + " --scene kitchen_sim 'handle <- drawer[top] <- cabinet'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(1 row)"), std::string::npos) << r.out;
  r = test::run_fsg("query " + db + " --scene kitchen_sim --json 'cap <- bottle'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GE(nlohmann::json::parse(r.out)["rows"].size(), 2u) << r.out;
}

}  // namespace
}  // namespace fsg
