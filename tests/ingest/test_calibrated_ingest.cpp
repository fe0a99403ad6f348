// The calibration map applied to what an ingest stores (engine/calibration.h):
// P(exists) and candidate z through the map, every decision as without it,
// and the scene's config naming the map.
#include "ingest/pipeline/ingest_run.h"
#include "tests/ingest/box_sequence.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>

namespace fsg {
namespace {

SceneGraph ingest_with(const std::string& db, const std::string& seq, const CalibrationConfig& calibration) {
  Store store = Store::open(db, OpenOptions{OpenOptions::Mode::Create});
  IngestRunOptions o;
  o.sequence = seq;
  EngineConfig config;
  config.calibration = calibration;
  o.config = config;
  const IngestSummary s = run_ingest(store, o);
  SceneGraph g = store.read_scene_graph(s.scene_id, false);
  g.scene.config_json = store.find_scene(s.scene_id)->config_json;
  return g;
}

TEST(CalibratedIngest, StoredProbabilitiesGoThroughTheMapAndDecisionsDoNot) {
  test::TempDir dir;
  test::write_box_sequence(dir.path("seq"), "kitchen", test::small_kitchen(), test::box_camera(160, 120), 8);
  const SceneGraph raw = ingest_with(dir.path("raw.fsg"), dir.path("seq"), CalibrationConfig{});
  CalibrationConfig halve;
  halve.name = "halve (test)";
  halve.existence = {{0.0, 1.0}, {0.0, 0.5}};
  halve.edges = {{0.0, 1.0}, {0.0, 0.5}};
  const SceneGraph cal = ingest_with(dir.path("cal.fsg"), dir.path("seq"), halve);

  ASSERT_EQ(raw.nodes.size(), cal.nodes.size());
  ASSERT_FALSE(raw.nodes.empty());
  for (std::size_t i = 0; i < raw.nodes.size(); ++i) {
    const Node &a = raw.nodes[i], &b = cal.nodes[i];
    EXPECT_EQ(a.label, b.label);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.tentative, b.tentative) << a.label;  // decided on the uncalibrated posterior
    ASSERT_TRUE(a.existence && b.existence);
    EXPECT_DOUBLE_EQ(*b.existence, 0.5 * *a.existence) << a.label;
  }
  EXPECT_EQ(raw.edges.size(), cal.edges.size());
  for (std::size_t i = 0; i < raw.edges.size() && i < cal.edges.size(); ++i) {
    EXPECT_EQ(raw.edges[i].child_id, cal.edges[i].child_id);
    EXPECT_EQ(raw.edges[i].parent_id, cal.edges[i].parent_id);  // the same decisions
  }
  ASSERT_EQ(raw.candidates.size(), cal.candidates.size());
  ASSERT_FALSE(raw.candidates.empty());
  for (std::size_t i = 0; i < raw.candidates.size(); ++i) {
    EXPECT_EQ(raw.candidates[i].parent_id, cal.candidates[i].parent_id);
    EXPECT_DOUBLE_EQ(cal.candidates[i].probability, 0.5 * raw.candidates[i].probability);
    EXPECT_EQ(cal.candidates[i].log_odds, raw.candidates[i].log_odds);  // the evidence is the model's
  }
  // The scene records which map produced its probabilities.
  const auto cal_config = nlohmann::json::parse(cal.scene.config_json);
  EXPECT_EQ(cal_config["engine"]["calibration"]["name"], "halve (test)");
  EXPECT_EQ(cal_config["engine"]["calibration"]["version"], kCalibrationVersion);
  EXPECT_EQ(nlohmann::json::parse(raw.scene.config_json)["engine"]["calibration"]["name"], "none");
}

}  // namespace
}  // namespace fsg
