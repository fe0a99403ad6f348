// Executor: runs a bound chain against a scene snapshot and the store's
// spatial indexes, following the planner's choices, and produces ranked rows
// plus a trace (for `explain`) of what each step looked at and kept.
#pragma once

#include "fsg/query.h"
#include "query/binder.h"
#include "query/edge_rule.h"
#include "query/planner.h"
#include "query/positions.h"

#include <atomic>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace fsg::ql {

// Per-scene state a connection keeps between queries.
struct SceneContext {
  SceneData data;
  bool include_tentative{false};  // this statement's QueryOptions::include_tentative
  LabelScoreCache labels;
  std::unordered_map<Index, OrdinalFrame> frames;      // parent frames (ordinals, left/right of)
  std::unordered_map<Index, OrdinalFrame> approaches;  // approach frames of rows (query/approach.h)
};

struct ExecutionResult {
  std::vector<Row> rows;         // ranked: confidence (high first), then id
  std::vector<std::string> trace;  // explain lines
  std::string note;              // why the result is empty ("" otherwise)
};

// Runs `chain` (already bound against ctx.data). Throws QueryError on
// resource limits (the work budget: a query may not test more than ~10^8 pairs),
// and QueryError of kind Interrupted soon after `*stop` becomes true.
ExecutionResult execute_chain(const Store& store, SceneContext& ctx, const BoundChain& chain,
                              const std::atomic<bool>* stop = nullptr);

// The frame of a node as a parent (cameras, part children, reference view).
const OrdinalFrame& node_frame(SceneContext& ctx, Index node);

// The node's part children over edges of the default rule (what fronts are made of).
std::vector<Index> part_children(const SceneData& s, Index node);


Row make_row(const SceneData& s, Index node);

}  // namespace fsg::ql
