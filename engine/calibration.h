// Calibration of the probabilities the engine stores (docs/evaluation.md,
// "Calibration map"): a monotone map from the model's P(exists) and
// candidate-parent z, and from the query library's answer probability of a
// chain (the product of those factors), to the frequency with which such
// claims came true on the simulator's held-out seeds. Fitted by isotonic regression (pool
// adjacent violators) and applied as the piecewise-linear curve through the
// pooled blocks' ends (each block's probabilities to its observed fraction,
// linear across the gaps between blocks); fitted with
// `scripts/fit-calibration.sh`, shipped as data/calibration.json, compiled
// in as the default and written with the rest of the engine config.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace fsg {

struct Candidate;

// The format of the config's "calibration" section this build reads; a
// section with another version is refused (a map fitted for another model
// of the probabilities must not be applied silently). Version 2 added the
// answer map; a version-1 file has none and was fitted before it, so it is
// refused too (refit: scripts/fit-calibration.sh).
constexpr int kCalibrationVersion = 2;

// A non-decreasing curve through knots (x strictly increasing in [0, 1], y
// non-decreasing in [0, 1]): linear between knots, constant beyond the first
// and last. No knot: the identity (no calibration).
struct CalibrationCurve {
  std::vector<double> x, y;
  bool identity() const { return x.empty(); }
  double apply(double p) const;
  // Throws std::invalid_argument naming what is wrong ("x[2] 0.3 is not above x[1] 0.4").
  void check() const;
  bool operator==(const CalibrationCurve& o) const { return x == o.x && y == o.y; }
};

struct CalibrationConfig {
  int version{kCalibrationVersion};
  // Which fit produced the map (seeds, commit), echoed into every scene an
  // ingest writes with the rest of the config; "none" for the identity.
  std::string name{"none"};
  CalibrationCurve existence;  // applied to P(exists)
  CalibrationCurve edges;      // applied to each candidate parent's z
  // Applied by the query library to the answer probability of a row whose
  // chain has two or more terms (docs/query-language.md, "Probability,
  // alternatives and near-misses"): the product of calibrated factors is not
  // itself calibrated (docs/evaluation.md, "Answer probabilities").
  CalibrationCurve answers;
  bool operator==(const CalibrationConfig& o) const {
    return version == o.version && name == o.name && existence == o.existence && edges == o.edges &&
           answers == o.answers;
  }
};

// The compiled-in default (data/calibration.json).
const CalibrationConfig& default_calibration();

// The answer map of a stored scene's engine config (Scene::config_json, as an
// ingest wrote it: {"engine": {..., "calibration": {...}}, ...}): the identity when there is no config (imported graphs),
// no calibration section, or one of another version (a scene ingested before
// answer maps existed keeps its probabilities as they were). Throws
// std::invalid_argument naming what is wrong for a config that is not JSON or
// a version-2 section that is invalid.
CalibrationCurve stored_answer_calibration(const std::string& config_json);

struct CalibrationPoint {
  double probability{0.0};
  bool outcome{false};
};

// Isotonic regression of the outcomes on the probabilities (clamped into
// [0, 1]; non-finite ones are skipped): samples sorted by probability, equal
// probabilities pooled, then adjacent blocks pooled while a block's observed
// fraction is not above the one before it (pool adjacent violators). Each
// block's probabilities map to its observed fraction: knots at the block's
// lowest and highest probability, so the curve is the fit's step function on
// the samples and linear only in the gaps between blocks. Fewer than
// `min_samples` samples: the identity (too little to fit).
CalibrationCurve fit_isotonic(std::vector<CalibrationPoint> samples, std::size_t min_samples = 20);

// One child's candidate-parent distribution through the edge curve: each z
// mapped on its own (the calibrated z is the chance that this candidate is
// the child's true object; the entries may then sum to less than 1, the rest
// being the chance that the true parent is none of the stored candidates),
// scaled down to sum to 1 only where the mapped entries would exceed it.
void calibrate_candidates(std::vector<Candidate>& candidates, const CalibrationCurve& edges);

}  // namespace fsg
