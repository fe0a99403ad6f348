// Every constant of the method (docs/method.md) as a setting with its default.
// The whole config round-trips through JSON so an ingest can echo the exact
// settings it used into the store (Scene::config_json).
#pragma once

#include "engine/calibration.h"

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
  double depth_gap{0.04};         // m; sorted mask depths split into layers at gaps larger than this ...
  double max_slant_degrees{80};   // ... and than the row-to-row step of a surface this slanted (docs/method.md)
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
  // An object-role detection inside an object whose type lists its label as
  // a part takes the part's role (parts_inside_objects, docs/method.md "Roles").
  bool parts_inside_objects{true};
  // G_camc counts the container's holes as inside it: |M_f ∩ silhouette(M_o)|
  // / |M_f|, the silhouette being dilate(M_o) with its holes filled. A
  // segmenter returns a part and its whole separately (SAM's part/whole
  // ambiguity), so a dresser's mask has a hole where its handle is and the
  // paper's test (0.45 in the frame diagnosed, layout 421013 of the hard
  // suite) drops the pair the front end scored 0.75. docs/method.md, "Stage 1".
  bool fill_holes{true};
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
  // median of v's points visible in this frame (in the image, not occluded)
  // for every detection (Always, the project's default: a partial view is
  // compared with the part of the node it can show), for detections reaching
  // the image border only (Truncated), or the paper's μ_v (Never).
  // docs/method.md, "Stage 2".
  VisibleCentroid visible_centroid{VisibleCentroid::Always};
  double border_margin{2.0};
  // τ_d from max(d_v, d_n) instead of d_v: a node first seen as a fragment
  // (tiny d_v) can still take later, fuller views (docs/method.md).
  bool gate_uses_detection_size{false};
  // A detection covering the projections of two nodes of its role that lie
  // side by side (projected boxes with IoU <= merged_max_overlap) and were
  // detected apart before is left out (two things seen as one): at least
  // merged_cover of each node's projected box inside the detection's box,
  // each at least merged_min_share of it. docs/method.md, "Stage 2".
  bool merged_guard{true};
  double merged_cover{0.7};
  double merged_min_share{0.2};
  double merged_max_overlap{0.3};
  // A carrier node whose projection (before this frame) holds two detections
  // of its role side by side (box IoU <= merged_max_overlap, each at least
  // merged_cover inside the projection and at least merged_min_share of it),
  // one matched to it and the other to another node, spanned two siblings
  // (born or grown from a merged mask): its points nearer the other
  // detection's lifted box than its own, and within split_margin of it, move
  // to the other node.
  // docs/method.md, "Stage 2".
  bool split_merged{true};
  double split_margin{0.05};      // m
  // The two carrier nodes that make a detection the guard left out two
  // things were seen by the detector (inside the merged mask): that frame
  // counts no miss for their existence (nor a detection: nothing was fused).
  bool merged_seen_not_missed{true};
  // Assoc-OpenFG ablation: S = w * IoU3D + (1 - w) * J, gate S >= tau_ass.
  double openfg_iou_weight{0.5};
};

struct FusionConfig {
  double voxel_size{0.005};       // m (ref 4-5 mm)
  int max_points{8000};           // per node; the voxel doubles until the cloud fits
  double histogram_keep{0.7};     // h <- normalise(keep h + (1 - keep) h_obs)
  // Label choice: votes of labels the map resolves to one entry are pooled,
  // and a label the map describes wins when it holds this share of the
  // votes (docs/method.md, "Stage 2").
  double known_label_share{0.25};
  // One thing's names pooled: labels whose J exceeds this (the evaluation's
  // node-hit threshold) lend each other their votes; the label is the most
  // voted name around the best-supported one (0 = off: each label, or map
  // entry, on its own votes; docs/method.md, "Stage 2").
  double label_pool_similarity{0.75};
  // A part word's votes ("hardware", "compartment": the map's part_words) go
  // to the most voted label of a type it names (docs/method.md, "Stage 2").
  bool part_words_lend_votes{true};
};

struct EdgeConfig {
  EdgeSolver solver{EdgeSolver::EntropyQuadratic};
  double lambda_h{0.1};           // KL variant (ref)
  double lambda_t{0.05};
  double kl_floor{1e-6};          // z_prev floor of a new candidate under the KL variant
  bool null_parent{true};         // keep a null parent with L = 0 (ref)
  double provisional_margin{0.05};
  // A remote unit with no remote edge from stage 3 (never in a frame with a
  // target) operates the scene's only object of a type the map lets it
  // operate, if there is exactly one (engine/edge_remote_targets.h;
  // docs/method.md, stage 3). Off: the paper (remote edges from 2D pairs only).
  bool sole_remote_target{true};
};

// Node existence (a project extension; docs/method.md, "Node existence").
// P(exists) from the frames in which a node should have been seen against
// those in which it was detected, with the front end's detection model:
//   p_miss = miss_base + miss_small exp(-area / (small_area W H))
//            + miss_far ramp(depth; far_start, far_end) + miss_occluded (1 - visible)
// clamped to [min_miss, max_miss]; a detection adds log((1 - p_miss) / false_positive_rate),
// a frame that should have shown the node but did not adds
// log(p_miss / (1 - false_positive_rate)). The defaults are the simulator's
// documented detector rates (docs/simulator.md).
struct ExistenceConfig {
  double prior{0.1};                   // P(exists) before any frame (docs/method.md: why 0.1)
  double false_positive_rate{0.05};    // P(detected here | nothing there, in view)
  double miss_base{0.04};
  double miss_small{0.5};
  double small_area{0.0015};           // fraction of the image area
  double miss_far{0.3};
  double far_start{2.5};               // m
  double far_end{5.0};                 // m
  double miss_occluded{0.3};
  double min_miss{0.02};
  double max_miss{0.95};
  // A frame "should have shown" the node when at least this share of its
  // sampled points lands in the image with depth confirming it (within the
  // projection's depth tolerance) ...
  double min_visible_fraction{0.5};
  // ... and the box of those points covers at least this many pixels (the
  // detector's smallest mask).
  double min_area_pixels{12.0};
  int max_points{200};                 // node points sampled for the visibility test
  // A frame that did not detect the node expects at most the pixels its own
  // masks showed, scaled to the view's depth (the median over its detected
  // frames of mask area x depth^2, / depth^2; engine/existence.h,
  // expected_area), instead of the projection of a cloud that holds what the
  // masks bled onto. false = the projection alone (before 2026-12-18).
  bool area_from_detections{true};
  // The detection's score as evidence (docs/method.md, "Node existence"): a
  // detector scores what is there higher than its false positives, so a
  // detected frame also adds log(N(s; true_score_mean, true_score_sigma) /
  // N(s; false_score_mean, false_score_sigma)), clamped to [score_evidence_min,
  // score_evidence_max]: -3, one frame's score never says more against a node
  // than a detection says for it; +1, a high score is shared by a thing and
  // its duplicates (a second node fed the thing's detections), so it may not
  // outweigh the frames that showed a node without detecting it (docs/method.md). Defaults:
  // the simulator's documented detector (docs/simulator.md: score_mean,
  // score_sigma, fp_score_mean, fp_score_sigma). false = the score is ignored.
  bool score_evidence{true};
  double true_score_mean{0.8};
  double true_score_sigma{0.1};
  double false_score_mean{0.45};
  double false_score_sigma{0.15};
  double score_evidence_min{-3.0};
  double score_evidence_max{1.0};
  // Nodes with P(exists) below this are tentative: stored, but left out of
  // query answers unless asked for, and no parent of established nodes. The
  // test is on the model's own posterior, before the calibration map (so the
  // map, fitted on that posterior, changes no decision of the method).
  double tentative_below{0.5};
};

// Duplicate reconciliation (a project extension; docs/method.md,
// "Reconciliation"). Every `every_frames` frames the nodes fused or created
// since the last pass are compared with their neighbours (a spatial hash of
// node boxes), and at the end of an ingest all nodes, until nothing merges.
// Two nodes merge only when they have the same role, were never matched to
// two detections of the same frame, their labels are compatible and their
// fused points agree:
//   the share of the smaller node's points within `overlap_radius` of the
//   larger's is >= min_containment and the union box is at most max_growth
//   times the larger node's box volume (a slice inside the whole), or
//   both shares are >= min_mutual_overlap and the growth is at most
//   max_mutual_growth (two overlapping partial views).
// With cross_role, a carrier and a unit also merge when both shares are >=
// min_mutual_overlap and the growth is at most max_growth (one part named
// both ways); the survivor keeps its role.
struct ReconcileConfig {
  bool enabled{true};
  bool cross_role{true};
  int every_frames{5};
  double overlap_radius{0.02};         // m: about the depth noise at 2-3 m (docs/simulator.md)
  // The point tests' radius is at least this many voxels of the coarser of
  // the two clouds: a cloud that outgrew fusion.max_points was thinned to a
  // coarser voxel (a whole cabinet run at 40 mm), and at a radius under its
  // spacing half of a view lying on its surface finds no point near
  // (docs/method.md, "Reconciliation"). 0 = overlap_radius alone.
  double overlap_voxels{1.0};
  double min_containment{0.6};
  double max_growth{1.5};
  double min_mutual_overlap{0.5};
  double max_mutual_growth{2.0};
  double min_label_similarity{0.5};    // best J over the labels holding >= label_vote_share of each node's votes
  double label_vote_share{0.2};
  double neighbour_margin{0.02};       // m: boxes closer than this are candidate pairs
  int max_points{400};                 // points of the smaller node tested
  double grid_cell{0.25};              // m, spatial hash cell
  // The growth test compares boxes of the points between these per-axis
  // quantiles (a few bleeding points do not make a box); 0 = the full box.
  // Off by default: at 0.01 the v1 suite lost 0.8 matched triplets and the
  // hard suite gained 0.2 (docs/ingest.md, "Issue 19, item 4").
  double growth_quantile{0.0};
  // With growth_quantile 0: the smaller node's box in the growth test is the
  // box of its points between these per-axis quantiles (its stray points,
  // a mask bled onto a chair under the table, do not grow the union); the
  // larger node's box stays its full box. 0 = off. On at 0.01 since the
  // merge stopped counting absorbed detections as sightings and the point
  // radius follows the coarser voxel: RedKitchen's table one node in 10 of
  // 10 seeds (6 without), the cabinet runs unchanged at 10 of 10
  // (docs/ingest.md, "RedKitchen: absorbed sightings and coarse voxels").
  double stray_quantile{0.01};
  // Complementary fragments of one thing seen piecewise (the reference's
  // consolidation rule b, docs/method.md): never covisible, compatible labels,
  // a shared child that took each as its best parent in some frame, and box
  // gap <= max(fragment_gap, fragment_gap_share x the larger box diagonal).
  // Off by default: measured on the hard suite it changed no headline number,
  // and it merges RedKitchen's per-door cabinets (docs/ingest.md, "Hard suite").
  bool fragments{false};
  double fragment_gap{0.03};           // m
  double fragment_gap_share{0.15};
  // Fragments inside a larger node (engine/fragment_absorption.h): objects or
  // carriers of one role never seen in one frame, own top labels alike (J >=
  // inside_min_label_similarity: same head noun), the smaller box at least
  // inside_share inside the larger one grown by overlap_radius. 0 = off, the
  // default: at 0.9 the hard suite's precision rose 90.3 -> 91.2 but matched
  // triplets fell 69.4 -> 68.9, a real drawer absorbed by a drawer node
  // spanning its whole stack (docs/ingest.md, "Node precision: the false nodes").
  double inside_share{0.0};
  double inside_min_label_similarity{0.9};
  // A frame in which one node's detection box lies at least this share
  // inside the other's (nested: a door, or a stray detection, taken by a
  // second node of the cabinet around it) does not make two nodes covisible;
  // such pairs merge on the point tests only with agreeing top labels and
  // similar sizes (docs/method.md, "Reconciliation"). 0 = every shared frame
  // counts (the reference's rule).
  double nested_share{0.7};
  // A merged node whose top label's J with the survivor's is below this was
  // not a view of it (a false-positive "kettle" on a cabinet run, taken in on
  // its points): its detections are not the survivor's sightings, and a
  // frame in which the survivor has no other detection does not make it
  // covisible with what that one was seen beside (docs/method.md,
  // "Reconciliation"). At or above it ("base cabinet" into "cabinet") they
  // are: v1 kitchen-s1's two adjacent cabinets were kept apart only by such
  // a view's frame. count_absorbed_sightings = true: every absorbed
  // detection counts (the reference's rule: the survivor takes the history).
  double sighting_min_label_similarity{0.6};
  bool count_absorbed_sightings{false};
  // J between a nested pair's own top labels (WordNet): "desk" / "dining
  // table" 0.64 and "cup" / "mug" 0.62 pass, "mug" / "table" 0.505 does not
  // (a judgement between them; RedKitchen seed 2's table stayed two nodes,
  // "desk" and "dining table", at 0.7).
  double nested_min_label_similarity{0.6};
  // The nested pair's smaller box diagonal over the larger's: below this the
  // inner one is a thing on or in the other (a mug on the table), never a
  // fragment of it.
  double nested_min_size_ratio{0.5};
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
  double min_score{0.65};
  int max_points{800};            // points per node sampled for the nearest-point distance
  // A unit with no candidate parent takes, by the same score and min_score,
  // a carrier its mask lay inside in 2D (docs/method.md, stage 4).
  bool orphan_units{true};
  // A unit also weighs, by the same score and min_score, the carriers whose
  // mask held it in 2D although stage 3 chose another object for them (a
  // fragment or synonym node of the unit's object; docs/method.md, stage 4).
  bool supported_carriers{true};
  // A carrier or unit left with no part edge by stages 3-4 (never seen in one
  // frame with a part of its object that passed stage 1) takes the smallest
  // alive, not tentative object that may hold it (the map's role feasibility)
  // and holds at least container_share of its points inside its box grown by
  // container_margin (docs/method.md, stage 4, "parts with no parent").
  bool contained_orphans{true};
  double container_margin{0.05};  // m: a handle stands proud of its front by a few cm
  double container_share{0.9};
  // A carrier's or unit's object must hold it: when the box of the object
  // stage 3 chose (grown by container_margin) holds less than container_share
  // of its points, it takes the best-ranked of its other candidates with
  // L > 0 that does, if any (a drawer under the neighbouring cabinet's node;
  // docs/method.md, stage 4).
  bool holding_parent{true};
};

struct EngineConfig {
  Ablation ablation{Ablation::None};
  LiftingConfig lifting;
  EdgeCandidateConfig candidates;
  AssociationConfig association;
  FusionConfig fusion;
  EdgeConfig edges;
  HierarchyConfig hierarchy;
  ExistenceConfig existence;
  ReconcileConfig reconcile;
  // The map applied to P(exists) and candidate z as they leave the engine
  // (engine/calibration.h; JSON section "calibration", versioned).
  CalibrationConfig calibration{default_calibration()};

  // Full JSON (every key). from_json accepts a partial object over the
  // defaults and rejects unknown keys, naming them ("association.sigmaa").
  std::string to_json() const;
  // Errors are std::invalid_argument "SOURCE: section.key: problem".
  static EngineConfig from_json(const std::string& text, const std::string& source = "config");
};

// The "calibration" section alone (data/calibration.json is one), as
// EngineConfig::to_json writes it.
std::string calibration_to_json(const CalibrationConfig& c);

}  // namespace fsg
