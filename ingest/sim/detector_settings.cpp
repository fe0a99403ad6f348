#include "ingest/sim/detector_settings.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace fsg::sim {

DetectorSettings DetectorSettings::clean() {
  DetectorSettings s;
  s.min_pixels = 1;
  s.miss_base = s.miss_small = s.miss_far = s.miss_occluded = 0;
  s.erode_prob = s.dilate_prob = s.ragged_prob = s.bleed_prob = 0;
  s.box_jitter = 0;
  s.synonym_prob = s.label_confusion = s.role_unknown = s.role_wrong = 0;
  s.score_mean = 1.0;
  s.score_sigma = 0;
  s.fp_per_frame = 0;
  s.merge_prob = 0;
  s.edge_true_mean = 0.95;
  s.edge_ancestor_mean = 0.5;
  s.edge_false_mean = 0.05;
  s.edge_sigma = 0;
  s.junction_flip = 0;
  return s;
}

DetectorSettings DetectorSettings::profile(const std::string& name) {
  DetectorSettings s;
  if (name == "v1") return s;
  if (name != "realistic") throw std::invalid_argument("unknown front-end profile '" + name + "' (expected realistic or v1)");
  // Defaults and their sources: docs/simulator.md, "The realistic profile".
  s.bleed_prob = 0.15;
  s.merge_prob = 0.15;
  s.label_confusion = 0.05;
  s.edge_ancestor_mean = 0.7;
  s.camera_distance = 0.6;
  s.mask_small_gain = 1.0;
  s.mask_grazing_gain = 1.0;
  s.mask_frames = 5;
  s.partial_occluded = 0.5;
  s.unit_holes = 0.3;
  s.label_frames = 6;
  s.label_hypernym = 0.1;
  s.label_flicker = 0.1;
  s.part_object_confusion = 0.1;
  s.view_degrees = 20;
  s.fp_persistent = 0.01;
  s.fp_frames = 8;
  return s;
}

std::vector<std::pair<std::string, double*>> DetectorSettings::knobs() {
  return {{"min_pixels", &min_pixels},
          {"miss_base", &miss_base},
          {"miss_small", &miss_small},
          {"small_area", &small_area},
          {"miss_far", &miss_far},
          {"far_start", &far_start},
          {"far_end", &far_end},
          {"miss_occluded", &miss_occluded},
          {"erode_prob", &erode_prob},
          {"dilate_prob", &dilate_prob},
          {"ragged_prob", &ragged_prob},
          {"bleed_prob", &bleed_prob},
          {"bleed_pixels", &bleed_pixels},
          {"box_jitter", &box_jitter},
          {"synonym_prob", &synonym_prob},
          {"label_confusion", &label_confusion},
          {"role_unknown", &role_unknown},
          {"role_wrong", &role_wrong},
          {"score_mean", &score_mean},
          {"score_sigma", &score_sigma},
          {"fp_per_frame", &fp_per_frame},
          {"fp_score_mean", &fp_score_mean},
          {"fp_score_sigma", &fp_score_sigma},
          {"merge_prob", &merge_prob},
          {"merge_gap_pixels", &merge_gap_pixels},
          {"edge_margin_pixels", &edge_margin_pixels},
          {"edge_true_mean", &edge_true_mean},
          {"edge_ancestor_mean", &edge_ancestor_mean},
          {"edge_false_mean", &edge_false_mean},
          {"edge_sigma", &edge_sigma},
          {"junction_pixels", &junction_pixels},
          {"junction_flip", &junction_flip},
          {"camera_distance", &camera_distance},
          {"mask_small_gain", &mask_small_gain},
          {"mask_grazing_gain", &mask_grazing_gain},
          {"mask_frames", &mask_frames},
          {"partial_occluded", &partial_occluded},
          {"unit_holes", &unit_holes},
          {"label_frames", &label_frames},
          {"label_hypernym", &label_hypernym},
          {"label_flicker", &label_flicker},
          {"part_object_confusion", &part_object_confusion},
          {"view_degrees", &view_degrees},
          {"fp_persistent", &fp_persistent},
          {"fp_frames", &fp_frames}};
}

void DetectorSettings::set(const std::string& name, double value) {
  if (!std::isfinite(value) || value < 0) throw std::invalid_argument("detector setting " + name + " must be a finite number >= 0");
  for (auto& [n, p] : knobs())
    if (n == name) {
      *p = value;
      return;
    }
  throw std::invalid_argument("unknown detector setting '" + name + "' (see docs/simulator.md)");
}

std::string DetectorSettings::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  DetectorSettings copy = *this;  // knobs() hands out pointers to members
  for (auto& [n, p] : copy.knobs()) j[n] = *p;
  return j.dump();
}

}  // namespace fsg::sim
