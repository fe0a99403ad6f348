#include "engine/config.h"

#include <gtest/gtest.h>

namespace fsg {
namespace {

TEST(EngineConfig, DefaultsAreThePapersConstants) {
  const EngineConfig c;
  EXPECT_DOUBLE_EQ(c.association.w_iou, 0.5);
  EXPECT_DOUBLE_EQ(c.association.w_geo, 0.5 / 3);
  EXPECT_DOUBLE_EQ(c.association.tau_ass, 0.45);
  EXPECT_DOUBLE_EQ(c.association.tau_d_max, 0.15);
  EXPECT_DOUBLE_EQ(c.candidates.tau_det, 0.25);
  EXPECT_DOUBLE_EQ(c.candidates.tau_geo, 0.90);
  EXPECT_EQ(c.candidates.dilation, 5);
  EXPECT_DOUBLE_EQ(c.edges.lambda_h, 0.1);
  EXPECT_DOUBLE_EQ(c.edges.lambda_t, 0.05);
  EXPECT_DOUBLE_EQ(c.hierarchy.gate, 0.08);
}

TEST(EngineConfig, JsonRoundTripKeepsEverySetting) {
  EngineConfig c;
  c.ablation = Ablation::NoGoCount;
  c.edges.solver = EdgeSolver::KLClosedForm;
  c.association.sigma = 0.123;
  c.lifting.max_samples = 77;
  c.candidates.fallback_score = false;
  const EngineConfig back = EngineConfig::from_json(c.to_json());
  EXPECT_EQ(back.to_json(), c.to_json());
  EXPECT_EQ(back.ablation, Ablation::NoGoCount);
  EXPECT_EQ(back.edges.solver, EdgeSolver::KLClosedForm);
  EXPECT_DOUBLE_EQ(back.association.sigma, 0.123);
  EXPECT_EQ(back.lifting.max_samples, 77);
  EXPECT_FALSE(back.candidates.fallback_score);
}

TEST(EngineConfig, PartialJsonOverridesDefaults) {
  const EngineConfig c = EngineConfig::from_json(R"({"association": {"tau_ass": 0.6}})");
  EXPECT_DOUBLE_EQ(c.association.tau_ass, 0.6);
  EXPECT_DOUBLE_EQ(c.association.sigma, 0.08);
}

TEST(EngineConfig, RejectsUnknownAndMistypedSettingsByName) {
  try {
    EngineConfig::from_json(R"({"association": {"sigmaa": 1}})");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "config: association.sigmaa: unknown setting");
  }
  try {
    EngineConfig::from_json(R"({"lifting": {"min_points": 2.5}})");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "config: lifting.min_points: 2.5 is not an integer");
  }
  try {
    EngineConfig::from_json(R"({"existence": {"false_score_sigma": 0}})");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "config: existence.false_score_sigma: must be > 0 (a standard deviation of detection scores)");
  }
  EXPECT_THROW(EngineConfig::from_json(R"({"existence": {"score_evidence_max": -1}})"), std::invalid_argument);
  EXPECT_THROW(EngineConfig::from_json(R"({"existence": {"score_evidence_min": 0.5}})"), std::invalid_argument);
  EXPECT_FALSE(EngineConfig::from_json(R"({"existence": {"score_evidence": false}})").existence.score_evidence);
  EXPECT_TRUE(EngineConfig{}.existence.area_from_detections);
  EXPECT_FALSE(EngineConfig::from_json(R"({"existence": {"area_from_detections": false}})").existence.area_from_detections);
  EXPECT_THROW(EngineConfig::from_json(R"({"existence": {"area_from_detections": 1}})"), std::invalid_argument);
  try {
    EngineConfig::from_json(R"({"hierarchy": {"container_share": 0}})");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "config: hierarchy.container_share: must be in (0, 1] (a share of the part's points)");
  }
  EXPECT_THROW(EngineConfig::from_json(R"({"hierarchy": {"container_share": 1.5}})"), std::invalid_argument);
  EXPECT_THROW(EngineConfig::from_json(R"({"hierarchy": {"container_margin": -0.01}})"), std::invalid_argument);
  EXPECT_EQ(EngineConfig::from_json(R"({"hierarchy": {"container_margin": 0}})").hierarchy.container_margin, 0.0);
  EXPECT_THROW(EngineConfig::from_json("{"), std::invalid_argument);
  EXPECT_THROW(EngineConfig::from_json(R"({"ablation": "fancy"})"), std::invalid_argument);
}

TEST(EngineConfig, AssociationVariants) {
  const EngineConfig c = EngineConfig::from_json(
      R"({"association": {"visible_centroid": "truncated", "gate_uses_detection_size": true}})");
  EXPECT_EQ(c.association.visible_centroid, VisibleCentroid::Truncated);
  EXPECT_TRUE(c.association.gate_uses_detection_size);
  // The project's default compares with the node's visible part; "never" is the paper's μ_v.
  EXPECT_EQ(EngineConfig{}.association.visible_centroid, VisibleCentroid::Always);
  EXPECT_EQ(EngineConfig::from_json(R"({"association": {"visible_centroid": "never"}})").association.visible_centroid,
            VisibleCentroid::Never);
  try {
    EngineConfig::from_json(R"({"association": {"visible_centroid": "sometimes"}})");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "config: association.visible_centroid: must be \"never\", \"truncated\" or \"always\"");
  }
}

TEST(EngineConfig, AblationNames) {
  EXPECT_EQ(parse_ablation("assoc-openfg"), Ablation::AssocOpenFG);
  EXPECT_EQ(parse_ablation("no-go-count"), Ablation::NoGoCount);
  EXPECT_EQ(parse_ablation("2d-hierarchy"), Ablation::Hierarchy2D);
  EXPECT_STREQ(to_string(Ablation::Hierarchy2D), "2d-hierarchy");
}

}  // namespace
}  // namespace fsg
