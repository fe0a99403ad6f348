// The retrieval evaluation: GT vs GT, empty, and a hand-computed crafted case.
#include "engine/eval/evaluation.h"
#include "engine/eval/hungarian.h"
#include "engine/eval/relation_similarity.h"
#include "engine/labels/label_similarity.h"
#include "ingest/sim/scenes.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fsg::eval {
namespace {

TEST(Hungarian, MaximisesTotalWeightOneToOne) {
  EXPECT_EQ(max_weight_assignment({{3, 0}, {2, 1}}), (std::vector<int>{0, 1}));  // 3 + 1 beats 0 + 2
  EXPECT_EQ(max_weight_assignment({{5}, {6}}), (std::vector<int>{-1, 0}));       // two rows compete for one column
  EXPECT_EQ(max_weight_assignment({{1, 2, 3}}), (std::vector<int>{2}));
  EXPECT_EQ(max_weight_assignment({{0, 0}, {0, 4}}), (std::vector<int>{-1, 1}));  // weight 0 is no match
  EXPECT_EQ(max_weight_assignment({{2, 3}, {3, 0}}), (std::vector<int>{1, 0}));
}

Node node(NodeId id, Role role, const std::string& label, Eigen::Vector3d lo, Eigen::Vector3d hi) {
  return test::box_node(id, label, role, lo, hi);
}

Edge edge(NodeId child, NodeId parent, const std::string& relation) {
  Edge e;
  e.child_id = child;
  e.parent_id = parent;
  e.relation = relation;
  return e;
}

const char* const kDrawerRel = "pull to open or close a drawer";

SceneGraph crafted_truth() {
  SceneGraph g;
  g.scene.name = "crafted";
  g.nodes = {node(1, Role::Object, "cabinet", {0, 0, 0}, {1, 1, 1}),
             node(2, Role::Carrier, "drawer", {0, -0.02, 0.5}, {1, 0.1, 1}),
             node(3, Role::Unit, "handle", {0.4, -0.05, 0.7}, {0.6, -0.02, 0.75}),
             node(7, Role::Unit, "knob", {0.1, -0.05, 0.6}, {0.15, -0.02, 0.65}),
             node(4, Role::Object, "kettle", {2, 0, 0}, {2.2, 0.2, 0.3}),
             node(5, Role::Object, "bottle", {3, 0, 0}, {3.1, 0.1, 0.3}),
             node(6, Role::Object, "bottle", {3.1, 0, 0}, {3.2, 0.1, 0.3})};
  // Far-away objects nobody predicts: they make the label vocabulary realistic.
  const char* extra[] = {"sofa", "lamp", "window", "curtain", "plant", "rug", "chair", "television"};
  for (int i = 0; i < 8; ++i)
    g.nodes.push_back(node(8 + i, Role::Object, extra[i], {10.0 + 2 * i, 0, 0}, {11.0 + 2 * i, 1, 1}));
  g.edges = {edge(2, 1, kDrawerRel), edge(3, 2, kDrawerRel), edge(7, 2, kDrawerRel)};
  return g;
}

SceneGraph crafted_prediction() {
  SceneGraph g;
  g.scene.name = "crafted";
  g.nodes = {node(101, Role::Object, "cabinet", {0, 0, 0}, {1, 1, 1}),
             node(102, Role::Carrier, "drawer", {0, -0.02, 0.5}, {1, 0.1, 1}),
             // Near miss: touches the GT handle's box but shares no volume (IoU 0).
             node(103, Role::Unit, "handle", {0.6, -0.05, 0.7}, {0.8, -0.02, 0.75}),
             node(104, Role::Unit, "knob", {0.1, -0.05, 0.6}, {0.15, -0.02, 0.65}),
             // Right place, wrong label.
             node(105, Role::Object, "cabinet", {2, 0, 0}, {2.2, 0.2, 0.3}),
             // One prediction between two GT bottles: IoU 0.25 with bottle 5, 3/7 with bottle 6.
             node(106, Role::Object, "bottle", {3.06, 0, 0}, {3.16, 0.1, 0.3}),
             node(107, Role::Unit, "knob", {5, 5, 5}, {5.1, 5.1, 5.1})};
  g.edges = {edge(102, 101, kDrawerRel), edge(103, 102, kDrawerRel),
             edge(104, 101, kDrawerRel)};  // the knob hangs on the cabinet, not on its drawer
  return g;
}

TEST(Evaluation, CraftedCaseMatchesHandComputedValues) {
  const LabelSimilarity& labels = LabelSimilarity::shared();
  const SceneGraph truth = crafted_truth(), pred = crafted_prediction();
  std::vector<std::string> vocab;
  for (const Node& n : truth.nodes)
    if (std::find(vocab.begin(), vocab.end(), n.label) == vocab.end()) vocab.push_back(n.label);
  // What the hand computation assumes of the label measure:
  ASSERT_FALSE(labels.vocabulary_hit("cabinet", "kettle", vocab, 3, 0.75));  // the wrong label misses
  ASSERT_FALSE(labels.vocabulary_hit("cabinet", "drawer", vocab, 5, 0.70));  // wrong triplet parent misses
  ASSERT_TRUE(labels.vocabulary_hit("bottle", "bottle", vocab, 3, 0.75));
  EXPECT_NEAR(iou(pred.nodes[5].box, truth.nodes[5].box), 0.25, 1e-9);
  EXPECT_NEAR(iou(pred.nodes[5].box, truth.nodes[6].box), 3.0 / 7.0, 1e-9);

  const EvalReport r = evaluate(pred, truth, labels);
  // Objects: cabinet and one of the two bottles, of 12.
  EXPECT_EQ(r.objects.hits, 2u);
  EXPECT_EQ(r.objects.total, 12u);
  EXPECT_EQ(r.carriers.hits, 1u);
  EXPECT_EQ(r.carriers.total, 1u);
  EXPECT_EQ(r.units.hits, 1u);  // the knob; the handle is the IoU-0 near miss
  EXPECT_EQ(r.units.total, 2u);
  EXPECT_EQ(r.tabletop_nodes.hits, 1u);  // kettle and two bottles are small objects
  EXPECT_EQ(r.tabletop_nodes.total, 3u);
  EXPECT_EQ(r.nodes_overall.hits, 4u);
  EXPECT_EQ(r.nodes_overall.total, 15u);
  EXPECT_NEAR(r.nodes_overall.percent(), 100.0 * 4 / 15, 1e-9);
  // The contested prediction goes to the bottle it overlaps more.
  const std::vector<std::pair<NodeId, NodeId>> matches{{1, 101}, {2, 102}, {7, 104}, {6, 106}};
  EXPECT_EQ(r.node_matches, matches);
  // Triplets: drawer <- cabinet hits; handle (IoU 0) and knob (wrong parent) miss.
  EXPECT_EQ(r.triplets_overall.hits, 1u);
  EXPECT_EQ(r.triplets_overall.total, 3u);
  EXPECT_EQ(r.hierarchical.hits, 0u);
  EXPECT_EQ(r.hierarchical.total, 2u);
  EXPECT_EQ(r.tabletop_triplets.total, 0u);
  // Diagnostics.
  EXPECT_EQ(r.predicted_nodes, 7u);
  EXPECT_EQ(r.false_nodes, 3u);  // near-miss handle, mislabelled kettle, stray knob
  EXPECT_EQ(r.matched_units, 1u);
  EXPECT_EQ(r.wrong_parent_units, 1u);
  EXPECT_EQ(r.wrong_parent_rate(), 1.0);
  EXPECT_EQ(r.matched_triplets.hits, 1u);  // 102 <- 101 only: 3 is unmatched, 104 hangs on 101
  EXPECT_EQ(r.matched_triplets.total, 3u);
  EXPECT_NEAR(r.node_precision(), 100.0 * (1.0 - 3.0 / 7.0), 1e-9);
  EXPECT_EQ(r.tentative_nodes, 0u);
  EXPECT_EQ(r.label_similarity, labels.name());
}

TEST(Evaluation, TentativeNodesAreLeftOutUnlessAsked) {
  // Marking the three false predictions tentative: they and their edges are
  // no predictions by default, so precision is 4 of 4; with them it is 4 of 7.
  const LabelSimilarity& labels = LabelSimilarity::shared();
  const SceneGraph truth = crafted_truth();
  SceneGraph pred = crafted_prediction();
  for (Node& n : pred.nodes)
    if (n.id == 103 || n.id == 105 || n.id == 107) n.tentative = true;
  const EvalReport r = evaluate(pred, truth, labels);
  EXPECT_EQ(r.predicted_nodes, 4u);
  EXPECT_EQ(r.false_nodes, 0u);
  EXPECT_EQ(r.tentative_nodes, 3u);
  EXPECT_EQ(r.node_precision(), 100.0);
  EXPECT_EQ(r.nodes_overall.hits, 4u);
  EXPECT_EQ(r.predicted_triplets, 2u);  // 103 <- 102 went with the handle
  EvalSettings all;
  all.include_tentative = true;
  const EvalReport w = evaluate(pred, truth, labels, all);
  EXPECT_EQ(w.predicted_nodes, 7u);
  EXPECT_EQ(w.false_nodes, 3u);
  EXPECT_EQ(w.predicted_triplets, 3u);
  EXPECT_NEAR(w.node_precision(), 100.0 * 4.0 / 7.0, 1e-9);
  // Merged-away (retired) nodes are never predictions.
  for (Node& n : pred.nodes) n.status = n.tentative ? NodeStatus::Retired : NodeStatus::Active;
  EXPECT_EQ(evaluate(pred, truth, labels, all).predicted_nodes, 4u);
}

TEST(Evaluation, AmongEqualHitsTheNodeMatchPrefersTheSameRole) {
  // A poorly seen lid node around the knob and a knob node: with a
  // vocabulary of three labels every label hits every GT node, and matching
  // them crosswise (GT knob to the lid node: IoU 0.364, GT lid to the knob
  // node: 0.013) has more IoU than the right way round (0.040 + 0.150). The
  // match keeps the roles, so the knob's edge to its lid counts.
  const LabelSimilarity& labels = LabelSimilarity::shared();
  SceneGraph truth, pred;
  truth.nodes = {node(1, Role::Object, "pot", {0, 0, 0}, {0.3, 0.3, 0.2}),
                 node(2, Role::Carrier, "lid", {0, 0, 0.2}, {0.3, 0.3, 0.23}),
                 node(3, Role::Unit, "knob", {0.13, 0.13, 0.2}, {0.17, 0.17, 0.26})};
  truth.edges = {edge(2, 1, "lift"), edge(3, 2, "lift")};
  pred.nodes = {node(11, Role::Object, "pot", {0, 0, 0}, {0.3, 0.3, 0.2}),
                node(12, Role::Carrier, "lid", {0.12, 0.12, 0.2}, {0.18, 0.18, 0.24}),
                node(13, Role::Unit, "knob", {0.14, 0.14, 0.22}, {0.2, 0.2, 0.27})};
  pred.edges = {edge(12, 11, "lift"), edge(13, 12, "lift")};
  const std::vector<std::string> vocab = {"pot", "lid", "knob"};
  ASSERT_TRUE(labels.vocabulary_hit("lid", "knob", vocab, 3, 0.75));
  ASSERT_TRUE(labels.vocabulary_hit("knob", "lid", vocab, 3, 0.75));
  EXPECT_NEAR(iou(pred.nodes[1].box, truth.nodes[2].box), 6.4e-5 / 1.76e-4, 1e-9);
  EXPECT_NEAR(iou(pred.nodes[2].box, truth.nodes[1].box), 3.6e-5 / 2.844e-3, 1e-9);
  EXPECT_NEAR(iou(pred.nodes[1].box, truth.nodes[1].box), 1.08e-4 / 2.736e-3, 1e-9);
  EXPECT_NEAR(iou(pred.nodes[2].box, truth.nodes[2].box), 3.6e-5 / 2.4e-4, 1e-9);
  const EvalReport r = evaluate(pred, truth, labels);
  const std::vector<std::pair<NodeId, NodeId>> matches{{1, 11}, {2, 12}, {3, 13}};
  EXPECT_EQ(r.node_matches, matches);
  EXPECT_EQ(r.matched_triplets.hits, 2u);
  EXPECT_EQ(r.nodes_overall.hits, 3u);
}

TEST(Evaluation, GroundTruthAgainstItselfIsPerfectAndEmptyIsZero) {
  const LabelSimilarity& labels = LabelSimilarity::shared();
  for (const std::string& kind : sim::scene_kinds()) {
    const SceneGraph gt = sim::ground_truth(sim::make_scene(kind, 4), kind);
    const EvalReport r = evaluate(gt, gt, labels);
    for (const Recall* rec : {&r.objects, &r.carriers, &r.units, &r.nodes_overall, &r.triplets_overall})
      EXPECT_EQ(rec->hits, rec->total) << kind;
    EXPECT_EQ(r.nodes_overall.total, gt.nodes.size());
    EXPECT_EQ(r.triplets_overall.total, gt.edges.size());
    EXPECT_GT(r.tabletop_nodes.total, 0u) << kind;  // kettle, bottles, remote-less small objects
    EXPECT_EQ(r.tabletop_nodes.hits, r.tabletop_nodes.total);
    EXPECT_EQ(r.false_nodes, 0u);
    EXPECT_EQ(r.wrong_parent_units, 0u);
    EXPECT_EQ(r.matched_triplets.hits, gt.edges.size());
    if (kind != "tabletop") {
      EXPECT_GT(r.hierarchical.total, 0u) << kind;
    }
    SceneGraph empty;
    const EvalReport z = evaluate(empty, gt, labels);
    EXPECT_EQ(z.nodes_overall.hits, 0u);
    EXPECT_EQ(z.nodes_overall.total, gt.nodes.size());
    EXPECT_EQ(z.triplets_overall.hits, 0u);
    EXPECT_EQ(z.nodes_overall.percent(), 0.0);
  }
}

TEST(Evaluation, AccumulateMicroAveragesOverScenes) {
  EvalReport a, b, total;
  a.triplets_overall = {9, 10};
  a.units = {1, 4};
  a.false_nodes = 2;
  a.matched_units = 3;
  a.wrong_parent_units = 1;
  b.triplets_overall = {1, 20};
  b.units = {0, 0};
  b.false_nodes = 5;
  b.matched_units = 1;
  b.wrong_parent_units = 1;
  b.label_similarity = "wordnet";
  accumulate(total, a);
  accumulate(total, b);
  EXPECT_EQ(total.triplets_overall.hits, 10u);
  EXPECT_EQ(total.triplets_overall.total, 30u);
  EXPECT_DOUBLE_EQ(total.triplets_overall.percent(), 100.0 / 3);  // micro; the mean of 90% and 5% would be 47.5%
  EXPECT_DOUBLE_EQ(total.units.percent(), 25.0);              // micro: 1/4, where a macro mean would skip b
  EXPECT_EQ(total.false_nodes, 7u);
  EXPECT_DOUBLE_EQ(total.wrong_parent_rate(), 0.5);
  EXPECT_EQ(total.label_similarity, "wordnet");
}

TEST(EvalCli, JsonReportOfGroundTruthAgainstItself) {
  test::TempDir tmp;
  ASSERT_EQ(test::run_fsg("synth '" + tmp.path("s") + "' --scene bedroom --seed 3 --frames 1 --width 32 --height 24").exit_code, 0);
  ASSERT_EQ(test::run_fsg("import '" + tmp.path("db") + "' '" + tmp.path("s/gt.json") + "'").exit_code, 0);
  const auto r = test::run_fsg("eval '" + tmp.path("db") + "' --gt '" + tmp.path("s/gt.json") + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"objects", "carriers", "units", "tabletop", "overall"}) {
    EXPECT_EQ(j["nodes"][k]["recall_percent"], 100.0) << k;
    EXPECT_EQ(j["nodes"][k]["hits"], j["nodes"][k]["total"]) << k;
  }
  for (const char* k : {"hierarchical", "tabletop", "overall"}) EXPECT_TRUE(j["triplets"].contains(k)) << k;
  EXPECT_EQ(j["triplets"]["overall"]["recall_percent"], 100.0);
  EXPECT_EQ(j["diagnostics"]["false_nodes"], 0);
  EXPECT_EQ(j["diagnostics"]["matched_triplets"]["recall_percent"], 100.0);
  EXPECT_EQ(j["label_similarity"], LabelSimilarity::shared().name());
  // Headline: precision and matched triplets, in both views (nothing here is tentative).
  for (const auto* v : {&j, &j["with_tentative"]}) {
    EXPECT_EQ((*v)["headline"]["node_precision_percent"], 100.0);
    EXPECT_EQ((*v)["headline"]["matched_triplets_percent"], 100.0);
    EXPECT_EQ((*v)["headline"]["triplet_recall_percent"], 100.0);
    EXPECT_EQ((*v)["diagnostics"]["tentative_nodes"], 0);
    EXPECT_EQ((*v)["node_matches"].size(), j["nodes"]["overall"]["total"]);
  }
  // An imported graph stores no P(exists) and no candidates: nothing to calibrate, said so.
  for (const char* k : {"existence", "edges"}) {
    EXPECT_EQ(j["calibration"][k]["samples"], 0) << k;
    EXPECT_TRUE(j["calibration"][k]["expected_calibration_error"].is_null()) << k;
    EXPECT_EQ(j["calibration"][k]["bins"].size(), 10u) << k;
  }
  const auto table = test::run_fsg("eval '" + tmp.path("db") + "' --gt '" + tmp.path("s/gt.json") + "' --reliability");
  EXPECT_NE(table.out.find("  P(exists)              ECE - over 0 nodes"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("reliability of candidate parents (z)\n    bin"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("  overall                100.0%"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("  node precision           100.0%            100.0%"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("  matched triplets         100.0%            100.0%"), std::string::npos) << table.out;
  const auto missing = test::run_fsg("eval '" + tmp.path("db") + "'");
  EXPECT_EQ(missing.exit_code, 2);
}

}  // namespace
}  // namespace fsg::eval

namespace fsg::eval {
namespace {

TEST(RelationSimilarity, DiceOfWordSets) {
  // 5 shared words of 7 and 5: 2 * 5 / 12.
  EXPECT_NEAR(relation_similarity("pull to open or close a drawer", "pull to open or close"), 10.0 / 12.0, 1e-12);
  // {control, turn, on, or, off} vs {control}: 2 / 6 ("turn" counts once).
  EXPECT_NEAR(relation_similarity("control, turn on or turn off", "Control"), 2.0 / 6.0, 1e-12);
  EXPECT_EQ(relation_similarity("", ""), 1.0);
  EXPECT_EQ(relation_similarity("provide power", "rotate to flush"), 0.0);
}

TEST(RelationSimilarity, HitsByThresholdOrTopK) {
  const std::vector<std::string> vocab{"control, turn on or turn off", "pull to open or close", "provide power"};
  EXPECT_TRUE(relation_hit("rotate to adjust the setting", "rotate to adjust the temperature", {}, 5, 0.7));  // 0.8
  EXPECT_TRUE(relation_hit("control", "control, turn on or turn off", vocab, 1, 0.7));  // 0.33, but ranked first
  EXPECT_FALSE(relation_hit("pull to open or close", "control", {"control", "pull to open or close a drawer"}, 1, 0.7));
  EXPECT_FALSE(relation_hit("control", "not in the vocabulary", vocab, 5, 0.7));
}

}  // namespace
}  // namespace fsg::eval
