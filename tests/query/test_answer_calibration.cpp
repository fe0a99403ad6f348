// Calibration of answer probabilities (docs/evaluation.md, "Answer
// probabilities"): which queries a ground-truth graph gives, which rows they
// return and how each is scored (a right row, a wrong parent, a false node, a
// tentative node), and the reliability diagram of those rows by hand.
#include "query/eval/answer_samples.h"

#include "engine/labels/label_similarity.h"
#include "fsg/query.h"
#include "storage/store.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

namespace fsg::eval {
namespace {

Node node(NodeId id, const std::string& label, Role role, Eigen::Vector3d lo, Eigen::Vector3d hi,
          std::optional<double> existence = std::nullopt) {
  Node n = test::box_node(id, label, role, lo, hi);
  n.existence = existence;
  return n;
}

Edge edge(NodeId child, NodeId parent, double posterior = 1.0, EdgeKind kind = EdgeKind::Part) {
  Edge e;
  e.child_id = child;
  e.parent_id = parent;
  e.kind = kind;
  e.posterior = posterior;
  e.status = posterior >= 0.5 ? EdgeStatus::Confirmed : EdgeStatus::Provisional;
  return e;
}

// A cabinet (1) with two drawers (2, 4) and three handles (3 on drawer 2; 5
// and 7 on drawer 4); a kettle (6) with a knob (10); a switch (8) controlling
// a lamp (9) by a remote edge.
SceneGraph truth_graph() {
  SceneGraph g;
  g.scene.name = "truth";
  g.nodes = {node(1, "cabinet", Role::Object, {0, 0, 0}, {1, 1, 1}),
             node(2, "drawer", Role::Carrier, {0, 0, 0.6}, {1, 0.1, 0.9}),
             node(3, "handle", Role::Unit, {0.4, -0.1, 0.7}, {0.6, -0.05, 0.8}),
             node(4, "drawer", Role::Carrier, {0, 0, 0.1}, {1, 0.1, 0.4}),
             node(5, "handle", Role::Unit, {0.1, -0.1, 0.2}, {0.3, -0.05, 0.3}),
             node(7, "handle", Role::Unit, {0.7, -0.1, 0.2}, {0.9, -0.05, 0.3}),
             node(6, "kettle", Role::Object, {3, 3, 0}, {3.3, 3.3, 0.3}),
             node(10, "knob", Role::Unit, {3.1, 3.1, 0.3}, {3.2, 3.2, 0.35}),
             node(8, "light switch", Role::Unit, {5, 0, 1}, {5.1, 0.05, 1.1}),
             node(9, "lamp", Role::Object, {6, 6, 0}, {6.5, 6.5, 1.5})};
  g.edges = {edge(2, 1), edge(4, 1), edge(3, 2), edge(5, 4), edge(7, 4), edge(10, 6),
             edge(8, 9, 1.0, EdgeKind::Remote)};
  return g;
}

TEST(AnswerCalibration, QueriesComeFromTheGroundTruthLabels) {
  const std::vector<AnswerQuery> q = answer_queries(truth_graph());
  ASSERT_EQ(q.size(), 4u);
  EXPECT_EQ(q[0].shape, "C <- O");
  EXPECT_EQ(q[0].text, "\"drawer\" <- \"cabinet\"");
  EXPECT_EQ(q[0].chains, (std::vector<std::vector<NodeId>>{{2, 1}, {4, 1}}));
  EXPECT_EQ(q[1].shape, "U <- C <- O");
  EXPECT_EQ(q[1].text, "\"handle\" <- \"drawer\" <- \"cabinet\"");
  EXPECT_EQ(q[1].chains, (std::vector<std::vector<NodeId>>{{3, 2, 1}, {5, 4, 1}, {7, 4, 1}}));
  // A remote edge is a link too (`<-` follows both kinds); multi-word labels are quoted.
  EXPECT_EQ(q[2].text, "\"knob\" <- \"kettle\"");
  EXPECT_EQ(q[3].shape, "U <- O");
  EXPECT_EQ(q[3].text, "\"light switch\" <- \"lamp\"");
  EXPECT_EQ(q[3].chains, (std::vector<std::vector<NodeId>>{{8, 9}}));
}

TEST(AnswerCalibration, ALabelWithAQuoteIsEscaped) {
  SceneGraph g;
  g.nodes = {node(1, "say \"hi\" box", Role::Object, {0, 0, 0}, {1, 1, 1}),
             node(2, "a\\b", Role::Carrier, {0, 0, 0}, {1, 1, 1})};
  g.edges = {edge(2, 1)};
  const std::vector<AnswerQuery> q = answer_queries(g);
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(q[0].text, "\"a\\\\b\" <- \"say \\\"hi\\\" box\"");
}

TEST(AnswerCalibration, ARowIsRightWhenItsWholeChainIsMatchedToAGroundTruthChain) {
  const AnswerQuery q = answer_queries(truth_graph())[1];  // handle <- drawer <- cabinet
  const std::unordered_map<NodeId, NodeId> truth_of = {{11, 1}, {12, 2}, {13, 3}, {14, 4}, {18, 7}};
  EXPECT_TRUE(answer_row_right(q, {13, 12, 11}, truth_of));
  EXPECT_FALSE(answer_row_right(q, {18, 12, 11}, truth_of));  // handle 7 is on drawer 4, not 2
  EXPECT_FALSE(answer_row_right(q, {16, 14, 11}, truth_of));  // 16 is matched to nothing
  EXPECT_FALSE(answer_row_right(q, {13, 12}, truth_of));      // a chain of another length
}

// The prediction: every node where its ground truth is (so the match is the
// obvious one), with P(exists) and edge posteriors chosen to make the rows'
// probabilities easy to compute.
SceneGraph predicted_graph() {
  SceneGraph g;
  g.scene.name = "pred";
  g.nodes = {node(11, "cabinet", Role::Object, {0, 0, 0}, {1, 1, 1}, 0.9),
             node(12, "drawer", Role::Carrier, {0, 0, 0.6}, {1, 0.1, 0.9}, 0.8),
             node(13, "handle", Role::Unit, {0.4, -0.1, 0.7}, {0.6, -0.05, 0.8}, 0.6),
             node(14, "drawer", Role::Carrier, {0, 0, 0.1}, {1, 0.1, 0.4}, 1.0),
             // Handle 5, seen too little: tentative.
             node(15, "handle", Role::Unit, {0.1, -0.1, 0.2}, {0.3, -0.05, 0.3}, 0.2),
             // A handle where there is none.
             node(16, "handle", Role::Unit, {8, 8, 8}, {8.1, 8.1, 8.1}, 0.7),
             // Handle 7, hung from the wrong drawer.
             node(18, "handle", Role::Unit, {0.7, -0.1, 0.2}, {0.9, -0.05, 0.3}, 1.0)};
  g.nodes[4].tentative = true;
  g.edges = {edge(12, 11, 0.95), edge(14, 11, 0.85), edge(13, 12, 0.7), edge(15, 14, 0.5), edge(16, 14, 0.9),
             edge(18, 12, 0.6)};
  return g;
}

TEST(AnswerCalibration, SamplesAndReliabilityOfACraftedSceneByHand) {
  test::TempDir tmp;
  const std::string db = tmp.path("answers.fsg");
  const SceneGraph truth = truth_graph();
  {
    Store s = Store::open(db, OpenOptions{OpenOptions::Mode::Create});
    s.write_scene_graph(predicted_graph());
  }
  Store store = Store::open(db, OpenOptions{OpenOptions::Mode::ReadOnly});
  const SceneGraph predicted = store.read_scene_graph(store.scenes().front().id, false);
  EvalSettings settings;
  settings.include_tentative = true;
  const EvalReport matching = evaluate(predicted, truth, LabelSimilarity::shared(), settings);

  const ql::Database d = ql::Database::open(db);
  ASSERT_TRUE(d.ok()) << d.error();
  ql::Connection c = d.connect();
  const AnswerSamples s = answer_samples(c, "pred", truth, matching);
  EXPECT_EQ(s.queries, 4u);
  EXPECT_TRUE(s.errors.empty());
  // Rows by query (C <- O first), best first; probability = edge posteriors x P(exists) of the chain.
  const std::vector<std::pair<double, bool>> want = {
      {0.85 * 1.0 * 0.9, true},               // drawer 14 <- cabinet
      {0.95 * 0.8 * 0.9, true},               // drawer 12 <- cabinet
      {0.9 * 0.85 * 0.7 * 1.0 * 0.9, false},  // the handle where there is none
      {0.6 * 0.95 * 1.0 * 0.8 * 0.9, false},  // handle 7 under the wrong drawer
      {0.7 * 0.95 * 0.6 * 0.8 * 0.9, true},   // handle 3, right
      {0.5 * 0.85 * 0.2 * 1.0 * 0.9, true}};  // handle 5: tentative, a row all the same
  ASSERT_EQ(s.rows.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(s.rows[i].probability, want[i].first, 1e-12) << "row " << i;
    EXPECT_EQ(s.rows[i].outcome, want[i].second) << "row " << i;
  }
  EXPECT_EQ(s.by_shape.at("C <- O").size(), 2u);
  EXPECT_EQ(s.by_shape.at("U <- C <- O").size(), 4u);
  EXPECT_EQ(s.by_shape.count("U <- O"), 0u);  // no knob, switch or lamp was found: no row

  // Bins: [0, 0.1) 0.0765 right; [0.2, 0.3) 0.28728 right; [0.4, 0.5) 0.4104 and
  // 0.48195 both wrong; [0.6, 0.7) 0.684 right; [0.7, 0.8) 0.765 right.
  const Reliability r = reliability(s.rows);
  EXPECT_EQ(r.bins[0].count, 1u);
  EXPECT_EQ(r.bins[2].count, 1u);
  EXPECT_EQ(r.bins[4].count, 2u);
  EXPECT_NEAR(r.bins[4].mean_probability, (0.48195 + 0.4104) / 2, 1e-12);
  EXPECT_DOUBLE_EQ(r.bins[4].observed_fraction, 0.0);
  EXPECT_EQ(r.bins[6].count, 1u);
  EXPECT_EQ(r.bins[7].count, 1u);
  // (0.9235 + 0.71272 + 2 x 0.446175 + 0.316 + 0.235) / 6
  EXPECT_NEAR(r.expected_calibration_error, 3.07957 / 6, 1e-12);
  EXPECT_NEAR(r.observed_fraction, 4.0 / 6, 1e-12);

  // The default options (tentative nodes left out) would lose the right row of
  // handle 5; the definition keeps it, as it keeps rows below any --min-p cut.
  ql::QueryOptions o;
  o.scene = "pred";
  EXPECT_EQ(c.execute("\"handle\" <- \"drawer\" <- \"cabinet\"", o).rows().size(), 3u);
}

// The query library applies the scene's answer map (the config its ingest
// stored) to rows of chains, not to a single term's rows.
TEST(AnswerMap, TheStoredMapAppliesToChainRowsOnly) {
  test::TempDir tmp;
  const std::string db = tmp.path("mapped.fsg");
  SceneGraph g = predicted_graph();
  g.scene.config_json =
      R"({"engine": {"calibration": {"version": 2, "name": "halve", "answers": {"x": [0, 1], "y": [0, 0.5]}}}})";
  {
    Store s = Store::open(db, OpenOptions{OpenOptions::Mode::Create});
    s.write_scene_graph(g);
  }
  const ql::Database d = ql::Database::open(db);
  ql::Connection c = d.connect();
  ql::QueryOptions o;
  o.include_tentative = true;
  o.min_p = 0.0;
  const ql::Result chain = c.execute("\"handle\" <- \"drawer\" <- \"cabinet\"", o);
  ASSERT_TRUE(chain.ok()) << chain.error();
  ASSERT_EQ(chain.rows().size(), 4u);
  // The product's order stands, each probability halved; confidence is not a probability: unchanged.
  EXPECT_EQ(chain.rows()[0].id, 16);
  EXPECT_NEAR(chain.rows()[0].probability, 0.5 * 0.9 * 0.85 * 0.7 * 1.0 * 0.9, 1e-12);
  EXPECT_NEAR(chain.rows()[0].confidence, 0.9 * 0.85, 1e-12);
  EXPECT_EQ(chain.rows()[3].id, 15);
  EXPECT_NEAR(chain.rows()[3].probability, 0.5 * 0.5 * 0.85 * 0.2 * 1.0 * 0.9, 1e-12);
  // A single term: its node's P(exists) (already calibrated by the ingest) x label score.
  const ql::Result one = c.execute("cabinet", o);
  ASSERT_EQ(one.rows().size(), 1u);
  EXPECT_DOUBLE_EQ(one.rows()[0].probability, 0.9);
  // Near misses are chains too: mapped. (The cut at 0.95 leaves drawer 12's 0.95 edge only.)
  const ql::Result strict = c.execute("drawer <-[p >= 0.9] cabinet", o);
  ASSERT_EQ(strict.rows().size(), 1u);
  EXPECT_NEAR(strict.rows()[0].probability, 0.5 * 0.95 * 0.8 * 0.9, 1e-12);
  ASSERT_EQ(strict.near_misses().size(), 1u);
  EXPECT_NEAR(strict.near_misses()[0].probability, 0.5 * 0.85 * 1.0 * 0.9, 1e-12);
}

TEST(AnswerMap, ABrokenStoredMapIsAnErrorNamingTheScene) {
  test::TempDir tmp;
  const std::string db = tmp.path("broken.fsg");
  SceneGraph g = predicted_graph();
  g.scene.config_json = R"({"engine": {"calibration": {"version": 2, "name": "x", "answers": {"x": [0.5, 0.4], "y": [0, 1]}}}})";
  {
    Store s = Store::open(db, OpenOptions{OpenOptions::Mode::Create});
    s.write_scene_graph(g);
  }
  const ql::Database d = ql::Database::open(db);
  ql::Connection c = d.connect();
  const ql::Result r = c.execute("handle <- drawer");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "scene 'pred': the scene's engine config: engine.calibration.answers: x[1] 0.4 is not above x[0] 0.5");
}

}  // namespace
}  // namespace fsg::eval
