// Executor: runs a bound chain against a scene snapshot and the store's
// spatial indexes, following the planner's choices, and produces ranked rows
// plus a trace (for `explain`) of what each step looked at and kept.
#pragma once

#include "fsg/query.h"
#include "query/binder.h"
#include "query/planner.h"
#include "query/positions.h"

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace fsg::ql {

// Per-scene state a connection keeps between queries.
struct SceneContext {
  SceneData data;
  LabelScoreCache labels;
  std::unordered_map<Index, OrdinalFrame> frames;  // parent frames (ordinals, left/right of)
};

struct ExecutionResult {
  std::vector<Row> rows;         // ranked: confidence (high first), then id
  std::vector<std::string> trace;  // explain lines
  std::string note;              // why the result is empty ("" otherwise)
};

// The ceilings of one statement (QueryLimits), shared by its sub-queries.
// Each throws QueryError of kind Limit naming the ceiling it hit.
class QueryBudget {
 public:
  explicit QueryBudget(const QueryLimits& limits);
  void spend(double units);      // box tests and hops; the clock is read every 2^16 units
  void hold(std::size_t bytes);  // intermediate results kept until the statement ends
  std::size_t held() const { return held_; }

 private:
  QueryLimits limits_;
  std::chrono::steady_clock::time_point deadline_;
  double work_{0}, next_clock_check_{0};
  std::size_t held_{0};
};

// Runs `chain` (already bound against ctx.data). Throws QueryError (kind
// Limit) when the statement reaches one of `limits`. Only the first
// `with_paths` ranked rows get their path (count: none; --limit N: N).
ExecutionResult execute_chain(const Store& store, SceneContext& ctx, const BoundChain& chain,
                              const QueryLimits& limits = {}, std::size_t with_paths = SIZE_MAX);

// The frame of a node as a parent (cameras, part children, scene centroid).
const OrdinalFrame& node_frame(SceneContext& ctx, Index node);

// Default edge rule: part or remote edges that are confirmed or have posterior >= this.
constexpr double kDefaultPosteriorThreshold = 0.5;
bool edge_passes(const Edge& e, const ast::EdgeFilter& f);

Row make_row(const SceneData& s, Index node);

}  // namespace fsg::ql
