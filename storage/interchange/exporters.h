// Exports for looking at a graph in common tools: Graphviz DOT (hierarchy) and
// PLY (node points coloured by role).
#pragma once

#include "engine/graph.h"

#include <string>

namespace fsg {

// A top-down picture (dot_export.cpp): each object a cluster with its parts;
// objects, carriers and units as differently shaped boxes; part edges solid,
// remote edges dashed; provisional edges grey. Edges are drawn parent -> child.
// Clusters are packed in rows so the rendering is about 1.6 times as wide as tall.
std::string export_dot(const SceneGraph& graph);

// ASCII PLY of every node's points (or, for nodes without points, the corners
// of its oriented box, else of its box), coloured by role: objects blue, carriers green, units red.
std::string export_ply(const SceneGraph& graph);

}  // namespace fsg
