// Which edges a link of a chain follows (docs/query-language.md, "Chains"):
// the default rule and the edge filters. Used by the executor's walks, by
// frames (part children) and by the binder (modifiers the graph supplies).
#pragma once

#include "query/ast.h"
#include "storage/store.h"

#include <string>

namespace fsg::ql {

// Default edge rule: part or remote edges that are confirmed or have posterior >= this.
// A statement's QueryOptions::min_p replaces it for the links it walks.
constexpr double kDefaultPosteriorThreshold = 0.5;
// Near-misses (chains just below the cut) follow edges down to this posterior.
constexpr double kNearMissPosteriorFloor = 0.1;

bool edge_passes(const Edge& e, const ast::EdgeFilter& f, double threshold = kDefaultPosteriorThreshold);
// The same filter with its posterior cut lowered to `floor` (the default
// rule's threshold and `[p >= X]` / `[p > X]`; kinds and statuses still hold).
bool edge_passes_relaxed(const Edge& e, const ast::EdgeFilter& f, double floor = kNearMissPosteriorFloor);
// The cut an edge missed, for people: "p >= 0.5" (default rule) or the filter's text.
std::string edge_cut_text(const ast::EdgeFilter& f, double threshold);

}  // namespace fsg::ql
