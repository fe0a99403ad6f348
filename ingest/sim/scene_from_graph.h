// A simulator scene from a real functional graph (`fsg synth --from-graph`):
// each node's axis-aligned box becomes a box primitive, its edges the
// hierarchy, and seeded camera keyframes walk through the room looking at
// its objects. The rendered scene's ground truth is the graph (moved so the
// room starts at the origin; units pushed out of their parent's face so that
// they can be seen; docs/simulator.md, "Real layouts").
#pragma once

#include "engine/graph.h"
#include "ingest/sim/sim_scene.h"

#include <cstdint>

namespace fsg::sim {

// Throws std::invalid_argument when the graph has no nodes.
SimScene scene_from_graph(const SceneGraph& graph, std::uint64_t seed);

}  // namespace fsg::sim
