// Every knob of the detector simulator's noise model (docs/simulator.md), each
// with its default. The member defaults are the `v1` profile (the model of
// issue 4); `profile("realistic")` adds the failure modes of issue 19, each a
// knob that is 0 (off) in v1. `clean()` gives perfect detections.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace fsg::sim {

struct DetectorSettings {
  // Which instances can be seen at all.
  double min_pixels{12};             // fewer visible pixels: never detected
  // Misses: p = base + small * exp(-area / (small_area * image area))
  //           + far * ramp(depth, far_start, far_end) + occluded * occluded fraction.
  double miss_base{0.04};
  double miss_small{0.5};
  double small_area{0.0015};         // fraction of the image
  double miss_far{0.3};
  double far_start{2.5};             // metres
  double far_end{5.0};
  double miss_occluded{0.3};
  // Masks.
  double erode_prob{0.2};            // 1-pixel erosion
  double dilate_prob{0.2};           // 1-pixel dilation
  double ragged_prob{0.25};          // each boundary pixel flips with this probability
  double bleed_prob{0.08};           // the mask bleeds into one neighbouring instance ...
  double bleed_pixels{4};            // ... up to this far
  // Boxes: each side moves by N(0, box_jitter * box size).
  double box_jitter{0.03};
  // Labels (open vocabulary) and roles.
  double synonym_prob{0.5};          // a synonym instead of the canonical label
  double label_confusion{0.03};      // a plausible wrong label
  double role_unknown{0.05};         // role left out
  double role_wrong{0.04};           // a wrong role
  // Scores.
  double score_mean{0.8};
  double score_sigma{0.1};
  double fp_per_frame{0.3};          // Poisson mean of false positives per frame
  double fp_score_mean{0.45};
  double fp_score_sigma{0.15};
  // Merges of adjacent same-label instances (aliasing drawers, bottles).
  double merge_prob{0.06};           // per adjacent pair
  double merge_gap_pixels{3};
  // 2D edge scores s_2D of candidate (parent, child) pairs.
  double edge_margin_pixels{8};      // child box within the parent box grown by this: a candidate
  double edge_true_mean{0.85};
  double edge_ancestor_mean{0.55};   // parent is the child's grandparent
  double edge_false_mean{0.25};
  double edge_sigma{0.1};
  double junction_pixels{6};         // a unit this close to a second carrier ...
  double junction_flip{0.5};         // ... swaps its true and false scores with up to this probability (viewpoint-dependent)

  // --- Failure modes of the realistic profile (all 0: off, the v1 model). ---
  // Large objects seen piecewise (fsg synth only: real sequences have their own
  // poses): every keyframe's camera moves towards its look-at target to this
  // fraction of its distance (0 or 1: unchanged).
  double camera_distance{0};
  // Segmenter. Rates below scale with size and viewing angle:
  //   p x (1 + mask_small_gain exp(-area / small_area)) x (1 + mask_grazing_gain (1 - mean |cos|)).
  double mask_small_gain{0};
  double mask_grazing_gain{0};
  double mask_frames{0};             // > 1: bleed, merge and hole decisions hold for blocks of this many frames
  double partial_occluded{0};        // a mask split by an occluder keeps only its largest piece
  double unit_holes{0};              // an object's or carrier's mask leaves out its units' pixels
  // Open-vocabulary labels: > 1 makes an instance's label (canonical, synonym,
  // hypernym or confusion) hold for blocks of this many frames.
  double label_frames{0};
  double label_hypernym{0};          // a hypernym ("furniture" for a cabinet)
  double label_flicker{0};           // per frame: another label of the instance's set
  // View-dependent part <-> object confusion: a part reported as an object, or
  // an object as a part, constant over bins of this many degrees of viewing direction.
  double part_object_confusion{0};
  double view_degrees{0};            // > 0: also the junction flips hold over such view bins
  // Persistent false positives: per instance and block of fp_frames frames, a
  // phantom detection (wrong label, a piece of the instance's mask) with this probability.
  double fp_persistent{0};
  double fp_frames{1};

  // The named profile: "v1" (the member defaults) or "realistic". Throws
  // std::invalid_argument naming an unknown profile.
  static DetectorSettings profile(const std::string& name);

  static DetectorSettings clean();
  // Name -> member, for `--set NAME=VALUE` and for echoing the settings.
  std::vector<std::pair<std::string, double*>> knobs();
  // Throws std::invalid_argument naming the unknown knob or bad value.
  void set(const std::string& name, double value);
  std::string to_json() const;
};

}  // namespace fsg::sim
