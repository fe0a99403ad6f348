#include "engine/edge_posterior.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fsg {
namespace {

TEST(EdgePosterior, LogOddsSums) {
  EdgePosterior e;
  for (int i = 0; i < 3; ++i) e.observe(7, 0.9);
  e.observe(8, 0.2);
  ASSERT_EQ(e.candidates().size(), 2u);
  EXPECT_NEAR(e.candidates()[0].log_odds, 3 * std::log(9.0), 1e-12);  // 6.5916737
  EXPECT_NEAR(e.candidates()[1].log_odds, std::log(0.25), 1e-12);     // -1.3862944
  EXPECT_EQ(e.candidates()[0].observations, 3);
}

TEST(EdgePosterior, NullParentAndDecision) {
  EdgeConfig c;
  EdgePosterior e;
  e.observe(7, 0.9);
  e.update(c);
  ASSERT_EQ(e.candidates().size(), 2u);  // 7 and the null parent
  EXPECT_EQ(e.candidates()[1].parent, kNoNode);
  double total = 0;
  for (const auto& k : e.candidates()) total += k.z;
  EXPECT_NEAR(total, 1.0, 1e-14);
  auto d = e.decide(c, false);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->parent, 7);
  EXPECT_NEAR(d->decision, std::log(9.0) + e.candidates()[0].log_z, 1e-12);
  EXPECT_FALSE(d->provisional);
  // Only negative evidence: the null wins, the edge is provisional.
  EdgePosterior w;
  w.observe(7, 0.3);
  w.update(c);
  d = w.decide(c, false);
  ASSERT_TRUE(d);
  EXPECT_TRUE(d->provisional);
  EXPECT_GT(w.candidates()[1].z, w.candidates()[0].z);
}

TEST(EdgePosterior, SmoothedDecisionResistsTheFlipThatCountsMake) {
  // Three frames of strong evidence for A, then four frames of weak evidence for B.
  EdgeConfig c;
  EdgePosterior e;
  const NodeId A = 1, B = 2;
  std::vector<NodeId> by_lambda, by_count;
  for (int t = 0; t < 7; ++t) {
    e.observe(t < 3 ? A : B, t < 3 ? 0.9 : 0.55);
    e.update(c);
    by_lambda.push_back(e.decide(c, false)->parent);
    by_count.push_back(e.decide(c, true)->parent);
  }
  EXPECT_EQ(by_lambda, (std::vector<NodeId>{A, A, A, A, A, A, A}));
  // Counts: 3-1, 3-2, 3-3 (tie broken by L: A), then B has 4 > 3.
  EXPECT_EQ(by_count, (std::vector<NodeId>{A, A, A, A, A, A, B}));
  // L_A = 3 logit(0.9) = 6.59 vs L_B = 4 logit(0.55) = 0.80.
  EXPECT_NEAR(e.candidates()[1].log_odds, 4 * std::log(0.55 / 0.45), 1e-12);
}

TEST(EdgePosterior, NoGoCountCountsTopOnePairsNotPairObservations) {
  // Three frames see both parents, B scoring higher; one frame sees only A.
  EdgeConfig c;
  EdgePosterior e;
  const NodeId A = 1, B = 2;
  for (int t = 0; t < 3; ++t) {
    e.observe_frame({{A, 0.6}, {B, 0.9}});
    e.update(c);
  }
  e.observe_frame({{A, 0.55}});
  e.update(c);
  const CandidateState& a = e.candidates()[0];
  const CandidateState& b = e.candidates()[1];
  EXPECT_EQ(a.observations, 4);
  EXPECT_EQ(b.observations, 3);
  EXPECT_EQ(a.top1, 1);  // only the frame without B
  EXPECT_EQ(b.top1, 3);
  EXPECT_EQ(e.decide(c, true)->parent, B);   // top-1 count 3 vs 1 (pair counts would pick A, 4 vs 3)
  EXPECT_EQ(e.decide(c, false)->parent, B);  // L_B = 3 logit(0.9) = 6.59 vs L_A = 3 logit(0.6) + logit(0.55) = 1.42
  EXPECT_NEAR(a.log_odds, 3 * std::log(0.6 / 0.4) + std::log(0.55 / 0.45), 1e-12);
}

TEST(EdgePosterior, ExactTiesGoToTheBetterObservedParent) {
  // Neutral evidence (s_2D = 0.5, logit 0) for both: L ties, z up to rounding.
  EdgeConfig c;
  EdgePosterior e;
  const NodeId A = 1, B = 2;
  e.observe_frame({{A, 0.5}, {B, 0.5}});
  e.update(c);
  for (int t = 0; t < 2; ++t) {
    e.observe_frame({{B, 0.5}});
    e.update(c);
  }
  ASSERT_NEAR(e.candidates()[0].decision(), e.candidates()[1].decision(), 1e-12);
  EXPECT_EQ(e.decide(c, false)->parent, B);  // 3 observations against 1 (the lower id would pick A)
}

TEST(EdgePosterior, TemporalSmoothingDampsASuddenSwitch) {
  // With z_prev concentrated on A, equal evidence for A and B leaves A ahead in z.
  EdgeConfig c;
  c.null_parent = false;
  EdgePosterior e;
  for (int t = 0; t < 5; ++t) {
    e.observe(1, 0.8);
    e.update(c);
  }
  e.observe(2, 0.8);
  for (int t = 0; t < 4; ++t) e.observe(2, 0.8);  // B catches up to the same L
  e.update(c);
  EXPECT_NEAR(e.candidates()[0].log_odds, e.candidates()[1].log_odds, 1e-12);
  EXPECT_GT(e.candidates()[0].z, e.candidates()[1].z);  // the smoothing term keeps A
  EXPECT_EQ(e.decide(c, false)->parent, 1);
  EXPECT_TRUE(e.decide(c, false)->provisional == (e.candidates()[0].decision() - e.candidates()[1].decision() < 0.05));
}

// Pinned values for both solvers, computed independently (mpmath, 40 digits:
// z_o = W(exp(L_o + p_o - 1 + nu)) with nu the root of sum z = 1 for the
// paper's objective; z ∝ exp(L / (λ_H + λ_T)) max(p, 1e-6)^(λ_T / (λ_H + λ_T))
// with λ_H = 0.1, λ_T = 0.05 for the KL variant). The default config must be
// the paper's solver: switching it to KL changes every number below.
//
// A is seen at s = 0.7 (L = logit 0.7 = 0.847297860387), then B at s = 0.8
// (L = logit 0.8 = 1.386294361120); the null parent has L = 0.
struct Pinned {
  double z1_a, z1_null;           // after frame 1: [A, null]
  double z2_a, z2_b, z2_null;     // after frame 2: [A, B, null]
  double decision_a, decision_b;  // Λ = L + log z after frame 2
};

void expect_pinned(EdgeSolver solver, const Pinned& want, NodeId winner) {
  EdgeConfig c;
  c.solver = solver;
  EdgePosterior e;
  const NodeId A = 1, B = 2;
  e.observe(A, 0.7);
  e.update(c);
  ASSERT_EQ(e.candidates().size(), 2u);
  EXPECT_NEAR(e.candidates()[0].z, want.z1_a, 1e-12);
  EXPECT_NEAR(e.candidates()[1].z, want.z1_null, 1e-12);
  e.observe(B, 0.8);
  e.update(c);
  ASSERT_EQ(e.candidates().size(), 3u);
  ASSERT_EQ(e.candidates()[1].parent, B);
  EXPECT_NEAR(e.candidates()[0].z, want.z2_a, 1e-12);
  EXPECT_NEAR(e.candidates()[1].z, want.z2_b, 1e-12);
  EXPECT_NEAR(e.candidates()[2].z, want.z2_null, 1e-12);
  EXPECT_NEAR(e.candidates()[0].decision(), want.decision_a, 1e-12);
  EXPECT_NEAR(e.candidates()[1].decision(), want.decision_b, 1e-12);
  const auto d = e.decide(c, false);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->parent, winner);
  EXPECT_NEAR(d->z, winner == A ? want.z2_a : want.z2_b, 1e-12);
  EXPECT_FALSE(d->provisional);  // L > 0, margin over the runner-up > 0.05, the null loses
}

TEST(EdgePosterior, PaperSolverIsTheDefaultAndPinnedByHand) {
  EXPECT_EQ(EdgeConfig{}.solver, EdgeSolver::EntropyQuadratic);
  // The quadratic smoothing term is weak: the stronger new evidence wins (B).
  expect_pinned(EdgeConfig{}.solver,
                {0.6387270998744719, 0.3612729001255281, 0.42587077862096181, 0.3968124335900501,
                 0.17731678778898809, -0.0063214549119184713, 0.46200279170989534},
                2);
}

TEST(EdgePosterior, KlSolverPinnedByHandDecidesDifferently) {
  // z_prev enters as p^(1/3) with B's floored at 1e-6: the history keeps A.
  expect_pinned(EdgeSolver::KLClosedForm,
                {0.99649010260497257, 0.0035098973950274315, 0.73286685184060079, 0.26674039442738513,
                 0.00039275373201408071, 0.53650661855238897, 0.064814962026961572},
                1);
}

TEST(EdgePosterior, OneObservationAgainstTheNullParent) {
  // L = (ln 9, 0), p = (0, 0): log z + z = L - 1 + nu.
  EdgeConfig c;
  EdgePosterior e;
  e.observe(7, 0.9);
  e.update(c);
  EXPECT_NEAR(e.candidates()[0].z, 0.82462190154340117, 1e-12);
  EXPECT_NEAR(e.candidates()[1].z, 0.17537809845659883, 1e-12);
  EXPECT_NEAR(e.decide(c, false)->decision, 2.004394278477175, 1e-12);
  c.solver = EdgeSolver::KLClosedForm;
  EdgePosterior k;
  k.observe(7, 0.9);
  k.update(c);
  EXPECT_NEAR(k.candidates()[0].z, 0.99999956510633491, 1e-12);
  EXPECT_NEAR(k.decide(c, false)->decision, 2.1972241424424597, 1e-12);
}

}  // namespace
}  // namespace fsg
