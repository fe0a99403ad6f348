// Python views of the graph model (engine/graph.h): fsg.Scene, fsg.Node,
// fsg.Edge, fsg.Candidate, fsg.CandidateSnapshot, fsg.Observation,
// fsg.Graph. A Node is its stored row; its points, colours, candidate parents,
// history, edges and observations are read from the store on first access,
// so iterating a scene copies no geometry unless asked.
#pragma once

#include "engine/graph.h"
#include "python/src/database.h"

#include <pybind11/pybind11.h>

#include <optional>
#include <vector>

namespace fsg::py {

struct NodeHandle {
  Node node;
  DatabasePtr db;
  std::optional<PointCloud> cloud;  // set once loaded (empty cloud when the node has none)

  const PointCloud& points();
};
using NodePtr = std::shared_ptr<NodeHandle>;

struct Graph {
  Scene scene;
  std::vector<NodePtr> nodes;
  std::vector<Edge> edges;
  std::vector<Candidate> candidates;
};

// Node.to_dict(): the node's stored row as plain Python values.
pybind11::dict node_dict(const Node& n);

void register_model(pybind11::module_& m);

}  // namespace fsg::py
