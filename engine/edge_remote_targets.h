// Remote edges for a remote unit stage 3 left without one (edges.sole_remote_target;
// docs/method.md, stage 3). A remote is seldom in the frame with what it
// operates (a TV remote on the bed, the TV on the opposite wall), so the
// pairs of stage 1 never form; the map still says what the unit operates. When
// the map holds exactly one alive, not tentative object of a type the unit may
// operate, that object is its target: a room with one television is the room
// of that television's remote. With two or more (the lamps a switch could
// light) nothing tells them apart without a pair, and no edge is made. Target
// nodes that lie at least kNestedTargetShare of the smaller box's volume inside
// the most observed one count as that one thing (a duplicate node of a TV's
// lower edge); the most observed node is the target.
#pragma once

#include "engine/interactability.h"
#include "engine/node_fusion.h"

#include <map>
#include <vector>

namespace fsg {

constexpr double kNestedTargetShare = 0.5;

struct SoleTarget {
  NodeId unit{kNoNode};
  NodeId target{kNoNode};
};

// `units`: the remote units without a remote edge; `objects`: the objects that
// may be targets (alive, not tentative).
std::vector<SoleTarget> sole_remote_targets(const std::vector<const MapNode*>& units,
                                            const std::map<NodeId, const MapNode*>& objects,
                                            const InteractabilityMap& map);

}  // namespace fsg
