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
  const std::string ingested = test::fsg_out("ingest " + db + " " + seq + " --scene kitchen_sim --quiet");
  EXPECT_NE(ingested.find("ingested scene 'kitchen_sim'"), std::string::npos) << ingested;

  const auto j = nlohmann::json::parse(test::fsg_out("eval " + db + " --gt " + seq + "/gt.json --json"));
  // Every object, carrier and unit is found (51 of 51) ...
  EXPECT_EQ(j["nodes"]["overall"]["total"], 51);
  EXPECT_EQ(j["nodes"]["overall"]["hits"], 51);
  // ... and most triplets; the measured value is 36 of 39 (docs/ingest.md).
  EXPECT_EQ(j["triplets"]["overall"]["total"], 39);
  EXPECT_GE(j["triplets"]["overall"]["hits"].get<int>(), 33);

  // The demo's queries (scripts/demo.sh) have answers.
  const std::string count = test::fsg_out("query " + db + " --scene kitchen_sim 'count handle <- drawer <- cabinet'");
  EXPECT_GE(std::atoi(count.c_str()), 2) << count;
  const std::string top = test::fsg_out("query " + db + " --scene kitchen_sim 'handle <- drawer[top] <- cabinet'");
  EXPECT_NE(top.find("(1 row)"), std::string::npos) << top;
  const auto caps = nlohmann::json::parse(test::fsg_out("query " + db + " --scene kitchen_sim --json 'cap <- bottle'"));
  EXPECT_GE(caps["rows"].size(), 2u) << caps.dump();
}

}  // namespace
}  // namespace fsg
