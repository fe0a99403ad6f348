// The paper's retrieval protocol (method.md, "Evaluation protocol"): a stored
// scene graph against a ground-truth graph. Pure: two SceneGraphs in, counts out.
#pragma once

#include "engine/graph.h"

#include <string>
#include <utility>
#include <vector>

namespace fsg {
class LabelSimilarity;
}

namespace fsg::eval {

struct EvalSettings {
  std::size_t node_top_k{3};          // node label hit: GT label in the top k of the GT vocabulary ...
  double node_threshold{0.75};        // ... or similarity > this
  std::size_t triplet_top_k{5};       // triplet endpoints and relation
  double triplet_threshold{0.70};
  double tabletop_extent{0.45};       // metres: an object this small (largest box side) is a tabletop object
  bool confirmed_edges_only{false};   // predicted edges: only status confirmed (default: all stored edges)
  // Tentative predicted nodes (low P(exists), docs/method.md) are left out,
  // as queries leave them out, unless this is set.
  bool include_tentative{false};
};

struct Recall {
  std::size_t hits{0};
  std::size_t total{0};
  double percent() const { return total ? 100.0 * static_cast<double>(hits) / static_cast<double>(total) : 0.0; }
};

struct EvalReport {
  // Node recall by GT role, tabletop and overall.
  Recall objects, carriers, units, tabletop_nodes, nodes_overall;
  // Triplet recall: hierarchical (C <- U of an O <- C <- U chain), tabletop, overall.
  Recall hierarchical, tabletop_triplets, triplets_overall;
  // Diagnostics the paper does not report.
  std::size_t predicted_nodes{0};
  std::size_t false_nodes{0};        // predicted nodes matched to no GT node
  std::size_t tentative_nodes{0};    // tentative predicted nodes (counted as predictions only with include_tentative)
  // 1 - false / predicted, in percent (100 with no prediction).
  double node_precision() const {
    return predicted_nodes ? 100.0 * (1.0 - double(false_nodes) / double(predicted_nodes)) : 100.0;
  }
  std::size_t predicted_triplets{0};
  std::size_t matched_units{0};      // GT units (with a GT parent) matched to a predicted node
  std::size_t wrong_parent_units{0}; // ... whose predicted parent is not the match of the GT parent
  // GT edges whose matched child has the matched parent as a parent: the
  // node-matching view of triplets (one predicted node per GT node, the
  // Hungarian match), where a duplicate cannot help and costs the edge when
  // it, not the node carrying the edge, wins the match.
  Recall matched_triplets;
  double wrong_parent_rate() const {
    return matched_units ? static_cast<double>(wrong_parent_units) / static_cast<double>(matched_units) : 0.0;
  }
  std::vector<std::pair<NodeId, NodeId>> node_matches;  // (GT node, predicted node)
  // Per GT edge (ground_truth.edges order): hit by the triplet protocol.
  std::vector<char> triplet_hits;
  std::string label_similarity;     // names the measure used for labels
  std::string relation_similarity;  // and for relation texts (relation_similarity.h)
};

// A node is "tabletop" when its part-root (following part edges to the top)
// is an object whose box's largest side is at most `tabletop_extent`.
std::vector<char> tabletop_flags(const SceneGraph& g, double tabletop_extent);

// Micro-average over scenes (the paper's protocol): adds one scene's hits,
// totals and diagnostics into `total`; node_matches are not kept.
void accumulate(EvalReport& total, const EvalReport& scene);

// Predicted nodes that are not Active (merged into others) are left out, with
// their edges, and so are tentative ones unless settings.include_tentative.
EvalReport evaluate(const SceneGraph& predicted, const SceneGraph& ground_truth, const LabelSimilarity& labels,
                    const EvalSettings& settings = {});

}  // namespace fsg::eval
