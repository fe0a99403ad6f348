// Calibration of stored probabilities against ground truth: reliability
// diagrams and ECE computed by hand, and which samples a crafted graph gives.
#include "engine/eval/calibration.h"
#include "engine/labels/label_similarity.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

namespace fsg::eval {
namespace {

TEST(Calibration, ReliabilityBinsAndErrorByHand) {
  const std::vector<CalibrationSample> s = {{0.05, false}, {0.15, true}, {0.15, false},
                                            {0.95, true},  {1.0, true},  {0.95, false}};
  const Reliability r = reliability(s);
  ASSERT_EQ(r.bins.size(), 10u);
  EXPECT_EQ(r.samples, 6u);
  EXPECT_EQ(r.bins[0].count, 1u);
  EXPECT_EQ(r.bins[1].count, 2u);
  EXPECT_EQ(r.bins[9].count, 3u);  // 1.0 falls in the last, closed bin
  EXPECT_DOUBLE_EQ(r.bins[1].observed_fraction, 0.5);
  EXPECT_NEAR(r.bins[9].mean_probability, 2.9 / 3, 1e-12);
  // (1 x 0.05 + 2 x |0.15 - 0.5| + 3 x |0.9667 - 0.6667|) / 6 = 1.65 / 6
  EXPECT_NEAR(r.expected_calibration_error, 0.275, 1e-12);
  EXPECT_NEAR(r.mean_probability, 3.25 / 6, 1e-12);
  EXPECT_DOUBLE_EQ(r.observed_fraction, 0.5);
}

TEST(Calibration, PerfectAndEmptyAndHostileInputs) {
  EXPECT_DOUBLE_EQ(reliability({{0.0, false}, {1.0, true}}).expected_calibration_error, 0.0);
  const Reliability empty = reliability({});
  EXPECT_EQ(empty.samples, 0u);
  EXPECT_DOUBLE_EQ(empty.expected_calibration_error, 0.0);
  // Out of range and NaN are clamped into [0, 1] rather than indexing past the bins.
  const Reliability odd = reliability({{-3.0, false}, {7.0, true}, {std::nan(""), false}}, 4);
  EXPECT_EQ(odd.bins[0].count, 2u);
  EXPECT_EQ(odd.bins[3].count, 1u);
  EXPECT_DOUBLE_EQ(odd.expected_calibration_error, 0.0);
}

Node scored(NodeId id, const std::string& label, Role role, Eigen::Vector3d lo, Eigen::Vector3d hi, double existence) {
  Node n = test::box_node(id, label, role, lo, hi);
  n.existence = existence;
  return n;
}

Candidate candidate(NodeId child, NodeId parent, double z) {
  Candidate c;
  c.child_id = child;
  c.parent_id = parent;
  c.probability = z;
  return c;
}

Edge part(NodeId child, NodeId parent) {
  Edge e;
  e.child_id = child;
  e.parent_id = parent;
  return e;
}

TEST(Calibration, SamplesOfACraftedGraph) {
  SceneGraph truth;
  truth.nodes = {test::box_node(1, "cabinet", Role::Object, {0, 0, 0}, {1, 1, 1}),
                 test::box_node(2, "drawer", Role::Carrier, {0, 0, 0.5}, {1, 0.1, 1}),
                 test::box_node(3, "handle", Role::Unit, {0.4, 0, 0.7}, {0.6, 0.05, 0.8}),
                 test::box_node(4, "kettle", Role::Object, {3, 3, 0}, {3.3, 3.3, 0.3})};
  truth.edges = {part(2, 1), part(3, 2)};

  SceneGraph predicted;
  predicted.nodes = {scored(11, "cabinet", Role::Object, {0, 0, 0}, {1, 1, 1}, 0.9),
                     // A second copy of the cabinet, a little off: the match goes to 11.
                     scored(12, "cabinet", Role::Object, {0.1, 0, 0}, {1.1, 1, 1}, 0.8),
                     scored(13, "drawer", Role::Carrier, {0, 0, 0.5}, {1, 0.1, 1}, 0.7),
                     scored(14, "handle", Role::Unit, {0.4, 0, 0.7}, {0.6, 0.05, 0.8}, 0.6),
                     scored(15, "handle", Role::Unit, {8, 8, 8}, {8.1, 8.1, 8.1}, 0.3),  // nothing there
                     scored(17, "kettle", Role::Object, {3, 3, 0}, {3.3, 3.3, 0.3}, 0.95)};
  Node retired = scored(16, "drawer", Role::Carrier, {0, 0, 0.5}, {1, 0.1, 1}, 0.99);
  retired.status = NodeStatus::Retired;
  predicted.nodes.push_back(retired);
  Node imported = test::box_node(18, "kettle", Role::Object, {5, 5, 0}, {5.2, 5.2, 0.2});  // no P(exists)
  predicted.nodes.push_back(imported);
  predicted.candidates = {candidate(13, 11, 0.7), candidate(13, 12, 0.2), candidate(13, kNoNode, 0.1),
                          candidate(14, 11, 0.6), candidate(14, kNoNode, 0.4),
                          candidate(15, 11, 1.0),   // a false child: not asked
                          candidate(16, 11, 1.0),   // retired: not asked
                          candidate(17, kNoNode, 0.9), candidate(17, 11, 0.1)};

  EvalSettings settings;
  settings.include_tentative = true;
  const EvalReport matching = evaluate(predicted, truth, LabelSimilarity::shared(), settings);
  const CalibrationSamples s = calibration_samples(predicted, truth, matching);

  const auto as_pairs = [](const std::vector<CalibrationSample>& v) {
    std::vector<std::pair<double, bool>> out;
    for (const CalibrationSample& c : v) out.emplace_back(c.probability, c.outcome);
    return out;
  };
  using P = std::vector<std::pair<double, bool>>;
  EXPECT_EQ(as_pairs(s.existence), (P{{0.9, true}, {0.8, false}, {0.7, true}, {0.6, true}, {0.3, false}, {0.95, true}}));
  // The handle's object is the cabinet through its drawer; the kettle has none.
  EXPECT_EQ(as_pairs(s.edges),
            (P{{0.7, true}, {0.2, false}, {0.1, false}, {0.6, true}, {0.4, false}, {0.9, true}, {0.1, false}}));
}

}  // namespace
}  // namespace fsg::eval
