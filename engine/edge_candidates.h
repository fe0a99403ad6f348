// Stage 1: candidate 2D functional edges (o <- f) of one frame.
// A pair passes when the interactability map allows it, S_det = min(s_o, s_f)
// > tau_det and G_camc = |M_f ∩ dilate(M_o)| / |M_f| > tau_geo. Its score is
// the front end's s_2D clipped to [s2d_min, s2d_max]; when the front end gave
// no score and the fallback is on, s_2D = clip(G_camc * prior) with prior 1
// for pairs the map lists (0.5 for objects the map does not know), marked
// `fallback` (the reference skips such pairs).
// With candidates.fill_holes, M_o's holes count as inside it (silhouette()).
// Remote pairs (kind Remote: a unit the map says operates the object from
// afar, "light switch" -> "ceiling light") skip the containment test, which
// means nothing for them, and need the front end's score (no fallback).
#pragma once

#include "engine/config.h"
#include "engine/frame.h"
#include "engine/interactability.h"

#include <memory>
#include <vector>

namespace fsg {

// |M_f ∩ dilate(M_o)| / |M_f| with a square structuring element of side
// `dilation` pixels (odd; 5 = the reference's 5x5). 0 for an empty M_f.
double camc(const Mask& fine, const Mask& object, int dilation);

// The container's silhouette: its mask dilated by the square structuring
// element of side `dilation` (odd) and with its holes filled (every pixel of
// the dilated window not 4-connected to the window's border through pixels
// outside the dilated mask). A segmenter that returns the part and the whole
// separately (SAM's part/whole ambiguity; the realistic front end's
// `unit_holes`) leaves a hole where a drawer's knob or a dresser's handle
// is; the knob still lies inside what the whole covers in the image.
Mask silhouette(const Mask& container, int dilation);

// G_camc of each pair of a frame's detections (docs/method.md, "Stage 1"):
// |M_f ∩ dilate(M_c)| / |M_f|, or with `fill_holes` |M_f ∩ silhouette(M_c)| /
// |M_f|. Each container's silhouette is made once per frame, when first asked.
class Containment {
 public:
  Containment(const Frame& frame, const EdgeCandidateConfig& config);
  double operator()(std::size_t fine, std::size_t container);

 private:
  const Frame& frame_;
  int dilation_;
  bool fill_holes_;
  std::vector<std::unique_ptr<Mask>> silhouettes_;
};

struct EdgeCandidate2D {
  std::size_t object{0};  // index into frame.detections
  std::size_t fine{0};
  double s_det{0.0};
  double g_camc{0.0};
  double s2d{0.0};
  bool fallback{false};
  EdgeKind kind{EdgeKind::Part};
};

// Stage 1's map for the objects seen decides a role the label alone leaves
// open: a detection given the object role whose label the map also allows
// as a part ("door": a room door, or a cabinet's), lying inside the mask of
// another object detection of the frame (S_det > tau_det, G_camc > tau_geo)
// whose type lists that label as a carrier (else as a unit), is that
// object's part and takes the carrier (unit) role. `roles[i]` is the role of
// frame.detections[i] before this rule; the result, after it.
std::vector<Role> parts_inside_objects(const Frame& frame, std::vector<Role> roles, const InteractabilityMap& map,
                                       const EdgeCandidateConfig& config);

// `roles[i]` is the role of frame.detections[i].
std::vector<EdgeCandidate2D> edge_candidates(const Frame& frame, const std::vector<Role>& roles,
                                             const InteractabilityMap& map, const EdgeCandidateConfig& config);

}  // namespace fsg
