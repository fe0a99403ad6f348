// The words for a node's candidate-parent distribution, one text for every
// place that prints it (`fsg show`, the REPL's `show`): what the distribution
// is over (objects: stage 3 decides which object a part belongs to), the
// carrier decision beside it (stage 4 may put the part on a carrier of that
// object: the parent the node actually has), and a legend of the numbers.
// docs/cli.md ("Reading `fsg show`") says the same for readers of the viewer.
#pragma once

#include "engine/graph.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fsg {

struct CandidateTextLookup {
  std::function<std::optional<Node>(NodeId)> node;         // a node of the scene, if there
  std::function<std::vector<Edge>(NodeId)> parent_edges;  // its parent edges
};

// "#3 oven (object)", "#7" for a node the lookup lacks, "(no object)" for the null parent.
std::string candidate_node_name(NodeId id, const CandidateTextLookup& lookup);

// The node's part parent: its most probable part edge (else its most probable
// edge of any kind; nullptr without parents). Ties: the lower parent id.
const Edge* main_parent_edge(const std::vector<Edge>& parent_edges);

// The candidate the method chooses: the highest decision (L + log z); ties: the lower parent id.
const Candidate* chosen_candidate(const std::vector<Candidate>& candidates);

// The section, each line starting with `indent`:
//   candidate objects (stage 3: which object it is part of; calibrated z, summing to at most 1):
//     #3 oven (object)  z=0.911  L=2.462  decision=2.369   seen in 7 frames  chosen
//     (no object)       z=0.089  L=0.000  decision=-2.421  seen in 0 frames
//   carrier decision (stage 4): #13 oven control panel (carrier), a carrier of the chosen object, is its parent
//     z: ...  L: ...  decision: ...  (candidate_legend())
std::string candidate_section(const std::vector<Candidate>& candidates,
                              const std::vector<Edge>& parent_edges, const CandidateTextLookup& lookup,
                              const std::string& indent);

// The legend's lines (without indentation), also for the parents' p=.
const std::vector<std::string>& candidate_legend();

}  // namespace fsg
