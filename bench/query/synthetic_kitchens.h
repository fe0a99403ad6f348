// The query benchmarks' synthetic scene (bench_query, bench_python_query):
// a grid of 2 m x 2 m kitchen cells of 11 nodes each.
#pragma once

#include "engine/graph.h"

#include <cstdint>

namespace fsg::bench {

// One 2 m x 2 m cell: a cabinet (4 stacked drawers, each with a handle), a
// chair and a lamp = 11 nodes; every 200th cell has a kettle 30 cm in front
// of its cabinet. About `target_nodes` nodes in all. With fixed_kettles > 0,
// exactly that many cells (spread over the grid) have a kettle instead, so the
// answers of a query about kettles stay the same in number as N grows.
SceneGraph synthetic_kitchens(std::int64_t target_nodes, std::int64_t fixed_kettles = 0);

}  // namespace fsg::bench
