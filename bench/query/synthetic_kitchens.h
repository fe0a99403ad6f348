// The query benchmarks' synthetic scene (bench_query, bench_python_query):
// a grid of 2 m x 2 m kitchen cells of 11 nodes each.
#pragma once

#include "engine/graph.h"

#include <cstdint>

namespace fsg::bench {

// One 2 m x 2 m cell: a cabinet (4 stacked drawers, each with a handle), a
// chair and a lamp = 11 nodes; every 200th cell has a kettle 30 cm in front
// of its cabinet. About `target_nodes` nodes in all.
SceneGraph synthetic_kitchens(std::int64_t target_nodes);

}  // namespace fsg::bench
