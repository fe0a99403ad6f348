// Answers that know what they do not know (issue 21; docs/query-language.md,
// "Probability, alternatives and near-misses"): the answer probability on a
// hand-built graph (exact numbers), near-misses below the edge cut and
// --min-p, runner-up parents, a position selector that flips under centroid
// uncertainty, and the seed-7 simulated kitchen.
#include "tests/test_support.h"

#include "fsg/query.h"
#include "storage/store.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace {

using fsg::test::quoted;
using fsg::test::run_fsg;

fsg::Node node(fsg::NodeId id, const std::string& label, fsg::Role role, Eigen::Vector3d lo, Eigen::Vector3d hi,
               std::optional<double> existence = std::nullopt) {
  fsg::Node n = fsg::test::box_node(id, label, role, lo, hi);
  n.external_id = label + "-" + std::to_string(id);
  n.existence = existence;
  return n;
}

fsg::Edge edge(fsg::NodeId child, fsg::NodeId parent, double posterior, fsg::EdgeStatus status) {
  fsg::Edge e;
  e.child_id = child;
  e.parent_id = parent;
  e.posterior = posterior;
  e.status = status;
  return e;
}

fsg::Candidate candidate(fsg::NodeId child, fsg::NodeId parent, double z) {
  fsg::Candidate c;
  c.child_id = child;
  c.parent_id = parent;
  c.probability = z;
  return c;
}

std::string write_db(const fsg::test::TempDir& tmp, const fsg::SceneGraph& g, const std::string& name) {
  const std::string db = tmp.path(name + ".fsg");
  fsg::Store s = fsg::Store::open(db, fsg::OpenOptions{fsg::OpenOptions::Mode::Create});
  s.write_scene_graph(g);
  return db;
}

fsg::ql::Result ask(const std::string& db, const std::string& q, fsg::ql::QueryOptions o = {}) {
  const fsg::ql::Database d = fsg::ql::Database::open(db);
  EXPECT_TRUE(d.ok()) << d.error();
  fsg::ql::Connection c = d.connect();
  fsg::ql::Result r = c.execute(q, o);
  EXPECT_TRUE(r.ok()) << r.error();
  return r;
}

// A cabinet (exists 0.9) with a top drawer (0.8, at z 0.7) and a bottom one
// (exists 1, z 0.3); the top drawer's knob (0.6) hangs from it at 0.31
// (provisional), the bottom drawer's at 0.9. The drawers' edges: 0.7 and 0.95.
fsg::SceneGraph cabinet_scene() {
  fsg::SceneGraph g;
  g.scene.name = "hand";
  g.nodes = {node(1, "cabinet", fsg::Role::Object, {0, 0, 0}, {0.6, 0.5, 1.0}, 0.9),
             node(2, "drawer", fsg::Role::Carrier, {0.05, -0.02, 0.6}, {0.55, 0.02, 0.8}, 0.8),
             node(3, "drawer", fsg::Role::Carrier, {0.05, -0.02, 0.2}, {0.55, 0.02, 0.4}, 1.0),
             node(4, "knob", fsg::Role::Unit, {0.28, -0.05, 0.68}, {0.32, -0.02, 0.72}, 0.6),
             node(5, "knob", fsg::Role::Unit, {0.28, -0.05, 0.28}, {0.32, -0.02, 0.32}, 1.0)};
  g.edges = {edge(2, 1, 0.7, fsg::EdgeStatus::Confirmed), edge(3, 1, 0.95, fsg::EdgeStatus::Confirmed),
             edge(4, 2, 0.31, fsg::EdgeStatus::Provisional), edge(5, 3, 0.9, fsg::EdgeStatus::Confirmed)};
  return g;
}

TEST(AnswerProbability, IsConfidenceTimesTheExistenceOfEveryNodeOnThePath) {
  fsg::test::TempDir tmp;
  const std::string db = write_db(tmp, cabinet_scene(), "p");
  const fsg::ql::Result r = ask(db, "knob <- drawer <- cabinet");
  ASSERT_EQ(r.rows().size(), 1u);  // the 0.31 edge is below the default cut
  const fsg::ql::Row& row = r.rows()[0];
  EXPECT_EQ(row.id, 5);
  // Labels identical (score 1): confidence = 0.9 x 0.95; probability adds
  // P(exists) of knob 5 (1), drawer 3 (1) and the cabinet (0.9).
  EXPECT_DOUBLE_EQ(row.confidence, 0.9 * 0.95);
  EXPECT_DOUBLE_EQ(row.probability, 0.9 * 0.95 * 1.0 * 1.0 * 0.9);
  // With the cut at 0.3 the top knob answers too: 0.31 x 0.7 x (0.6 x 0.8 x 0.9).
  fsg::ql::QueryOptions o;
  o.min_p = 0.3;
  const fsg::ql::Result low = ask(db, "knob <- drawer <- cabinet", o);
  ASSERT_EQ(low.rows().size(), 2u);
  EXPECT_EQ(low.rows()[1].id, 4);
  EXPECT_DOUBLE_EQ(low.rows()[1].confidence, 0.31 * 0.7);
  EXPECT_DOUBLE_EQ(low.rows()[1].probability, 0.31 * 0.7 * 0.6 * 0.8 * 0.9);
}

TEST(AnswerProbability, RowsRankByProbabilityNotConfidence) {
  fsg::test::TempDir tmp;
  fsg::SceneGraph g;
  g.scene.name = "rank";
  // Knob 1 has the better edge (0.9) but exists at 0.5: 0.45 < knob 2's 0.8 x 1.
  g.nodes = {node(1, "knob", fsg::Role::Unit, {0, 0, 0}, {0.1, 0.1, 0.1}, 0.5),
             node(2, "knob", fsg::Role::Unit, {1, 0, 0}, {1.1, 0.1, 0.1}, 1.0),
             node(3, "panel", fsg::Role::Carrier, {0, 0, 0}, {1.2, 0.2, 0.2})};
  g.edges = {edge(1, 3, 0.9, fsg::EdgeStatus::Confirmed), edge(2, 3, 0.8, fsg::EdgeStatus::Confirmed)};
  const fsg::ql::Result r = ask(write_db(tmp, g, "r"), "knob <- panel");
  ASSERT_EQ(r.rows().size(), 2u);
  EXPECT_EQ(r.rows()[0].id, 2);
  EXPECT_DOUBLE_EQ(r.rows()[0].probability, 0.8);
  EXPECT_DOUBLE_EQ(r.rows()[1].probability, 0.45);
  EXPECT_DOUBLE_EQ(r.rows()[1].confidence, 0.9);
}

TEST(NearMisses, AnEmptyAnswerNamesTheChainBelowTheCut) {
  fsg::test::TempDir tmp;
  const std::string db = write_db(tmp, cabinet_scene(), "n");
  const fsg::ql::Result r = ask(db, "knob <- drawer[top] <- cabinet");
  EXPECT_TRUE(r.rows().empty());
  EXPECT_EQ(r.note(), "no 'knob' is linked (<-) to the 1 'drawer[top]' candidate(s)");
  ASSERT_EQ(r.near_misses().size(), 1u);
  const fsg::ql::Row& m = r.near_misses()[0];
  EXPECT_EQ(m.id, 4);
  EXPECT_EQ(m.reason, "1 edge below p >= 0.5: knob #4 <-0.31 drawer #2");
  EXPECT_DOUBLE_EQ(m.probability, 0.31 * 0.7 * 0.6 * 0.8 * 0.9);
  // --min-p is the knob for that cut: at 0.3 the knob is the answer.
  const auto cli = run_fsg("query " + quoted(db) + " 'knob <- drawer[top] <- cabinet' --min-p 0.3 --json");
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  const nlohmann::json j = nlohmann::json::parse(cli.out);
  ASSERT_EQ(j["rows"].size(), 1u);
  EXPECT_EQ(j["rows"][0]["id"], 4);
  EXPECT_DOUBLE_EQ(j["rows"][0]["probability"].get<double>(), 0.31 * 0.7 * 0.6 * 0.8 * 0.9);
  // The table says it, and so does the JSON.
  const auto table = run_fsg("query " + quoted(db) + " 'knob <- drawer[top] <- cabinet'");
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_EQ(table.out,
            "(0 rows)\nnote: no 'knob' is linked (<-) to the 1 'drawer[top]' candidate(s)\n"
            "near miss: knob #4 p=0.094: 1 edge below p >= 0.5: knob #4 <-0.31 drawer #2\n");
  const auto json = run_fsg("query " + quoted(db) + " 'knob <- drawer[top] <- cabinet' --json");
  const nlohmann::json jm = nlohmann::json::parse(json.out)["near_misses"];
  ASSERT_EQ(jm.size(), 1u);
  EXPECT_EQ(jm[0]["reason"], "1 edge below p >= 0.5: knob #4 <-0.31 drawer #2");
  EXPECT_EQ(jm[0]["path"].size(), 3u);
  const auto bad = run_fsg("query " + quoted(db) + " knob --min-p 1.5");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, "fsg query: --min-p must be in [0, 1], got '1.5'\n");
}

TEST(NearMisses, TheReplSettingMovesTheCut) {
  fsg::test::TempDir tmp;
  const std::string db = write_db(tmp, cabinet_scene(), "repl");
  const auto r = run_fsg("repl " + quoted(db), "count knob <- drawer[top]\n.min-p 0.3\ncount knob <- drawer[top]\n.min-p\n.min-p x\n");
  EXPECT_EQ(r.out,
            "0\nnote: no 'drawer[top]' is linked (<-) to the 2 'knob' candidate(s)\n"
            "near miss: knob #4 p=0.149: 1 edge below p >= 0.5: knob #4 <-0.31 drawer #2\n1\nmin-p 0.3\n");
  EXPECT_NE(r.err.find(".min-p P: a probability in [0, 1], not 'x'"), std::string::npos) << r.err;
}

TEST(Alternatives, ARunnerUpParentWithinTheMarginIsAnAlternative) {
  fsg::test::TempDir tmp;
  fsg::SceneGraph g = cabinet_scene();
  g.nodes.push_back(node(6, "cabinet", fsg::Role::Object, {0.7, 0, 0}, {1.3, 0.5, 1.0}));
  // Drawer 3: cabinet 1 at 0.5, cabinet 6 at 0.35 (within 0.2), no parent 0.15.
  // Drawer 2: cabinet 1 at 0.7, cabinet 6 at 0.45 (0.25 apart: decided).
  g.edges[0].posterior = 0.7, g.edges[1].posterior = 0.5;
  g.candidates = {candidate(3, 1, 0.5), candidate(3, 6, 0.35), candidate(3, fsg::kNoNode, 0.15),
                  candidate(2, 1, 0.7), candidate(2, 6, 0.45)};
  const fsg::ql::Result r = ask(write_db(tmp, g, "a"), "drawer <- cabinet");
  ASSERT_EQ(r.rows().size(), 2u);
  const fsg::ql::Row& top = r.rows()[0];  // drawer 2: 0.7 x 0.8 x 0.9
  EXPECT_EQ(top.id, 2);
  EXPECT_EQ(top.reason, "");
  EXPECT_TRUE(top.alternatives.empty());
  const fsg::ql::Row& low = r.rows()[1];
  EXPECT_EQ(low.id, 3);
  EXPECT_EQ(low.reason, "runner-up parent of drawer #3: cabinet #6 (0.35 vs 0.50)");
  ASSERT_EQ(low.alternatives.size(), 1u);
  EXPECT_EQ(low.alternatives[0].kind, "parent");
  EXPECT_EQ(low.alternatives[0].id, 6);
  EXPECT_DOUBLE_EQ(low.alternatives[0].probability, 0.35);
}

// Two drawers of one cabinet, the upper one `gap` metres higher, each box
// 20 cm tall, observed `seen` times (no stored points: the box's spread).
fsg::SceneGraph two_drawers(double gap, std::int64_t seen) {
  fsg::SceneGraph g;
  g.scene.name = "flip";
  g.nodes = {node(1, "cabinet", fsg::Role::Object, {0, 0, 0}, {0.6, 0.5, 1.2}),
             node(2, "drawer", fsg::Role::Carrier, {0.05, -0.02, 0.3}, {0.55, 0.02, 0.5}),
             node(3, "drawer", fsg::Role::Carrier, {0.05, -0.02, 0.3 + gap}, {0.55, 0.02, 0.5 + gap})};
  for (std::size_t k = 1; k < 3; ++k) g.nodes[k].observation_count = seen;
  g.edges = {edge(2, 1, 0.9, fsg::EdgeStatus::Confirmed), edge(3, 1, 0.9, fsg::EdgeStatus::Confirmed)};
  return g;
}

TEST(Alternatives, TopFlipsWhenTheHeightsDifferByLessThanTheirUncertainty) {
  fsg::test::TempDir tmp;
  // sigma of each centroid along up: 0.2 / sqrt(12) / sqrt(4) = 2.89 cm; of
  // the gap: 4.08 cm. 2 cm apart: P(swap) = Phi(-0.02 / 0.0408) = 0.31.
  const fsg::ql::Result close = ask(write_db(tmp, two_drawers(0.02, 4), "close"), "drawer[top] <- cabinet");
  ASSERT_EQ(close.rows().size(), 1u);
  const fsg::ql::Row& row = close.rows()[0];
  EXPECT_EQ(row.id, 3);
  EXPECT_EQ(row.reason,
            "position: drawer #2 may be [top] instead of drawer #3 (2.0 cm apart along up, uncertainty 4.1 cm; "
            "P(swap) 0.31)");
  ASSERT_EQ(row.alternatives.size(), 1u);
  EXPECT_EQ(row.alternatives[0].kind, "position");
  EXPECT_EQ(row.alternatives[0].id, 2);
  EXPECT_DOUBLE_EQ(row.alternatives[0].probability, 0.9);
  // Well separated (40 cm): no alternative.
  const fsg::ql::Result far = ask(write_db(tmp, two_drawers(0.4, 4), "far"), "drawer[top] <- cabinet");
  ASSERT_EQ(far.rows().size(), 1u);
  EXPECT_EQ(far.rows()[0].reason, "");
  EXPECT_TRUE(far.rows()[0].alternatives.empty());
  // The same 2 cm seen 400 times: sigma of the gap 0.41 cm, P(swap) ~ 1e-6.
  const fsg::ql::Result settled = ask(write_db(tmp, two_drawers(0.02, 400), "settled"), "drawer[top] <- cabinet");
  EXPECT_TRUE(settled.rows()[0].alternatives.empty());
  // Never observed (an imported graph): no measured uncertainty, no flip.
  const fsg::ql::Result imported = ask(write_db(tmp, two_drawers(0.02, 0), "imported"), "drawer[top] <- cabinet");
  EXPECT_TRUE(imported.rows()[0].alternatives.empty());
  // The table marks the row; explain says why.
  const auto table = run_fsg("query " + quoted(tmp.path("close.fsg")) + " 'drawer[top] <- cabinet' --width 0");
  EXPECT_NE(table.out.find("cabinet #1  (uncertain, 1 alternative)\n"), std::string::npos) << table.out;
  const auto plan = run_fsg("query " + quoted(tmp.path("close.fsg")) + " 'explain drawer[top] <- cabinet'");
  EXPECT_NE(plan.out.find("uncertain: drawer #3: position: drawer #2 may be [top]"), std::string::npos) << plan.out;
}

// The seed-7 kitchen (fsg synth kitchen --seed 7, 30 frames): the
// top drawer of the cabinet by the kettle was seen too little to exist
// (tentative), so `drawer[top]` answers the middle drawer; the near-miss
// names the true top drawer (gt.json: cabinet-1/drawer-1, z = 0.725).
TEST(NearMisses, SeedSevenKitchenNamesTheTrueTopDrawer) {
  fsg::test::TempDir tmp;
  const std::string seq = tmp.path("k7"), db = tmp.path("k7.fsg");
  ASSERT_EQ(run_fsg("synth " + quoted(seq) + " --scene kitchen --seed 7 --frames 30", "", 300).exit_code, 0);
  ASSERT_EQ(run_fsg("ingest " + quoted(db) + " " + quoted(seq) + " --quiet", "", 300).exit_code, 0);
  const nlohmann::json gt = nlohmann::json::parse(fsg::test::read_text(seq + "/gt.json"));
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();
  for (const auto& n : gt["scenes"][0]["nodes"])
    if (n["external_id"] == "cabinet-1/drawer-1")
      truth = {n["centroid"][0].get<double>(), n["centroid"][1].get<double>(), n["centroid"][2].get<double>()};
  ASSERT_GT(truth.norm(), 0);
  const fsg::ql::Result r = ask(db, "drawer[top] <- cabinet near kettle");
  std::vector<fsg::ql::Row> seen = r.rows();
  seen.insert(seen.end(), r.near_misses().begin(), r.near_misses().end());
  // The cabinet's drawers are 25 cm apart in height, so a node within 10 cm
  // of the truth is the top drawer. The fused centroid of a drawer seen in
  // part lies a few cm off the true one: 6 cm along the front in the clang
  // sanitizer build, whose simulated frames differ from gcc's in the last bits.
  bool named = false;
  for (const fsg::ql::Row& x : seen) named = named || (x.centroid - truth).norm() < 0.10;
  EXPECT_TRUE(named) << "the true top drawer is neither an answer nor a near miss";
}

}  // namespace

// The oven-knob-row case of the ambiguous suite, by hand: an oven (exists
// 0.9) whose detections said "stove" 3.0 and "oven" 2.0 (score-weighted), so
// its label is "stove"; its control panel (edge 0.8) holds a knob (edge 0.9).
// A cabinet was called "oven" once in ten (below the 25% bar).
fsg::SceneGraph stove_scene(bool with_votes) {
  fsg::SceneGraph g;
  g.scene.name = "stove";
  g.nodes = {node(1, "stove", fsg::Role::Object, {0, 0, 0}, {0.6, 0.6, 0.9}, 0.9),
             node(2, "control panel", fsg::Role::Carrier, {0.05, -0.02, 0.75}, {0.55, 0.02, 0.85}),
             node(3, "knob", fsg::Role::Unit, {0.1, -0.05, 0.78}, {0.14, -0.02, 0.82}),
             node(4, "cabinet", fsg::Role::Object, {1, 0, 0}, {1.6, 0.6, 0.9})};
  g.edges = {edge(2, 1, 0.8, fsg::EdgeStatus::Confirmed), edge(3, 2, 0.9, fsg::EdgeStatus::Confirmed)};
  if (with_votes) g.label_votes = {{1, {{"oven", 2.0}, {"stove", 3.0}}}, {4, {{"cabinet", 9.0}, {"oven", 1.0}}}};
  return g;
}

TEST(AnswerProbability, LabelVotesMatchATermTheTopLabelMisses) {
  fsg::test::TempDir tmp;
  // Without votes (a scene stored before them): "oven" matches nothing.
  const fsg::ql::Result before = ask(write_db(tmp, stove_scene(false), "old"), "knob <- \"control panel\" <- oven");
  EXPECT_TRUE(before.rows().empty());
  EXPECT_EQ(before.note(), "term 'oven' matched no node in scene 'stove'");
  const std::string db = write_db(tmp, stove_scene(true), "votes");
  const fsg::ql::Result r = ask(db, "knob <- \"control panel\" <- oven");
  ASSERT_EQ(r.rows().size(), 1u);
  const fsg::ql::Row& row = r.rows()[0];
  EXPECT_EQ(row.id, 3);
  // Label score of the oven term: 2 / (2 + 3) of the votes, "oven" matching
  // itself at 1: 0.4. Confidence 0.9 x 0.8 x 0.4; probability adds the
  // oven's P(exists) 0.9 (the others have none: 1).
  EXPECT_DOUBLE_EQ(row.confidence, 0.9 * 0.8 * 0.4);
  EXPECT_DOUBLE_EQ(row.probability, 0.9 * 0.8 * 0.4 * 0.9);
  EXPECT_EQ(row.reason, "label from votes: stove #1 was also seen as 'oven' (40% of its label votes match 'oven'; "
                        "label score 0.40)");
  // The path carries each term's label score: the knob and the panel match
  // their labels (1), the oven term the stove by its votes (0.4).
  ASSERT_EQ(row.path.size(), 3u);
  EXPECT_DOUBLE_EQ(row.path[0].label_score, 1.0);
  EXPECT_FALSE(row.path[0].label_from_votes);
  EXPECT_DOUBLE_EQ(row.path[1].label_score, 1.0);
  EXPECT_DOUBLE_EQ(row.path[2].label_score, 0.4);
  EXPECT_TRUE(row.path[2].label_from_votes);
  EXPECT_EQ(row.path[2].id, 1);
  // One term: P(exists) x label score; the cabinet's 10% is not a match.
  const fsg::ql::Result oven = ask(db, "oven");
  ASSERT_EQ(oven.rows().size(), 1u);
  EXPECT_EQ(oven.rows()[0].id, 1);
  EXPECT_DOUBLE_EQ(oven.rows()[0].probability, 0.9 * 0.4);
  // The top label's own match is as before (score 1, no reason), and the
  // exact form names labels, not votes.
  const fsg::ql::Result stove = ask(db, "stove");
  ASSERT_EQ(stove.rows().size(), 1u);
  EXPECT_DOUBLE_EQ(stove.rows()[0].probability, 0.9);
  EXPECT_EQ(stove.rows()[0].reason, "");
  ASSERT_EQ(stove.rows()[0].path.size(), 1u);
  EXPECT_DOUBLE_EQ(stove.rows()[0].path[0].label_score, 1.0);
  EXPECT_FALSE(stove.rows()[0].path[0].label_from_votes);
  EXPECT_TRUE(ask(db, "=\"oven\"").rows().empty());
}

TEST(AnswerProbability, LabelVotesBelowAQuarterAreNoMatch) {
  fsg::test::TempDir tmp;
  fsg::SceneGraph g = stove_scene(true);
  // 1 / (1 + 3.2) = 0.238 < 0.25: no match; 1 / (1 + 3) = 0.25: a match.
  g.label_votes = {{1, {{"oven", 1.0}, {"stove", 3.2}}}};
  EXPECT_TRUE(ask(write_db(tmp, g, "below"), "oven").rows().empty());
  g.label_votes = {{1, {{"oven", 1.0}, {"stove", 3.0}}}};
  const fsg::ql::Result at = ask(write_db(tmp, g, "at"), "oven");
  ASSERT_EQ(at.rows().size(), 1u);
  EXPECT_DOUBLE_EQ(at.rows()[0].probability, 0.9 * 0.25);
}
