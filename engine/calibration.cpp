#include "engine/calibration.h"

#include "engine/graph.h"
#include "io/number_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace fsg {

namespace {
std::string num(double v) { return io::general(v, 6); }
}  // namespace

double CalibrationCurve::apply(double p) const {
  if (x.empty() || !std::isfinite(p)) return p;
  if (p <= x.front()) return y.front();
  if (p >= x.back()) return y.back();
  const std::size_t hi = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), p) - x.begin());
  const std::size_t lo = hi - 1;
  const double t = (p - x[lo]) / (x[hi] - x[lo]);
  return y[lo] + t * (y[hi] - y[lo]);
}

void CalibrationCurve::check() const {
  if (x.size() != y.size())
    throw std::invalid_argument(std::to_string(x.size()) + " x but " + std::to_string(y.size()) + " y values");
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::string at = "[" + std::to_string(i) + "] ";
    if (!(x[i] >= 0.0 && x[i] <= 1.0)) throw std::invalid_argument("x" + at + num(x[i]) + " is outside [0, 1]");
    if (!(y[i] >= 0.0 && y[i] <= 1.0)) throw std::invalid_argument("y" + at + num(y[i]) + " is outside [0, 1]");
    if (i == 0) continue;
    if (!(x[i] > x[i - 1]))
      throw std::invalid_argument("x" + at + num(x[i]) + " is not above x[" + std::to_string(i - 1) + "] " + num(x[i - 1]));
    if (y[i] < y[i - 1])
      throw std::invalid_argument("y" + at + num(y[i]) + " is below y[" + std::to_string(i - 1) + "] " + num(y[i - 1]) +
                                  " (the map must not reverse an order)");
  }
}

CalibrationCurve fit_isotonic(std::vector<CalibrationPoint> samples, std::size_t min_samples) {
  samples.erase(std::remove_if(samples.begin(), samples.end(),
                               [](const CalibrationPoint& s) { return !std::isfinite(s.probability); }),
                samples.end());
  CalibrationCurve curve;
  if (samples.empty() || samples.size() < min_samples) return curve;
  for (CalibrationPoint& s : samples) s.probability = std::clamp(s.probability, 0.0, 1.0);
  std::sort(samples.begin(), samples.end(),
            [](const CalibrationPoint& a, const CalibrationPoint& b) { return a.probability < b.probability; });
  struct Block {
    double lo, hi, hits, n;
    double fraction() const { return hits / n; }
  };
  std::vector<Block> blocks;
  for (std::size_t i = 0; i < samples.size();) {
    const double p = samples[i].probability;
    Block b{p, p, 0, 0};
    for (; i < samples.size() && samples[i].probability == p; ++i) {
      b.hits += samples[i].outcome ? 1 : 0;
      b.n += 1;
    }
    blocks.push_back(b);
    // Pool while the order is violated (or tied: one level per distinct fraction).
    while (blocks.size() > 1 && blocks.back().fraction() <= blocks[blocks.size() - 2].fraction()) {
      const Block last = blocks.back();
      blocks.pop_back();
      blocks.back().hi = last.hi;
      blocks.back().hits += last.hits;
      blocks.back().n += last.n;
    }
  }
  for (const Block& b : blocks) {
    curve.x.push_back(b.lo);
    curve.y.push_back(b.fraction());
    if (b.hi > b.lo) {
      curve.x.push_back(b.hi);
      curve.y.push_back(b.fraction());
    }
  }
  return curve;
}

void calibrate_candidates(std::vector<Candidate>& candidates, const CalibrationCurve& edges) {
  if (edges.identity()) return;
  double sum = 0;
  for (Candidate& c : candidates) sum += c.probability = edges.apply(c.probability);
  if (sum > 1.0)
    for (Candidate& c : candidates) c.probability /= sum;
}

}  // namespace fsg
