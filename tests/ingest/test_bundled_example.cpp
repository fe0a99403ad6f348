// The README's main command ingests examples/kitchen-sequence and queries it:
// the same steps here, with the answers checked against the example's own
// ground truth (examples/make-kitchen-sequence.sh writes both), and the
// quality numbers pinned.
#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fsg {
namespace {

TEST(BundledExample, IngestGivesOneNodePerThingAndAnswersTheDemoQueries) {
  test::TempDir dir;
  const std::string db = test::store_address(dir, "demo.fsg");
  const std::string seq = test::source_path("examples/kitchen-sequence");
  const std::string ingested = test::fsg_out("ingest " + test::quoted(db) + " " + seq + " --scene kitchen_sim --quiet");
  EXPECT_NE(ingested.find("ingested scene 'kitchen_sim'"), std::string::npos) << ingested;

  // The measured numbers (docs/ingest.md, "Quality"): the engine is
  // deterministic, so any change to them is a change of the method.
  const auto j = nlohmann::json::parse(test::fsg_out("eval " + test::quoted(db) + " --gt " + seq + "/gt.json --json"));
  // Every object, carrier and unit but one is found (50 of 51) ...
  EXPECT_EQ(j["nodes"]["overall"]["total"], 51);
  EXPECT_EQ(j["nodes"]["overall"]["hits"], 50);
  // ... with no false node among the 50 that are not tentative (precision
  // 100%; 7 tentative nodes left out: 6 false, and the kettle lid's knob,
  // detected once at a score of 0.56, the false positives' side of the score
  // model, existence.score_evidence; a door the front end called an object
  // inside its cabinet is the cabinet's carrier and starts no fifth; a
  // duplicate seen nested with its original in one frame is merged into it,
  // reconcile.nested_share, no third) ...
  EXPECT_EQ(j["diagnostics"]["predicted_nodes"], 50);
  EXPECT_EQ(j["diagnostics"]["false_nodes"], 0);
  EXPECT_EQ(j["diagnostics"]["tentative_nodes"], 7);
  EXPECT_NEAR(j["headline"]["node_precision_percent"].get<double>(), 100.0, 1e-9);
  EXPECT_EQ(j["with_tentative"]["diagnostics"]["false_nodes"], 6);
  EXPECT_EQ(j["with_tentative"]["nodes"]["overall"]["hits"], 51);
  // ... and 37 of the 39 triplets (the knob's is the second miss), both by
  // the paper's protocol and with each ground-truth node matched to one
  // predicted node.
  EXPECT_EQ(j["triplets"]["overall"]["total"], 39);
  EXPECT_EQ(j["triplets"]["overall"]["hits"], 37);
  EXPECT_EQ(j["diagnostics"]["matched_triplets"]["hits"], 37);

  // The demo's queries (scripts/demo.sh): one answer per handle, as in the
  // ground truth (3 drawer handles, 3 door handles, 5 oven knobs).
  auto count = [&](const std::string& q) {
    return std::atoi(test::fsg_out("query " + test::quoted(db) + " --scene kitchen_sim 'count " + q + "'").c_str());
  };
  EXPECT_EQ(count("handle <- drawer <- cabinet"), 3);
  EXPECT_EQ(count("handle <- door <- cabinet"), 3);
  EXPECT_EQ(count("knob <- \"control panel\" <- oven"), 5);
  const std::string top = test::fsg_out("query " + test::quoted(db) + " --scene kitchen_sim 'handle <- drawer[top] <- cabinet'");
  EXPECT_NE(top.find("(1 row)"), std::string::npos) << top;
  const auto caps = nlohmann::json::parse(test::fsg_out("query " + test::quoted(db) + " --scene kitchen_sim --json 'cap <- bottle'"));
  EXPECT_EQ(caps["rows"].size(), 2u) << caps.dump();  // of 3: one cap's edge is the missed triplet
}

}  // namespace
}  // namespace fsg
