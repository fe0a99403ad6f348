// Calibration of the probabilities the store holds, against ground truth
// (docs/evaluation.md, "Calibration"): is a node stored with P(exists) = 0.8
// real 8 times in 10, and is a candidate parent with z = 0.3 the true one 3
// times in 10? Pure: graphs and a node matching in, reliability diagrams out.
#pragma once

#include "engine/eval/evaluation.h"

#include <cstddef>
#include <string>
#include <vector>

namespace fsg::eval {

// One printed probability and whether what it claims was true.
struct CalibrationSample {
  double probability{0.0};
  bool outcome{false};
};

struct ReliabilityBin {
  double lower{0.0}, upper{0.0};  // [lower, upper), the last bin closed at 1
  std::size_t count{0};
  double mean_probability{0.0};   // of the samples in the bin (0 when empty)
  double observed_fraction{0.0};      // share of them whose outcome was true
};

struct Reliability {
  std::vector<ReliabilityBin> bins;
  std::size_t samples{0};
  // Expected calibration error: sum over bins of count / samples x
  // |mean_probability - observed_fraction| (0 with no sample).
  double expected_calibration_error{0.0};
  double mean_probability{0.0};
  double observed_fraction{0.0};
};

// Equal-width bins over [0, 1]; probabilities outside are clamped into it.
Reliability reliability(const std::vector<CalibrationSample>& samples, std::size_t bins = 10);

struct CalibrationSamples {
  // Every active predicted node that carries P(exists), tentative ones
  // included: true when the evaluation matched it to a ground-truth node
  // (one-to-one, so a duplicate of a real thing counts as not real: a planner
  // acting on it acts on a second copy).
  std::vector<CalibrationSample> existence;
  // Every entry z of the candidate-parent distribution of a predicted node
  // matched to a ground-truth node (null parent included): true when the
  // candidate is matched to the ground-truth node's object (the first object
  // up its part edges), or, for the null parent, when it has none. The
  // distribution is over object-level parents (docs/method.md, stage 3), so
  // this asks the question z answers: which object the part belongs to,
  // given that the part is real.
  std::vector<CalibrationSample> edges;
};

// `matching` must be the evaluation of `predicted` against `truth` with
// include_tentative set, so that tentative nodes have their matches.
CalibrationSamples calibration_samples(const SceneGraph& predicted, const SceneGraph& truth, const EvalReport& matching);

void append(CalibrationSamples& total, const CalibrationSamples& scene);

}  // namespace fsg::eval

namespace fsg::eval {
// The diagram as text, one line per non-empty bin (`fsg eval --reliability`, bench_quality).
std::string reliability_table(const Reliability& r);
}  // namespace fsg::eval
