#include "engine/edge_posterior.h"

#include "engine/simplex_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsg {

CandidateState* EdgePosterior::find(NodeId parent) {
  for (auto& c : candidates_)
    if (c.parent == parent) return &c;
  return nullptr;
}

CandidateState& EdgePosterior::find_or_add(NodeId parent) {
  if (CandidateState* c = find(parent)) return *c;
  CandidateState fresh;
  fresh.parent = parent;
  fresh.log_z = -std::numeric_limits<double>::infinity();
  // Keep the null parent last.
  auto pos = candidates_.end();
  if (!candidates_.empty() && candidates_.back().parent == kNoNode) pos = candidates_.end() - 1;
  return *candidates_.insert(pos, fresh);
}

void EdgePosterior::observe_frame(const std::vector<std::pair<NodeId, double>>& pairs) {
  const std::pair<NodeId, double>* best = nullptr;
  for (const auto& pair : pairs) {
    CandidateState& c = find_or_add(pair.first);
    c.log_odds += logit(pair.second);
    c.observations += 1;
    if (!best || pair.second > best->second) best = &pair;
  }
  if (best) find(best->first)->top1 += 1;
}

void EdgePosterior::update(const EdgeConfig& config) {
  if (candidates_.empty()) return;
  if (config.null_parent && candidates_.back().parent != kNoNode) {
    CandidateState null;
    null.parent = kNoNode;
    candidates_.push_back(null);
  }
  std::vector<double> L, p;
  for (const auto& c : candidates_) {
    L.push_back(c.log_odds);
    p.push_back(c.z);
  }
  const SimplexSolution s = config.solver == EdgeSolver::KLClosedForm
                                ? solve_kl(L, p, config.lambda_h, config.lambda_t, config.kl_floor)
                                : solve_entropy_quadratic(L, p);
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    candidates_[i].z = s.z[i];
    candidates_[i].log_z = s.log_z[i];
  }
}

bool EdgePosterior::has_candidate(NodeId parent) const {
  for (const auto& c : candidates_)
    if (c.parent == parent) return true;
  return false;
}

void EdgePosterior::absorb_child(const EdgePosterior& other, const EdgeConfig& config) {
  double na = 0, nb = 0;
  for (const auto& c : candidates_) na += double(c.observations);
  for (const auto& c : other.candidates_) nb += double(c.observations);
  const double wa = na + nb > 0 ? na / (na + nb) : 0.5, wb = 1.0 - wa;
  for (auto& c : candidates_) c.z *= wa;
  for (const auto& o : other.candidates_) {
    CandidateState* c = find(o.parent);
    if (!c) {
      if (o.parent == kNoNode) {
        candidates_.push_back(o);
        c = &candidates_.back();
        c->z = 0;
      } else {
        c = &find_or_add(o.parent);
      }
      c->log_odds = 0;
      c->observations = 0;
      c->top1 = 0;
    }
    c->log_odds += o.log_odds;
    c->observations += o.observations;
    c->top1 += o.top1;
    c->z += wb * o.z;
  }
  update(config);
}

bool EdgePosterior::merge_parent(NodeId from, NodeId to) {
  CandidateState* f = find(from);
  if (!f || from == to) return false;
  CandidateState* t = find(to);
  if (!t) {
    f->parent = to;
    return true;
  }
  t->log_odds += f->log_odds;
  t->observations += f->observations;
  t->top1 += f->top1;
  t->z += f->z;
  // log(z_t + z_f), in log space so that underflowed z keep their order.
  const double hi = std::max(t->log_z, f->log_z), lo = std::min(t->log_z, f->log_z);
  t->log_z = std::isfinite(lo) ? hi + std::log1p(std::exp(lo - hi)) : hi;
  candidates_.erase(candidates_.begin() + (f - candidates_.data()));
  return true;
}

std::optional<EdgeDecision> EdgePosterior::decide(const EdgeConfig& config, bool by_count,
                                                  const std::function<bool(NodeId)>& eligible) const {
  const CandidateState* best = nullptr;
  for (const auto& c : candidates_) {
    if (c.parent == kNoNode || (eligible && !eligible(c.parent))) continue;
    if (!best) { best = &c; continue; }
    bool better;
    if (by_count) {
      better = c.top1 != best->top1             ? c.top1 > best->top1
               : c.log_odds != best->log_odds      ? c.log_odds > best->log_odds
                                                   : c.parent < best->parent;
    } else {
      // Ties (all evidence neutral, s_2D = 0.5; equal up to rounding in the
      // solver) go to the better-observed parent.
      const double a = c.decision(), b = best->decision();
      const bool tie = std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a) + std::abs(b));
      better = !tie                                     ? a > b
               : c.observations != best->observations ? c.observations > best->observations
                                                      : c.parent < best->parent;
    }
    if (better) best = &c;
  }
  if (!best) return std::nullopt;
  EdgeDecision d;
  d.parent = best->parent;
  d.log_odds = best->log_odds;
  d.z = best->z;
  d.decision = best->decision();
  double runner_up = -std::numeric_limits<double>::infinity();
  bool null_wins = false;
  for (const auto& c : candidates_) {
    if (&c == best) continue;
    runner_up = std::max(runner_up, c.decision());
    if (c.parent == kNoNode && c.decision() > best->decision()) null_wins = true;
  }
  d.provisional = null_wins || best->log_odds <= 0.0 ||
                  (!by_count && best->decision() - runner_up < config.provisional_margin);
  return d;
}

}  // namespace fsg
