// Mapper: duplicate reconciliation (docs/method.md, "Reconciliation").
#include "engine/mapper.h"
#include "engine/fragment_absorption.h"
#include "engine/stopwatch.h"

#include <algorithm>
#include <tuple>

namespace fsg {

int Mapper::reconcile_all() {
  if (!config_.reconcile.enabled) return 0;
  std::set<NodeId> all;
  for (const MapNode& v : nodes_)
    if (v.alive()) all.insert(v.id);
  touched_.clear();
  return reconcile(all, last_frame_);
}

// Rounds until nothing merges: each round compares the `todo` nodes with
// their neighbours, orders the passing pairs (strongest containment first,
// then ids) and merges them greedily, each node at most once per round; the
// survivors are the next round's todo.
int Mapper::reconcile(const std::set<NodeId>& todo_in, FrameIndex frame) {
  const auto t0 = Clock::now();
  const ReconcileConfig& rc = config_.reconcile;
  const auto J = [this](const std::string& a, const std::string& b) { return similarity(a, b); };
  std::set<NodeId> todo = todo_in;
  int merged = 0;
  while (!todo.empty()) {
    // Children that took a node as their best-scoring parent in some frame.
    std::map<NodeId, std::set<NodeId>> best_of;
    if (rc.fragments)
      for (const auto& [child, p] : posteriors_)
        for (const CandidateState& c : p.candidates())
          if (c.parent != kNoNode && c.top1 > 0) best_of[c.parent].insert(child);
    std::set<std::pair<NodeId, NodeId>> seen;
    std::vector<MergeCandidate> passing;
    for (NodeId a : todo) {
      const MapNode* va = node(a);
      if (!va || !va->alive()) continue;
      for (NodeId b : hash_.near(va->box, rc.neighbour_margin)) {
        if (b == a) continue;
        const MapNode& vb = nodes_[static_cast<std::size_t>(b - 1)];
        if (!vb.alive() || (vb.role != va->role && (vb.role == Role::Object || va->role == Role::Object))) continue;
        const auto key = std::minmax(a, b);
        if (!seen.insert(key).second) continue;
        const MergeEvidence e = merge_evidence(*node(key.first), *node(key.second), J, rc);
        if (e.merge) passing.push_back({e.containment + e.reverse, key.first, key.second});
        else if (rc.fragments && fragments_of_one_thing(*node(key.first), *node(key.second), e, best_of))
          passing.push_back({0.0, key.first, key.second});
        else if (fragment_inside(*node(key.first), *node(key.second), e, J, rc))
          passing.push_back({0.0, key.first, key.second});
      }
    }
    order_merge_candidates(passing);
    std::set<NodeId> used, next;
    for (const MergeCandidate& p : passing) {
      if (used.count(p.a) || used.count(p.b)) continue;
      used.insert(p.a);
      used.insert(p.b);
      const MapNode& a = *node(p.a);
      const MapNode& b = *node(p.b);
      const bool keep_a = first_survives(a, b);  // more observations, then the lower id
      const NodeId keep = keep_a ? p.a : p.b, gone = keep_a ? p.b : p.a;
      merge_nodes(keep, gone, frame);
      next.insert(keep);
      ++merged;
    }
    todo = std::move(next);
  }
  times_.reconciliation += seconds_since(t0);
  return merged;
}

// Two pieces of one large thing seen piecewise (a cabinet run, a table): the
// geometric tests fail because each node holds a different part, but they
// were never seen in one frame, their labels agree, they lie next to each
// other, and a child took each of them as its best parent in some frame.
bool Mapper::fragments_of_one_thing(const MapNode& a, const MapNode& b, const MergeEvidence& e,
                                    const std::map<NodeId, std::set<NodeId>>& best_of) const {
  const ReconcileConfig& rc = config_.reconcile;
  if (!e.same_role || e.covisible || e.nested || e.label < rc.min_label_similarity || a.role == Role::Unit) return false;
  const auto ca = best_of.find(a.id), cb = best_of.find(b.id);
  if (ca == best_of.end() || cb == best_of.end()) return false;
  bool shared = false;
  for (NodeId c : ca->second) shared |= cb->second.count(c) > 0;
  if (!shared) return false;
  const Eigen::Vector3d gap =
      (a.box.min - b.box.max).cwiseMax(b.box.min - a.box.max).cwiseMax(Eigen::Vector3d::Zero());
  const double diagonal = std::max((a.box.max - a.box.min).norm(), (b.box.max - b.box.min).norm());
  return gap.norm() <= std::max(rc.fragment_gap, rc.fragment_gap_share * diagonal);
}

void Mapper::merge_nodes(NodeId keep, NodeId gone, FrameIndex frame) {
  MapNode& k = nodes_[static_cast<std::size_t>(keep - 1)];
  MapNode& g = nodes_[static_cast<std::size_t>(gone - 1)];
  const bool sightings = views_of_one_thing(
      k, g, [this](const std::string& a, const std::string& b) { return similarity(a, b); }, config_.reconcile);
  absorb(k, g, config_.fusion, sightings);
  relabel(k);
  hash_.erase(gone);
  hash_.set(keep, k.box);
  // Its own candidate-parent distributions join the survivor's.
  std::set<NodeId> changed;
  for (auto* posteriors : {&posteriors_, &remote_posteriors_}) {
    const auto it = posteriors->find(gone);
    if (it == posteriors->end()) continue;
    const auto kt = posteriors->find(keep);
    if (kt == posteriors->end()) (*posteriors)[keep] = std::move(it->second);
    else kt->second.absorb_child(it->second, config_.edges);
    posteriors->erase(gone);
    if (posteriors == &posteriors_) changed.insert(keep);
  }
  // As a candidate parent of other children.
  for (auto& [child, p] : posteriors_)
    if (p.merge_parent(gone, keep)) changed.insert(child);
  for (auto& [child, p] : remote_posteriors_) p.merge_parent(gone, keep);
  // 2D containment support and the 2D-Hierarchy decisions.
  std::map<std::pair<NodeId, NodeId>, std::int64_t> moved;
  for (auto it = support_.begin(); it != support_.end();) {
    if (it->first.first != gone && it->first.second != gone) {
      ++it;
      continue;
    }
    const NodeId c = it->first.first == gone ? keep : it->first.first;
    const NodeId u = it->first.second == gone ? keep : it->first.second;
    moved[{c, u}] += it->second;
    it = support_.erase(it);
  }
  for (const auto& [key, count] : moved) support_[key] += count;
  if (const auto it = carrier_2d_.find(gone); it != carrier_2d_.end()) {
    carrier_2d_.try_emplace(keep, it->second);
    carrier_2d_.erase(it);
  }
  for (auto& [u, c] : carrier_2d_)
    if (c == gone) c = keep;
  for (NodeId child : changed) snapshot_history(child, frame);
  const NodeMerge m{gone, keep, frame};
  merges_.push_back(m);
  delta_.merges.push_back(m);
  delta_.nodes.insert(keep);
  delta_.nodes.insert(gone);
  delta_.existence.insert(keep);
}

}  // namespace fsg
