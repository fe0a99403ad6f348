#include "engine/edge_remote_targets.h"

namespace fsg {

std::vector<SoleTarget> sole_remote_targets(const std::vector<const MapNode*>& units,
                                            const std::map<NodeId, const MapNode*>& objects,
                                            const InteractabilityMap& map) {
  std::vector<SoleTarget> out;
  for (const MapNode* u : units) {
    if (!u || u->role != Role::Unit || map.remote_relation(u->label).empty()) continue;
    NodeId only = kNoNode;
    int count = 0;
    for (const auto& [id, o] : objects)
      if (o && id != u->id && map.remote_allows(o->label, u->label) && ++count == 1) only = id;
    if (count == 1) out.push_back({u->id, only});
  }
  return out;
}

}  // namespace fsg
