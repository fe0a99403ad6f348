// `look QUERY`: for an answer the map is not sure of, the nodes it is unsure
// about and a camera pose (scene frame, +z up) from which to see them well
// (docs/planning.md). Runs the query read-only through the query library and
// plans the view with engine/views over the stored geometry and observations.
#pragma once

#include "engine/views/view_planner.h"
#include "fsg/query.h"

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsg {

class Store;

class LookError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The default decision bar of `look` (CLI, REPL, Python, the ambiguous
// suite). Stored probabilities are calibrated (docs/evaluation.md), so 0.85
// means "right at least 85 times in 100". It sits between the calibrated
// levels of a node seen in a few frames (P(exists) 0.825 from raw 0.72-0.86:
// undecided) and one seen well (0.898 from raw 0.877-0.995: decided); 0.9
// would sit 0.002 above the second and leave every well-seen node of a chain
// undecided (docs/planning.md, "What is undecided").
inline constexpr double kDefaultDecidedProbability = 0.85;

struct LookSettings {
  // A row is decided when every edge on its path has posterior >= this, every
  // node on it P(exists) >= this (nodes without P(exists) count as sure) and
  // every term's label score >= this; the answer is decided when every row is
  // and no tentative node with P(exists) > 1 - this would change it.
  double decided_probability{kDefaultDecidedProbability};
  ViewPlannerSettings views;
  // Set: propose a feasible pose drawn at random (this seed) from those at the
  // best pose's distance instead of the best: the baseline the policy must beat.
  std::optional<std::uint32_t> random_seed;
};

struct LookTarget {
  std::int64_t id{0};
  std::string label;
  std::string why;  // "edge <-0.31 drawer #10", "P(exists) 0.42", "tentative"
};

struct LookAnswer {
  std::string scene;
  std::size_t rows{0};            // rows of the answer (tentative nodes included when it had none without)
  std::size_t undecided_rows{0};
  // Rows the answer would gain (a node it would add, or a selector's pick it
  // would change) if a tentative node existed whose P(exists) is above
  // 1 - the bar: the answer as given is then right less often than the bar.
  std::size_t tentative_rows{0};
  bool used_tentative{false};     // the answer was empty, so tentative nodes were let in
  std::vector<LookTarget> targets;
  std::optional<ProposedView> view;
  std::string reason;             // why there is no view (or nothing to decide)
  bool decided() const { return rows > 0 && undecided_rows == 0 && tentative_rows == 0 && !used_tentative; }
};

// Throws LookError for a database, scene or query the query library refuses
// (its message, caret included).
LookAnswer look(const std::string& database, const std::string& query, const ql::QueryOptions& options,
                const LookSettings& settings = {});
// The same over handles the caller already holds on one database (the viewer's
// pooled read-only readers): `conn` runs the query (options.limits bound it),
// `store` gives nodes, observations and geometry. An options.scene that names
// no scene throws LookError, as above.
LookAnswer look(ql::Connection& conn, const Store& store, const std::string& query, const ql::QueryOptions& options,
                const LookSettings& settings = {});

}  // namespace fsg
