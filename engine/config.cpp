#include "engine/config.h"

#include "io/json_reader.h"

#include <nlohmann/json.hpp>

#include <limits>
#include <stdexcept>

namespace fsg {

const char* to_string(Ablation a) {
  switch (a) {
    case Ablation::None: return "none";
    case Ablation::AssocOpenFG: return "assoc-openfg";
    case Ablation::NoGoCount: return "no-go-count";
    case Ablation::Hierarchy2D: return "2d-hierarchy";
  }
  return "none";
}

Ablation parse_ablation(const std::string& s) {
  for (Ablation a : {Ablation::None, Ablation::AssocOpenFG, Ablation::NoGoCount, Ablation::Hierarchy2D})
    if (s == to_string(a)) return a;
  throw std::invalid_argument("unknown ablation '" + s + "' (expected none, assoc-openfg, no-go-count or 2d-hierarchy)");
}

namespace {

using nlohmann::json;

// One list of every numeric and boolean setting, used by both directions so
// to_json and from_json cannot drift apart.
template <class Config, class F>
void visit(Config& c, F&& f) {
  f("lifting", "min_depth", c.lifting.min_depth);
  f("lifting", "max_depth", c.lifting.max_depth);
  f("lifting", "depth_gap", c.lifting.depth_gap);
  f("lifting", "max_slant_degrees", c.lifting.max_slant_degrees);
  f("lifting", "centre_fraction", c.lifting.centre_fraction);
  f("lifting", "min_points", c.lifting.min_points);
  f("lifting", "max_samples", c.lifting.max_samples);
  f("lifting", "histogram_bins", c.lifting.histogram_bins);
  f("candidates", "tau_det", c.candidates.tau_det);
  f("candidates", "tau_geo", c.candidates.tau_geo);
  f("candidates", "dilation", c.candidates.dilation);
  f("candidates", "s2d_min", c.candidates.s2d_min);
  f("candidates", "s2d_max", c.candidates.s2d_max);
  f("candidates", "fallback_score", c.candidates.fallback_score);
  f("candidates", "allow_unknown_objects", c.candidates.allow_unknown_objects);
  f("candidates", "parts_inside_objects", c.candidates.parts_inside_objects);
  f("candidates", "fill_holes", c.candidates.fill_holes);
  f("association", "w_iou", c.association.w_iou);
  f("association", "w_geo", c.association.w_geo);
  f("association", "w_app", c.association.w_app);
  f("association", "w_sem", c.association.w_sem);
  f("association", "sigma", c.association.sigma);
  f("association", "tau_d_max", c.association.tau_d_max);
  f("association", "tau_d_diag_factor", c.association.tau_d_diag_factor);
  f("association", "tau_d_floor", c.association.tau_d_floor);
  f("association", "tau_ass", c.association.tau_ass);
  f("association", "projection_depth_tolerance", c.association.projection_depth_tolerance);
  f("association", "projection_low_percentile", c.association.projection_low_percentile);
  f("association", "projection_high_percentile", c.association.projection_high_percentile);
  f("association", "projection_min_points", c.association.projection_min_points);
  f("association", "projection_max_points", c.association.projection_max_points);
  f("association", "openfg_iou_weight", c.association.openfg_iou_weight);
  f("association", "border_margin", c.association.border_margin);
  f("association", "gate_uses_detection_size", c.association.gate_uses_detection_size);
  f("association", "merged_guard", c.association.merged_guard);
  f("association", "merged_cover", c.association.merged_cover);
  f("association", "merged_min_share", c.association.merged_min_share);
  f("association", "merged_max_overlap", c.association.merged_max_overlap);
  f("association", "split_merged", c.association.split_merged);
  f("association", "split_margin", c.association.split_margin);
  f("association", "merged_seen_not_missed", c.association.merged_seen_not_missed);
  f("fusion", "voxel_size", c.fusion.voxel_size);
  f("fusion", "max_points", c.fusion.max_points);
  f("fusion", "histogram_keep", c.fusion.histogram_keep);
  f("fusion", "known_label_share", c.fusion.known_label_share);
  f("fusion", "label_pool_similarity", c.fusion.label_pool_similarity);
  f("fusion", "part_words_lend_votes", c.fusion.part_words_lend_votes);
  f("edges", "lambda_h", c.edges.lambda_h);
  f("edges", "lambda_t", c.edges.lambda_t);
  f("edges", "kl_floor", c.edges.kl_floor);
  f("edges", "null_parent", c.edges.null_parent);
  f("edges", "provisional_margin", c.edges.provisional_margin);
  f("edges", "sole_remote_target", c.edges.sole_remote_target);
  f("hierarchy", "w_prior", c.hierarchy.w_prior);
  f("hierarchy", "w_near", c.hierarchy.w_near);
  f("hierarchy", "w_support", c.hierarchy.w_support);
  f("hierarchy", "near_scale", c.hierarchy.near_scale);
  f("hierarchy", "gate", c.hierarchy.gate);
  f("hierarchy", "min_score", c.hierarchy.min_score);
  f("hierarchy", "max_points", c.hierarchy.max_points);
  f("hierarchy", "orphan_units", c.hierarchy.orphan_units);
  f("hierarchy", "supported_carriers", c.hierarchy.supported_carriers);
  f("hierarchy", "contained_orphans", c.hierarchy.contained_orphans);
  f("hierarchy", "container_margin", c.hierarchy.container_margin);
  f("hierarchy", "container_share", c.hierarchy.container_share);
  f("hierarchy", "holding_parent", c.hierarchy.holding_parent);
  f("existence", "prior", c.existence.prior);
  f("existence", "false_positive_rate", c.existence.false_positive_rate);
  f("existence", "miss_base", c.existence.miss_base);
  f("existence", "miss_small", c.existence.miss_small);
  f("existence", "small_area", c.existence.small_area);
  f("existence", "miss_far", c.existence.miss_far);
  f("existence", "far_start", c.existence.far_start);
  f("existence", "far_end", c.existence.far_end);
  f("existence", "miss_occluded", c.existence.miss_occluded);
  f("existence", "min_miss", c.existence.min_miss);
  f("existence", "max_miss", c.existence.max_miss);
  f("existence", "min_visible_fraction", c.existence.min_visible_fraction);
  f("existence", "min_area_pixels", c.existence.min_area_pixels);
  f("existence", "max_points", c.existence.max_points);
  f("existence", "area_from_detections", c.existence.area_from_detections);
  f("existence", "score_evidence", c.existence.score_evidence);
  f("existence", "true_score_mean", c.existence.true_score_mean);
  f("existence", "true_score_sigma", c.existence.true_score_sigma);
  f("existence", "false_score_mean", c.existence.false_score_mean);
  f("existence", "false_score_sigma", c.existence.false_score_sigma);
  f("existence", "score_evidence_min", c.existence.score_evidence_min);
  f("existence", "score_evidence_max", c.existence.score_evidence_max);
  f("existence", "tentative_below", c.existence.tentative_below);
  f("reconcile", "enabled", c.reconcile.enabled);
  f("reconcile", "cross_role", c.reconcile.cross_role);
  f("reconcile", "every_frames", c.reconcile.every_frames);
  f("reconcile", "overlap_radius", c.reconcile.overlap_radius);
  f("reconcile", "overlap_voxels", c.reconcile.overlap_voxels);
  f("reconcile", "min_containment", c.reconcile.min_containment);
  f("reconcile", "max_growth", c.reconcile.max_growth);
  f("reconcile", "min_mutual_overlap", c.reconcile.min_mutual_overlap);
  f("reconcile", "max_mutual_growth", c.reconcile.max_mutual_growth);
  f("reconcile", "min_label_similarity", c.reconcile.min_label_similarity);
  f("reconcile", "label_vote_share", c.reconcile.label_vote_share);
  f("reconcile", "neighbour_margin", c.reconcile.neighbour_margin);
  f("reconcile", "max_points", c.reconcile.max_points);
  f("reconcile", "grid_cell", c.reconcile.grid_cell);
  f("reconcile", "growth_quantile", c.reconcile.growth_quantile);
  f("reconcile", "stray_quantile", c.reconcile.stray_quantile);
  f("reconcile", "fragments", c.reconcile.fragments);
  f("reconcile", "fragment_gap", c.reconcile.fragment_gap);
  f("reconcile", "fragment_gap_share", c.reconcile.fragment_gap_share);
  f("reconcile", "nested_share", c.reconcile.nested_share);
  f("reconcile", "inside_share", c.reconcile.inside_share);
  f("reconcile", "inside_min_label_similarity", c.reconcile.inside_min_label_similarity);
  f("reconcile", "count_absorbed_sightings", c.reconcile.count_absorbed_sightings);
  f("reconcile", "sighting_min_label_similarity", c.reconcile.sighting_min_label_similarity);
  f("reconcile", "nested_min_size_ratio", c.reconcile.nested_min_size_ratio);
  f("reconcile", "nested_min_label_similarity", c.reconcile.nested_min_label_similarity);
}

template <class T>
void read_value(const io::Value& v, T& out) {
  if constexpr (std::is_same_v<T, bool>) {
    out = v.boolean();
  } else if constexpr (std::is_integral_v<T>) {
    // The type's own range: 1e20 or -1 for a count would wrap around.
    constexpr auto hi = std::numeric_limits<T>::max() > std::numeric_limits<std::int64_t>::max()
                            ? std::numeric_limits<std::int64_t>::max()
                            : static_cast<std::int64_t>(std::numeric_limits<T>::max());
    out = static_cast<T>(v.integer(static_cast<std::int64_t>(std::numeric_limits<T>::min()), hi));
  } else {
    out = static_cast<T>(v.number());
  }
}

json curve_json(const CalibrationCurve& c) { return {{"x", c.x}, {"y", c.y}}; }

json calibration_json(const CalibrationConfig& c) {
  json j = {{"version", c.version}, {"name", c.name}};
  if (!c.existence.identity()) j["existence"] = curve_json(c.existence);
  if (!c.edges.identity()) j["edges"] = curve_json(c.edges);
  if (!c.answers.identity()) j["answers"] = curve_json(c.answers);
  return j;
}

CalibrationCurve read_curve(const io::Value& v) {
  v.object();
  CalibrationCurve c;
  v.for_each_member([&](const std::string& key, const io::Value& list) {
    if (key != "x" && key != "y") list.fail("unknown setting (a curve has \"x\" and \"y\")");
    std::vector<double>& out = key == "x" ? c.x : c.y;
    list.array();
    for (std::size_t i = 0; i < list.size(); ++i) out.push_back(list[i].number());
  });
  try {
    c.check();
  } catch (const std::invalid_argument& e) {
    v.fail(e.what());
  }
  return c;
}

// The "calibration" section: the whole map (a partial one would mix two
// fits), its version first so that a map of another format is refused
// before anything of it is read.
CalibrationConfig read_calibration(const io::Value& v) {
  if (!v.is_object()) v.fail("expected an object {\"version\": " + std::to_string(kCalibrationVersion) +
                             ", \"name\": ..., \"existence\": {\"x\": [...], \"y\": [...]}, \"edges\": {...}, \"answers\": {...}}");
  const io::Value version = v.at("version");
  const std::int64_t n = version.integer();
  if (n < kCalibrationVersion && n >= 1)
    version.fail("calibration version " + std::to_string(n) + " is older than this build's " +
                 std::to_string(kCalibrationVersion) +
                 ": it has no answer map and was fitted for older probabilities (refit with scripts/fit-calibration.sh)");
  if (n != kCalibrationVersion)
    version.fail("calibration version " + std::to_string(n) + " is not supported: this build reads version " +
                 std::to_string(kCalibrationVersion) + " (refit with scripts/fit-calibration.sh)");
  CalibrationConfig c;
  c.version = kCalibrationVersion;
  c.name = v.at("name").nonempty_text();
  v.for_each_member([&](const std::string& key, const io::Value& value) {
    if (key == "version" || key == "name") return;
    if (key == "existence") c.existence = read_curve(value);
    else if (key == "edges") c.edges = read_curve(value);
    else if (key == "answers") c.answers = read_curve(value);
    else value.fail("unknown setting");
  });
  return c;
}

}  // namespace

extern const char* const kDefaultCalibrationJson;

const CalibrationConfig& default_calibration() {
  static const CalibrationConfig c = [] {
    try {
      const io::Document doc = io::Document::parse(kDefaultCalibrationJson, "data/calibration.json");
      return read_calibration(doc.root());
    } catch (const io::InputError& e) {
      throw std::logic_error(std::string("the compiled-in calibration is invalid: ") + e.what());
    }
  }();
  return c;
}

std::string calibration_to_json(const CalibrationConfig& c) { return calibration_json(c).dump(2); }

CalibrationCurve stored_answer_calibration(const std::string& config_json) {
  if (config_json.empty()) return {};
  try {
    const io::Document doc = io::Document::parse(config_json, "the scene's engine config");
    // As an ingest stores it: {"engine": {..., "calibration": {...}}, "interactability": ...}.
    const std::optional<io::Value> engine = doc.root().object().get("engine");
    if (!engine || !engine->is_object()) return {};
    const std::optional<io::Value> section = engine->get("calibration");
    if (!section || !section->is_object()) return {};
    const std::optional<io::Value> version = section->get("version");
    if (!version || !version->is_integer() || version->integer() != kCalibrationVersion) return {};
    return read_calibration(*section).answers;
  } catch (const io::InputError& e) {
    throw std::invalid_argument(e.what());
  }
}

std::string EngineConfig::to_json() const {
  json j;
  j["format"] = "fsg-engine-config";
  j["version"] = 1;
  j["ablation"] = fsg::to_string(ablation);
  j["edges"]["solver"] = edges.solver == EdgeSolver::EntropyQuadratic ? "entropy-quadratic" : "kl";
  j["association"]["visible_centroid"] = association.visible_centroid == VisibleCentroid::Never       ? "never"
                                         : association.visible_centroid == VisibleCentroid::Truncated ? "truncated"
                                                                                                      : "always";
  EngineConfig copy = *this;
  visit(copy, [&](const char* section, const char* key, auto& value) { j[section][key] = value; });
  j["calibration"] = calibration_json(calibration);
  return j.dump(2);
}

EngineConfig EngineConfig::from_json(const std::string& text, const std::string& source) {
  try {
    const io::Document doc = io::Document::parse(text, source);
    const io::Value root = doc.root();
    if (!root.is_object()) root.fail("expected a JSON object");
    EngineConfig c;
    root.for_each_member([&](const std::string& k, const io::Value& section) {
      if (k == "format" || k == "version") return;
      if (k == "ablation") {
        try {
          c.ablation = parse_ablation(section.text());
        } catch (const std::invalid_argument& e) {
          section.fail(e.what());
        }
        return;
      }
      if (k == "calibration") {
        c.calibration = read_calibration(section);
        return;
      }
      if (!section.is_object()) section.fail("expected an object of settings");
      section.for_each_member([&](const std::string& key, const io::Value& value) {
        const std::string where = k + "." + key;
        if (where == "edges.solver") {
          const std::string s = value.is_string() ? value.text() : "";
          if (s == "entropy-quadratic") c.edges.solver = EdgeSolver::EntropyQuadratic;
          else if (s == "kl") c.edges.solver = EdgeSolver::KLClosedForm;
          else value.fail("must be \"entropy-quadratic\" or \"kl\"");
          return;
        }
        if (where == "association.visible_centroid") {
          const std::string s = value.is_string() ? value.text() : "";
          if (s == "never") c.association.visible_centroid = VisibleCentroid::Never;
          else if (s == "truncated") c.association.visible_centroid = VisibleCentroid::Truncated;
          else if (s == "always") c.association.visible_centroid = VisibleCentroid::Always;
          else value.fail("must be \"never\", \"truncated\" or \"always\"");
          return;
        }
        bool found = false;
        visit(c, [&](const char* sec, const char* name, auto& out) {
          if (!found && k == sec && key == name) {
            read_value(value, out);
            found = true;
          }
        });
        if (!found) value.fail("unknown setting");
        // The score model's spreads divide (a zero sigma would give NaN evidence).
        if ((where == "existence.true_score_sigma" || where == "existence.false_score_sigma") && !(value.number() > 0))
          value.fail("must be > 0 (a standard deviation of detection scores)");
        if (where == "existence.score_evidence_min" && !(value.number() <= 0)) value.fail("must be <= 0");
        if (where == "existence.score_evidence_max" && !(value.number() >= 0)) value.fail("must be >= 0");
        if (where == "hierarchy.container_margin" && !(value.number() >= 0)) value.fail("must be >= 0 (metres)");
        if (where == "hierarchy.container_share" && !(value.number() > 0 && value.number() <= 1))
          value.fail("must be in (0, 1] (a share of the part's points)");
      });
    });
    return c;
  } catch (const io::InputError& e) {
    throw std::invalid_argument(e.what());
  }
}

}  // namespace fsg
