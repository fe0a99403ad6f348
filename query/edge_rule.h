// Which edges a link of a chain follows (docs/query-language.md, "Chains"):
// the default rule and the edge filters. Used by the executor's walks, by
// frames (part children) and by the binder (modifiers the graph supplies).
#pragma once

#include "query/ast.h"
#include "storage/store.h"

namespace fsg::ql {

// Default edge rule: part or remote edges that are confirmed or have posterior >= this.
constexpr double kDefaultPosteriorThreshold = 0.5;
bool edge_passes(const Edge& e, const ast::EdgeFilter& f);

}  // namespace fsg::ql
