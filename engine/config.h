// Every constant of the method (docs/method.md) as a setting with its default.
// The whole config round-trips through JSON so an ingest can echo the exact
// settings it used into the store (Scene::config_json).
#pragma once

#include <string>

namespace fsg {

// The paper's ablations, run as switches of the same engine.
enum class Ablation {
  None,          // the full method
  AssocOpenFG,   // node association by 3D IoU + label similarity only
  NoGoCount,     // edge = parent with the most 2D observations
  Hierarchy2D,   // C <- U decided per frame in 2D instead of stage 4
};
const char* to_string(Ablation a);
// "none", "assoc-openfg", "no-go-count", "2d-hierarchy"; throws std::invalid_argument otherwise.
Ablation parse_ablation(const std::string& s);

enum class EdgeSolver { EntropyQuadratic, KLClosedForm };
enum class VisibleCentroid { Never, Truncated, Always };

struct LiftingConfig {
  double min_depth{0.1};          // m; depth outside [min, max] is invalid
  double max_depth{10.0};
  double depth_gap{0.04};         // m; sorted mask depths split into layers at gaps larger than this
  double centre_fraction{0.5};    // central window (fraction of the mask box) that picks the layer
  int min_points{3};              // fewer valid points: the mask is not lifted
  int max_samples{3000};          // pixel stride chosen so at most this many mask pixels are lifted
  int histogram_bins{12};         // per HSV channel
};

struct EdgeCandidateConfig {
  double tau_det{0.25};           // S_det = min(s_o, s_f) > tau_det
  double tau_geo{0.90};           // G_camc > tau_geo
  int dilation{5};                // square structuring element side, pixels
  double s2d_min{0.01};           // front-end scores clipped to [s2d_min, s2d_max]
  double s2d_max{0.99};
  bool fallback_score{true};      // score pairs the front end left unscored (marked as fallback)
  bool allow_unknown_objects{true};  // objects the map does not list accept any fine part
};

struct AssociationConfig {
  double w_iou{0.5};
  double w_geo{0.5 / 3.0};
  double w_app{0.5 / 3.0};
  double w_sem{0.5 / 3.0};
  double sigma{0.08};             // m, Gaussian kernel K(d) = exp(-d^2 / 2 sigma^2)
  double tau_d_max{0.15};         // m, tau_d = min(tau_d_max, tau_d_diag_factor * d_v) ...
  double tau_d_diag_factor{0.5};
  double tau_d_floor{0.03};       // ... floored at this (ref)
  double tau_ass{0.45};
  double projection_depth_tolerance{0.08};  // m, depth test of projected node points
  double projection_low_percentile{0.02};
  double projection_high_percentile{0.98};
  int projection_min_points{3};
  int projection_max_points{600}; // node points sampled for the projected box
  // Which node centroid the distance term and gate compare x_n with: the
  // paper's μ_v (Never), or the median of v's points visible in this frame
  // (in the image, not occluded) for detections reaching the image border
  // (Truncated) or for all (Always). See docs/method.md.
  VisibleCentroid visible_centroid{VisibleCentroid::Never};
  double border_margin{2.0};
  // τ_d from max(d_v, d_n) instead of d_v: a node first seen as a fragment
  // (tiny d_v) can still take later, fuller views (docs/method.md).
  bool gate_uses_detection_size{false};
  // Assoc-OpenFG ablation: S = w * IoU3D + (1 - w) * J, gate S >= tau_ass.
  double openfg_iou_weight{0.5};
};

struct FusionConfig {
  double voxel_size{0.005};       // m (ref 4-5 mm)
  int max_points{8000};           // per node; the voxel doubles until the cloud fits
  double histogram_keep{0.7};     // h <- normalise(keep h + (1 - keep) h_obs)
};

struct EdgeConfig {
  EdgeSolver solver{EdgeSolver::EntropyQuadratic};
  double lambda_h{0.1};           // KL variant (ref)
  double lambda_t{0.05};
  double kl_floor{1e-6};          // z_prev floor of a new candidate under the KL variant
  bool null_parent{true};         // keep a null parent with L = 0 (ref)
  double provisional_margin{0.05};
  // Nodes observed in fewer frames are left out of the decided graph: they
  // get no parent, are no candidate parent, and are stored as retired. 1 =
  // keep all (the paper is silent; the reference's lineage drops objects seen
  // fewer than 3 times). docs/ingest.md, "Node support".
  std::int64_t min_node_observations{1};
};

struct HierarchyConfig {
  double w_prior{0.30};
  double w_near{0.30};
  double w_support{0.40};
  double near_scale{0.03};        // m, G_near = exp(-d / near_scale)
  double gate{0.08};              // m, nearest-point distance gate
  // A unit moves to its best carrier only when the score reaches this (the
  // paper's "at most one carrier"; 0 = always, the reference). 0.5 needs 2D
  // support, or a described carrier within 12 mm. docs/method.md, stage 4.
  double min_score{0.5};
  int max_points{800};            // points per node sampled for the nearest-point distance
};

struct EngineConfig {
  Ablation ablation{Ablation::None};
  LiftingConfig lifting;
  EdgeCandidateConfig candidates;
  AssociationConfig association;
  FusionConfig fusion;
  EdgeConfig edges;
  HierarchyConfig hierarchy;

  // Full JSON (every key). from_json accepts a partial object over the
  // defaults and rejects unknown keys, naming them ("association.sigmaa").
  std::string to_json() const;
  // Errors are std::invalid_argument "SOURCE: section.key: problem".
  static EngineConfig from_json(const std::string& text, const std::string& source = "config");
};

}  // namespace fsg
