// Executor: runs a bound chain against a scene snapshot and the store's
// spatial indexes, following the planner's choices, and produces ranked rows
// plus a trace (for `explain`) of what each step looked at and kept.
#pragma once

#include "engine/calibration.h"
#include "fsg/query.h"
#include "query/binder.h"
#include "query/edge_rule.h"
#include "query/planner.h"
#include "query/positions.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace fsg::ql {

// Per-scene state a connection keeps between queries.
struct SceneContext {
  SceneData data;
  bool include_tentative{false};  // this statement's QueryOptions::include_tentative
  std::string tentative_hint{"--tentative"};  // and its QueryOptions::tentative_hint
  double min_p{0.5};              // and its QueryOptions::min_p (the default rule's edge cut)
  LabelScoreCache labels;
  std::unordered_map<Index, OrdinalFrame> frames;      // parent frames (ordinals, left/right of)
  std::unordered_map<Index, OrdinalFrame> approaches;  // approach frames of rows (query/approach.h)
  std::unordered_map<Index, Eigen::Matrix3d> centroid_cov;  // position uncertainty (query/position_uncertainty.h)
  // The scene's answer map (engine/calibration.h, CalibrationConfig::answers,
  // from the config its ingest stored): applied to the answer probability of
  // rows of chains of two or more terms; the identity for imported graphs.
  CalibrationCurve answer_calibration;
  // Each child's candidate-parent distribution (read from the store on first use).
  std::optional<std::unordered_map<NodeId, std::vector<Candidate>>> candidates;
};

struct ExecutionResult {
  std::vector<Row> rows;         // ranked: confidence (high first), then id; or in the statement's order
  std::vector<std::string> trace;  // explain lines
  std::string note;              // why the result is empty ("" otherwise)
  // An empty or short answer: the chains just below the cut, best first
  // (each Row::reason says what missed); at most kNearMissMax.
  std::vector<Row> near_misses;
};

// Near-misses are looked for when an answer has fewer than kShortAnswer rows.
constexpr std::size_t kShortAnswer = 3;
constexpr std::size_t kNearMissMax = 3;
// A runner-up parent within this much posterior of the path's edge makes the row uncertain.
constexpr double kRunnerUpMargin = 0.2;
// A label-match score below this (the match threshold is 0.75) makes the row uncertain.
constexpr double kLabelNearThreshold = 0.8;

// The ceilings of one statement (QueryLimits), shared by its sub-queries.
// Each throws QueryError of kind Limit naming the ceiling it hit.
class QueryBudget {
 public:
  // `stop`: the caller's interrupt flag (may be null), read with the work.
  explicit QueryBudget(const QueryLimits& limits, const std::atomic<bool>* stop = nullptr);
  void spend(double units);      // box tests and hops; the clock is read every 2^16 units
  void hold(std::size_t bytes);  // intermediate results kept until the statement ends

 private:
  QueryLimits limits_;
  const std::atomic<bool>* stop_;
  std::chrono::steady_clock::time_point deadline_;
  double work_{0}, next_clock_check_{0};
  std::size_t held_{0};
};

// Runs `chain` (already bound against ctx.data). Throws QueryError (kind
// Limit) when the statement reaches one of `limits`, and of kind Interrupted
// soon after `*stop` becomes true. Only the first `with_paths` ranked rows
// get their path (count: none; --limit N: N). `order` (a statement's `order
// by`) sorts the ranked rows by its keys, ties kept in rank order.
ExecutionResult execute_chain(const Store& store, SceneContext& ctx, const BoundChain& chain,
                              const QueryLimits& limits = {}, std::size_t with_paths = SIZE_MAX,
                              const std::atomic<bool>* stop = nullptr, const std::vector<ast::OrderKey>& order = {});

// The frame of a node as a parent (cameras, part children, reference view).
const OrdinalFrame& node_frame(SceneContext& ctx, Index node);

// The node's part children over edges of the default rule (what fronts are made of).
std::vector<Index> part_children(const SceneData& s, Index node);


Row make_row(const SceneData& s, Index node);

}  // namespace fsg::ql
