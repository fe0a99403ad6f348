// Planner: decides where a chain starts (the seed term) and how each term's
// candidates and each predicate are found: the label index, a node reference,
// a full scan, or spatial probes around the reference nodes through the
// store's R*Tree (box overlap) or k-d tree (centroid radius). Costs are in
// "box tests" with the constants below; docs/query-language.md explains them.
#pragma once

#include "query/binder.h"

#include <functional>
#include <string>

namespace fsg::ql {

enum class Access { NodeRef, LabelIndex, FullScan, RTreeProbe, KdTreeProbe };
const char* to_string(Access a);

// Cost model (relative units: one in-memory box test = 1).
constexpr double kRTreeProbeCost = 60.0;  // one SQLite R*Tree statement
constexpr double kKdProbeCost = 4.0;      // one radius search in the snapshot's k-d tree
constexpr std::size_t kBruteForceRefs = 16;  // predicates with at most this many references test them one by one

struct SeedChoice {
  int term{0};
  Access access{Access::LabelIndex};
  const BoundPredicate* probe{nullptr};  // RTreeProbe / KdTreeProbe: the predicate probed around
  double cost{0.0};
};

// `ref_size` gives the size of an (already evaluated) predicate reference.
SeedChoice choose_seed(const SceneData& scene, const BoundChain& chain,
                       const std::function<std::size_t(const BoundPredicate&)>& ref_size);

// Which index answers "nodes within reach of any of `refs` references" cheaper.
Access choose_probe_index(const SceneData& scene, ast::SpatialOp op, double distance, std::size_t refs,
                          double* cost = nullptr);

// Is `atom` a top-level conjunct of `expr` (so filtering by it first changes nothing)?
bool is_top_level_conjunct(const BoundExpr& expr, const BoundPredicate& atom);

}  // namespace fsg::ql
