// Executor: runs a bound chain against a scene snapshot and the store's
// spatial indexes, following the planner's choices, and produces ranked rows
// plus a trace (for `explain`) of what each step looked at and kept.
#pragma once

#include "fsg/query.h"
#include "query/binder.h"
#include "query/planner.h"
#include "query/positions.h"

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
  std::unordered_map<Index, OrdinalFrame> frames;  // parent frames (ordinals, left/right of)
};

struct ExecutionResult {
  std::vector<Row> rows;         // ranked: confidence (high first), then id
  std::vector<std::string> trace;  // explain lines
  std::string note;              // why the result is empty ("" otherwise)
};

// Runs `chain` (already bound against ctx.data). Throws QueryError on
// resource limits (the work budget: a query may not test more than ~10^8 pairs).
ExecutionResult execute_chain(const Store& store, SceneContext& ctx, const BoundChain& chain);

// The frame of a node as a parent (cameras, part children, scene centroid).
const OrdinalFrame& node_frame(SceneContext& ctx, Index node);

// Default edge rule: part or remote edges that are confirmed or have posterior >= this.
constexpr double kDefaultPosteriorThreshold = 0.5;
bool edge_passes(const Edge& e, const ast::EdgeFilter& f);

Row make_row(const SceneData& s, Index node);

}  // namespace fsg::ql
