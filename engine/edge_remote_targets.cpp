#include "engine/edge_remote_targets.h"

#include <algorithm>

namespace fsg {

namespace {

// Share of the smaller box's volume inside the other (0 for an empty box).
double nested_share(const Box3& a, const Box3& b) {
  const double smaller = std::min(a.volume(), b.volume());
  const Box3 i = intersection(a, b);
  return smaller > 0 && !i.is_empty() ? i.volume() / smaller : 0.0;
}

}  // namespace

std::vector<SoleTarget> sole_remote_targets(const std::vector<const MapNode*>& units,
                                            const std::map<NodeId, const MapNode*>& objects,
                                            const InteractabilityMap& map) {
  std::vector<SoleTarget> out;
  for (const MapNode* u : units) {
    if (!u || u->role != Role::Unit || map.remote_relation(u->label).empty()) continue;
    std::vector<const MapNode*> targets;
    for (const auto& [id, o] : objects)
      if (o && id != u->id && map.remote_allows(o->label, u->label)) targets.push_back(o);
    if (targets.empty()) continue;
    // The most observed first (then the lower id): it stands for the nodes
    // that lie mostly inside it or it inside them (a second node of one TV's
    // lower edge is the same TV), which are not a second target.
    std::stable_sort(targets.begin(), targets.end(),
                     [](const MapNode* a, const MapNode* b) { return a->observations > b->observations; });
    bool sole = true;
    for (std::size_t i = 1; i < targets.size() && sole; ++i)
      sole = nested_share(targets[0]->box, targets[i]->box) >= kNestedTargetShare;
    if (sole) out.push_back({u->id, targets[0]->id});
  }
  return out;
}

}  // namespace fsg
