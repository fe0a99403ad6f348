// The paper's retrieval protocol on box scenes, with exact label matching
// (the suite's detector speaks the ground-truth vocabulary, up to its label
// swaps): a GT node is hit by a predicted node with overlapping 3D boxes
// (IoU > 0) and the same label, one-to-one by Hungarian matching that
// maximises hits first, then IoU. A GT triplet (child, relation, parent) is
// hit when both endpoints are matched, the predicted graph has the edge
// between their matches, and the relation text is equal.
#pragma once

#include "bench/quality/noisy_suite.h"
#include "engine/graph.h"
#include "engine/interactability.h"

namespace fsg::quality {

struct Counts {
  int hit{0}, total{0};
  void add(bool h) { ++total; hit += h; }
  double pct() const { return total ? 100.0 * hit / total : 0.0; }
  Counts& operator+=(const Counts& o) { hit += o.hit; total += o.total; return *this; }
};

struct Recall {
  Counts objects, carriers, units, tabletop_nodes, nodes;
  Counts hierarchical, tabletop_triplets, triplets;
  Recall& operator+=(const Recall& o);
};

Recall evaluate(const SuiteScene& scene, const std::vector<Node>& nodes, const std::vector<Edge>& edges,
                const InteractabilityMap& map);

}  // namespace fsg::quality
