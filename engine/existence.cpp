#include "engine/existence.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace fsg {

double miss_probability(double area, double depth, double hidden, double image_area, const ExistenceConfig& c) {
  const double small = image_area > 0 ? std::exp(-area / (c.small_area * image_area)) : 1.0;
  const double span = c.far_end - c.far_start;
  const double far = span > 0 ? std::clamp((depth - c.far_start) / span, 0.0, 1.0) : (depth >= c.far_end ? 1.0 : 0.0);
  const double p = c.miss_base + c.miss_small * small + c.miss_far * far + c.miss_occluded * std::clamp(hidden, 0.0, 1.0);
  return std::clamp(p, c.min_miss, c.max_miss);
}

double detection_evidence(double p_miss, const ExistenceConfig& c) {
  return std::log((1.0 - p_miss) / c.false_positive_rate);
}

double miss_evidence(double p_miss, const ExistenceConfig& c) {
  return std::log(p_miss / (1.0 - c.false_positive_rate));
}

double score_evidence(double score, const ExistenceConfig& c) {
  if (!c.score_evidence || !std::isfinite(score)) return 0.0;
  // log N(s; m, sigma) up to the common 1/sqrt(2 pi).
  const auto log_normal = [score](double mean, double sigma) {
    const double z = (score - mean) / sigma;
    return -0.5 * z * z - std::log(sigma);
  };
  const double llr = log_normal(c.true_score_mean, c.true_score_sigma) - log_normal(c.false_score_mean, c.false_score_sigma);
  return std::clamp(llr, c.score_evidence_min, c.score_evidence_max);
}

bool should_have_seen(const NodeView& view, const ExistenceConfig& c) {
  return should_have_seen(view, view.confirmed_area, c);
}

bool should_have_seen(const NodeView& view, double area, const ExistenceConfig& c) {
  return view.confirmed > 0 && view.visible_fraction() >= c.min_visible_fraction && area >= c.min_area_pixels;
}

double expected_area(const NodeView& view, const std::map<FrameIndex, double>& mask_sizes, const ExistenceConfig& c) {
  const double z = view.confirmed_depth;
  if (!c.area_from_detections || mask_sizes.empty() || !(z > 0)) return view.confirmed_area;
  std::vector<double> sizes;
  sizes.reserve(mask_sizes.size());
  for (const auto& [frame, s] : mask_sizes) {
    (void)frame;
    sizes.push_back(s);
  }
  const std::size_t mid = (sizes.size() - 1) / 2;  // the lower median
  std::nth_element(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(mid), sizes.end());
  return std::min(view.confirmed_area, sizes[mid] / (z * z));
}

double existence_probability(double evidence_sum, const ExistenceConfig& c) {
  const double L = std::log(c.prior / (1.0 - c.prior)) + evidence_sum;
  return 1.0 / (1.0 + std::exp(-L));
}

double existence_probability(const ExistenceEvidence& evidence, const ExistenceConfig& c) {
  double sum = 0;
  for (const auto& [frame, w] : evidence) {
    (void)frame;
    sum += w;
  }
  return existence_probability(sum, c);
}

void merge_evidence(ExistenceEvidence& into, const ExistenceEvidence& from) {
  for (const auto& [frame, w] : from) {
    auto [it, fresh] = into.emplace(frame, w);
    if (!fresh) it->second = std::max(it->second, w);
  }
}

}  // namespace fsg
