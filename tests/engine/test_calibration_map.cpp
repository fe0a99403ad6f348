// The calibration map of stored probabilities (engine/calibration.h): the
// isotonic fit by hand, monotone, the identity when absent, the config
// section's version refused clearly.
#include "engine/calibration.h"
#include "engine/config.h"
#include "engine/graph.h"

#include <gtest/gtest.h>

#include <random>

namespace fsg {
namespace {

TEST(CalibrationMap, IsotonicFitByHand) {
  // Sorted: 0.1 F | 0.2 T | 0.3 F pools with 0.2 into [0.2, 0.3] at 0.5 |
  // 0.4 T | 0.5 T ties 0.4's fraction 1 and pools into [0.4, 0.5] at 1.
  const CalibrationCurve c = fit_isotonic({{0.3, false}, {0.1, false}, {0.5, true}, {0.2, true}, {0.4, true}}, 1);
  // One level per block, knots at its ends.
  EXPECT_EQ(c.x, (std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5}));
  EXPECT_EQ(c.y, (std::vector<double>{0.0, 0.5, 0.5, 1.0, 1.0}));
  EXPECT_DOUBLE_EQ(c.apply(0.05), 0.0);   // constant before the first knot
  EXPECT_DOUBLE_EQ(c.apply(0.15), 0.25);  // linear across a gap between blocks
  EXPECT_DOUBLE_EQ(c.apply(0.25), 0.5);   // flat inside a block
  EXPECT_DOUBLE_EQ(c.apply(0.35), 0.75);
  EXPECT_DOUBLE_EQ(c.apply(0.45), 1.0);
  EXPECT_DOUBLE_EQ(c.apply(0.9), 1.0);    // ... and after the last
  // Equal probabilities are one block; out-of-range ones are clamped, NaN skipped.
  const CalibrationCurve tied = fit_isotonic({{0.5, true}, {0.5, false}, {0.5, true}, {std::nan(""), true}}, 1);
  ASSERT_EQ(tied.x.size(), 1u);
  EXPECT_DOUBLE_EQ(tied.x[0], 0.5);
  EXPECT_DOUBLE_EQ(tied.y[0], 2.0 / 3.0);
  const CalibrationCurve clamped = fit_isotonic({{-2.0, false}, {3.0, true}}, 1);
  EXPECT_EQ(clamped.x, (std::vector<double>{0.0, 1.0}));
  // Too few samples to fit: the identity.
  EXPECT_TRUE(fit_isotonic({{0.2, false}, {0.8, true}}).identity());
}

TEST(CalibrationMap, FittedMapIsMonotoneAndInRange) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<CalibrationPoint> s;
  for (int i = 0; i < 2000; ++i) {
    const double p = u(rng);
    // Outcomes far from p (over-confident in the middle, noisy): the fit must still be monotone.
    s.push_back({p, u(rng) < 0.2 + 0.6 * p * p});
  }
  const CalibrationCurve c = fit_isotonic(s);
  EXPECT_NO_THROW(c.check());
  EXPECT_GT(c.x.size(), 2u);
  double last = -1;
  for (int i = 0; i <= 1000; ++i) {
    const double v = c.apply(i / 1000.0);
    EXPECT_GE(v, last) << i;
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
    last = v;
  }
}

TEST(CalibrationMap, IdentityWhenAbsent) {
  const CalibrationConfig none;
  EXPECT_TRUE(none.existence.identity());
  EXPECT_EQ(none.name, "none");
  for (double p : {0.0, 0.31, 0.67, 1.0}) EXPECT_EQ(none.existence.apply(p), p);
  std::vector<Candidate> cs(2);
  cs[0].probability = 0.7;
  cs[1].probability = 0.3;
  calibrate_candidates(cs, none.edges);
  EXPECT_EQ(cs[0].probability, 0.7);
  EXPECT_EQ(cs[1].probability, 0.3);
  // A config naming no curve is the identity too.
  const EngineConfig c = EngineConfig::from_json(R"({"calibration": {"version": 2, "name": "none"}})");
  EXPECT_TRUE(c.calibration.existence.identity());
  EXPECT_TRUE(c.calibration.edges.identity());
}

TEST(CalibrationMap, CandidatesMappedPerEntryAndCappedAtOne) {
  CalibrationCurve halve{{0.0, 1.0}, {0.0, 0.5}};
  std::vector<Candidate> cs(2);
  cs[0].probability = 0.8;
  cs[1].probability = 0.2;
  calibrate_candidates(cs, halve);
  EXPECT_DOUBLE_EQ(cs[0].probability, 0.4);  // the rest (0.5): none of these is the true parent
  EXPECT_DOUBLE_EQ(cs[1].probability, 0.1);
  CalibrationCurve raise{{0.0, 1.0}, {0.6, 1.0}};
  cs[0].probability = 0.5;
  cs[1].probability = 0.5;
  calibrate_candidates(cs, raise);  // 0.8 + 0.8 > 1: scaled to sum to 1
  EXPECT_DOUBLE_EQ(cs[0].probability, 0.5);
  EXPECT_DOUBLE_EQ(cs[1].probability, 0.5);
}

TEST(CalibrationMap, ConfigSectionRoundTrips) {
  EngineConfig c;
  c.calibration.name = "test fit";
  c.calibration.existence = {{0.1, 0.5, 0.99}, {0.05, 0.2, 0.9}};
  c.calibration.edges = {{0.0, 1.0}, {0.0, 0.9}};
  c.calibration.answers = {{0.2, 0.6}, {0.3, 0.8}};
  const EngineConfig back = EngineConfig::from_json(c.to_json());
  EXPECT_EQ(back.calibration, c.calibration);
  EXPECT_EQ(back.to_json(), c.to_json());
  EXPECT_NE(c.to_json().find("\"calibration\""), std::string::npos);
}

std::string refusal(const std::string& json) {
  try {
    EngineConfig::from_json(json);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(CalibrationMap, VersionMismatchAndBadCurvesRefusedByName) {
  EXPECT_EQ(refusal(R"({"calibration": {"version": 3, "name": "future"}})"),
            "config: calibration.version: calibration version 3 is not supported: this build reads version 2 "
            "(refit with scripts/fit-calibration.sh)");
  // A version-1 map (data/calibration.json before the answer map) is refused, not half-applied.
  EXPECT_EQ(refusal(R"({"calibration": {"version": 1, "name": "sim-heldout fit at 06d4431",
                                        "existence": {"x": [0, 1], "y": [0, 1]}}})"),
            "config: calibration.version: calibration version 1 is older than this build's 2: it has no answer map "
            "and was fitted for older probabilities (refit with scripts/fit-calibration.sh)");
  EXPECT_EQ(refusal(R"({"calibration": {"version": 2, "name": "x", "answers": {"x": [0.2, 0.1], "y": [0, 1]}}})"),
            "config: calibration.answers: x[1] 0.1 is not above x[0] 0.2");
  EXPECT_EQ(refusal(R"({"calibration": {"name": "x"}})"), "config: calibration: missing \"version\"");
  EXPECT_EQ(refusal(R"({"calibration": {"version": 2, "name": "x", "existence": {"x": [0.4, 0.3], "y": [0, 1]}}})"),
            "config: calibration.existence: x[1] 0.3 is not above x[0] 0.4");
  EXPECT_EQ(refusal(R"({"calibration": {"version": 2, "name": "x", "edges": {"x": [0.1, 0.3], "y": [0.5, 0.2]}}})"),
            "config: calibration.edges: y[1] 0.2 is below y[0] 0.5 (the map must not reverse an order)");
  EXPECT_EQ(refusal(R"({"calibration": {"version": 2, "name": "x", "edges": {"x": [0.1], "y": []}}})"),
            "config: calibration.edges: 1 x but 0 y values");
  EXPECT_EQ(refusal(R"({"calibration": {"version": 2, "name": "x", "edges": {"x": [1.5], "y": [0.2]}}})"),
            "config: calibration.edges: x[0] 1.5 is outside [0, 1]");
  EXPECT_EQ(refusal(R"({"calibration": {"version": 2, "name": "x", "slope": 2}})"),
            "config: calibration.slope: unknown setting");
}

TEST(CalibrationMap, AStoredScenesAnswerMapIsReadFromItsIngestConfig) {
  EXPECT_TRUE(stored_answer_calibration("").identity());  // an imported graph
  EXPECT_TRUE(stored_answer_calibration(R"({"interactability": {}})").identity());
  // A scene ingested before answer maps existed keeps its products as they were.
  EXPECT_TRUE(stored_answer_calibration(
                  R"({"engine": {"calibration": {"version": 1, "name": "old", "existence": {"x": [0], "y": [0.5]}}}})")
                  .identity());
  const CalibrationCurve c = stored_answer_calibration(
      R"({"engine": {"format": "fsg-engine-config", "calibration": {"version": 2, "name": "fit",
          "answers": {"x": [0.1, 0.9], "y": [0.3, 0.95]}}}, "interactability": {}})");
  EXPECT_EQ(c, (CalibrationCurve{{0.1, 0.9}, {0.3, 0.95}}));
  EXPECT_DOUBLE_EQ(c.apply(0.5), 0.625);
  // What an ingest writes round-trips through it.
  EngineConfig e;
  e.calibration.answers = {{0.0, 1.0}, {0.0, 0.5}};
  EXPECT_EQ(stored_answer_calibration("{\"engine\": " + e.to_json() + "}"), e.calibration.answers);
  const auto error = [](const std::string& text) {
    try {
      stored_answer_calibration(text);
    } catch (const std::invalid_argument& ex) {
      return std::string(ex.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(error("{not json").find("the scene's engine config"), std::string::npos) << error("{not json");
  EXPECT_EQ(error(R"({"engine": {"calibration": {"version": 2, "name": "x", "answers": {"x": [0.5], "y": [2]}}}})"),
            "the scene's engine config: engine.calibration.answers: y[0] 2 is outside [0, 1]");
}

TEST(CalibrationMap, CompiledInDefaultIsValid) {
  const CalibrationConfig& d = default_calibration();
  EXPECT_EQ(d.version, kCalibrationVersion);
  EXPECT_NO_THROW(d.existence.check());
  EXPECT_NO_THROW(d.edges.check());
  EXPECT_NO_THROW(d.answers.check());
  EXPECT_FALSE(d.answers.identity());  // scripts/fit-calibration.sh fits all three
  EXPECT_EQ(EngineConfig{}.calibration, d);
}

}  // namespace
}  // namespace fsg
