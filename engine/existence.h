// Node existence as a posterior (a project extension; docs/method.md, "Node
// existence"). Each frame either detected a node (its detection was matched
// to it) or should have shown it (enough of its points in view with the
// depth confirming them, over the detector's smallest mask) without a
// detection, or says nothing. With the front end's miss probability p for
// that view and its false-positive rate f:
//   detected:            + log((1 - p) / f)
//   should have, did not: + log(p / (1 - f))
// and a detection with score s also
//   + log(N(s; true mean, sigma) / N(s; false mean, sigma)), clamped to [min, max]
// (existence.score_evidence: the detector scores real things higher than its
// false positives).
// L = logit(prior) + the sum over frames; P(exists) = 1 / (1 + exp(-L)).
#pragma once

#include "engine/config.h"
#include "engine/graph.h"
#include "engine/visibility.h"

#include <map>

namespace fsg {

// The detector's miss probability for a view of `area` pixels at `depth`
// metres with `hidden` (0..1) of the node cut off or occluded, in an image of
// `image_area` pixels, clamped to [min_miss, max_miss].
double miss_probability(double area, double depth, double hidden, double image_area, const ExistenceConfig& c);
double detection_evidence(double p_miss, const ExistenceConfig& c);
double miss_evidence(double p_miss, const ExistenceConfig& c);
// The log-likelihood ratio of a detection's score, real vs false positive
// (0 with score_evidence off).
double score_evidence(double score, const ExistenceConfig& c);

// The frame should have shown the node (NodeView of its points): the view's
// share, and `area` (its confirmed area, or expected_area's) over the
// detector's smallest mask.
bool should_have_seen(const NodeView& view, const ExistenceConfig& c);
bool should_have_seen(const NodeView& view, double area, const ExistenceConfig& c);

// The pixels a frame that did not detect the node should have shown: the
// view's confirmed area, with existence.area_from_detections at most what the
// node's own masks say at the view's depth, the median of `mask_sizes`
// (area x depth^2 per detected frame) / depth^2. A node's fused cloud holds
// what its masks bled onto (a knob's mask 4 px onto its drawer), so its
// projection can cover several times the pixels a detector shows of it; the
// masks' size is the front end's own measure. Without sizes (a node split off
// another) or a depth, the view's area.
double expected_area(const NodeView& view, const std::map<FrameIndex, double>& mask_sizes, const ExistenceConfig& c);

// Per-frame evidence of one node: frame -> log-likelihood ratio.
using ExistenceEvidence = std::map<FrameIndex, double>;
double existence_probability(const ExistenceEvidence& evidence, const ExistenceConfig& c);
// The same from the sum of the evidence.
double existence_probability(double evidence_sum, const ExistenceConfig& c);
// Evidence of two merged nodes: every frame of either; where both have one
// (never two detections: merged nodes were never seen in one frame), a
// detection wins over a miss, and of two misses the weaker one counts (the
// frame showed the thing once, not twice).
void merge_evidence(ExistenceEvidence& into, const ExistenceEvidence& from);

}  // namespace fsg
