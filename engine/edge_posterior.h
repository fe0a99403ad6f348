// Stage 3: one fine node's candidate-parent distribution over time.
// Evidence L(o <- f) = Σ logit(s_2D) over the frames the pair was observed;
// z is re-solved over the simplex at each frame the child has evidence;
// decision Λ = L + log z, edge = argmax Λ over the real parents (ties, up to
// rounding: more observations, then lower id).
// The null parent (ref) is candidate kNoNode with L = 0; the edge is
// provisional when the null wins, L <= 0 or the margin to the runner-up
// (null included) is below provisional_margin.
#pragma once

#include "engine/config.h"
#include "engine/graph.h"

#include <functional>
#include <optional>
#include <vector>

namespace fsg {

struct CandidateState {
  NodeId parent{kNoNode};
  double log_odds{0.0};
  std::int64_t observations{0};  // frames the pair was observed in
  std::int64_t top1{0};          // ... in which it was the child's best-scoring pair (No-GO-Count)
  double z{0.0};
  double log_z{0.0};
  double decision() const { return log_odds + log_z; }
};

struct EdgeDecision {
  NodeId parent{kNoNode};
  double log_odds{0.0};
  double z{0.0};
  double decision{0.0};
  bool provisional{true};
};

class EdgePosterior {
 public:
  // Adds one frame's evidence: every (parent, s2d) pair observed for this
  // child in the frame (s2d in (0, 1)); the highest s2d (ties: first) is the
  // frame's top-1 observation.
  void observe_frame(const std::vector<std::pair<NodeId, double>>& pairs);
  void observe(NodeId parent, double s2d) { observe_frame({{parent, s2d}}); }
  // Solves the distribution with the configured solver (z_prev = the last z).
  void update(const EdgeConfig& config);
  // The chosen parent; empty when there is no real candidate. `by_count` is
  // the No-GO-Count ablation: the paper's "Top-1 2D observation count" (most
  // frames as the best-scoring pair; ties by larger L, then lower id).
  // `eligible` (when given) filters the real parents considered.
  std::optional<EdgeDecision> decide(const EdgeConfig& config, bool by_count,
                                     const std::function<bool(NodeId)>& eligible = {}) const;

  // Reconciliation merged this child with `other`: the union of the
  // candidates with L, observation and top-1 counts added, z_prev the mean of
  // the two distributions weighted by their pair observations, then one
  // solve (so the evidence is summed, not restarted).
  void absorb_child(const EdgePosterior& other, const EdgeConfig& config);
  // Reconciliation merged candidate parent `from` into `to`: one candidate
  // with L, counts and z added (z stays a distribution; no re-solve).
  // Returns false when `from` was no candidate.
  bool merge_parent(NodeId from, NodeId to);
  bool has_candidate(NodeId parent) const;

  const std::vector<CandidateState>& candidates() const { return candidates_; }
  std::vector<CandidateState>& mutable_candidates() { return candidates_; }
  bool empty() const { return candidates_.empty(); }

 private:
  std::vector<CandidateState> candidates_;  // real parents first in insertion order; null kept last
  CandidateState* find(NodeId parent);
  CandidateState& find_or_add(NodeId parent);
};

}  // namespace fsg
