// The issue-4 simulator with perfect detections (`fsg synth --noise clean`):
// the full pipeline (readers, engine, store) recovers the ground-truth graph.
#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fsg {
namespace {

TEST(CleanSimulation, TabletopIsRecoveredExactly) {
  test::TempDir dir;
  const std::string seq = dir.path("tabletop"), db = dir.path("t.fsg");
  test::fsg_out("synth " + seq + " --scene tabletop --seed 1 --frames 20 --width 320 --height 240 --noise clean");
  test::fsg_out("ingest " + db + " " + seq + " --quiet");
  const auto j = nlohmann::json::parse(test::fsg_out("eval " + db + " --gt " + seq + "/gt.json --json"));
  for (const char* k : {"objects", "carriers", "units", "overall"})
    EXPECT_EQ(j["nodes"][k]["hits"], j["nodes"][k]["total"]) << k;
  EXPECT_EQ(j["nodes"]["overall"]["total"], 27);
  EXPECT_EQ(j["triplets"]["overall"]["hits"], j["triplets"]["overall"]["total"]);
  EXPECT_EQ(j["triplets"]["overall"]["total"], 14);
  // Every ground-truth edge holds between the matched nodes themselves: the
  // kettle's handle stays on the kettle, its lid's knob reaches the lid.
  EXPECT_EQ(j["diagnostics"]["matched_triplets"]["hits"], 14);
  EXPECT_EQ(j["diagnostics"]["wrong_parent_units"], 0);
}

}  // namespace
}  // namespace fsg
