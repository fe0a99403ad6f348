// An in-memory snapshot of one scene, read once per connection: nodes by id,
// parent/child adjacency, a label index (distinct labels -> nodes), and the
// per-scene constants the executor needs. Spatial look-ups go to the store's
// R*Tree and k-d tree; their answers are re-tested on these boxes.
#pragma once

#include "storage/centroid_index.h"
#include "storage/store.h"

#include <memory>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace fsg::ql {

using Index = std::uint32_t;  // position of a node in SceneData::nodes

struct SceneData {
  Scene scene;
  std::vector<Node> nodes;                 // sorted by id
  std::unordered_map<NodeId, Index> by_id;
  std::unordered_map<std::string, Index> by_external_id;
  std::vector<Edge> edges;
  std::vector<std::vector<std::uint32_t>> parent_edges;  // per node: indexes into edges (node is the child)
  std::vector<std::vector<std::uint32_t>> child_edges;   // per node: indexes into edges (node is the parent)
  std::vector<std::string> labels;                       // distinct labels
  std::vector<std::vector<Index>> label_nodes;           // per distinct label
  std::vector<std::uint32_t> label_of;                   // per node: its label's index
  std::vector<double> best_parent_posterior;             // per node: max posterior of its parent edges (0: none)
  // Per node that has them: its label votes (the store's, schema version 5),
  // read by the label score of a term its label does not match (binder.h).
  std::unordered_map<Index, LabelVotes> label_votes;
  double max_box_radius{0.0};  // the largest box_radius (query/spatial.h) of a node
  double median_half_diagonal{0.0};
  Box3 bounds;                                            // union of the node boxes
  std::unordered_map<Index, std::vector<Eigen::Vector3d>> cameras;  // per node: camera positions that observed it
  mutable std::shared_ptr<const CentroidIndex> kd;

  // A k-d tree over this snapshot's centroids (the store's CentroidIndex
  // class, built once, lazily): radius probes without a round trip to SQLite.
  // Its "ids" are node positions (Index), not store ids.
  const CentroidIndex& kd_tree() const;

  static SceneData load(const Store& store, const Scene& scene);  // scene_data_load.cpp
  // The same from parts already in memory (tests, the fuzzer).
  static SceneData build(const Scene& scene, std::vector<Node> nodes, std::vector<Edge> edges,
                         const std::vector<Observation>& observations,
                         const std::vector<std::pair<NodeId, LabelVotes>>& label_votes = {});
  const Node* find(NodeId id) const;
  Index index_of(NodeId id) const { return by_id.at(id); }
};

}  // namespace fsg::ql
