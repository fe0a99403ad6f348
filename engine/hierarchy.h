// Stage 4: global hierarchy shaping. For each object o with fine children F_o
// (children whose chosen parent is o), the carriers C_o and units U_o by the
// map's role feasibility; each unit u takes at most one carrier c, the one
// maximising
//   w_prior C_prior(c, u) + w_near G_near(c, u) + w_support support(c, u)
// among carriers within `gate` (nearest-point distance) and with C_prior > 0,
// G_near = exp(-d / near_scale), support = fraction of u's frames in which u's
// mask lay inside c's (G_camc > tau_geo). Chosen: o <- u becomes c <- u.
#pragma once

#include "engine/config.h"
#include "engine/edge_posterior.h"
#include "engine/interactability.h"
#include "engine/node_fusion.h"

#include <functional>
#include <map>
#include <optional>
#include <vector>

namespace fsg {

struct HierarchyInput {
  const MapNode* node{nullptr};
  NodeId parent{kNoNode};  // the chosen object (kNoNode: none)
};

struct HierarchyChoice {
  NodeId unit{kNoNode};
  NodeId carrier{kNoNode};
  double score{0.0};
  double distance{0.0};
};

// Nearest-point distance between two clouds (each sampled to at most max_points).
double nearest_point_distance(const std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b,
                              int max_points);

double hierarchy_score(double prior, double distance, double support, const HierarchyConfig& c);

// `objects` resolves object ids to nodes; `support` counts (carrier, unit) 2D containments.
// With config.supported_carriers, a unit also weighs the carriers of `pool`
// (those that may take units: alive, not tentative) whose mask held it in 2D
// in some frame, whatever object stage 3 chose for them: the unit's door
// hung under a fragment or synonym of the unit's object is still its door.
std::vector<HierarchyChoice> shape_hierarchy(const std::vector<HierarchyInput>& fine,
                                             const std::map<NodeId, const MapNode*>& objects,
                                             const std::map<std::pair<NodeId, NodeId>, std::int64_t>& support,
                                             const InteractabilityMap& map, const HierarchyConfig& config,
                                             const std::map<NodeId, const MapNode*>& pool = {});

// Units with no candidate parent (never detected with an object in one
// frame) whose mask lay inside a carrier's in some frame: each takes the
// best such carrier by the same score and min_score. `carriers` holds the
// carriers that may take units (alive, not tentative).
std::vector<HierarchyChoice> carriers_for_orphans(const std::vector<const MapNode*>& orphans,
                                                  const std::map<NodeId, const MapNode*>& carriers,
                                                  const std::map<std::pair<NodeId, NodeId>, std::int64_t>& support,
                                                  const InteractabilityMap& map, const HierarchyConfig& config);

// A part's object by containment (hierarchy.contained_orphans): a carrier or
// unit that stages 3-4 left with no part edge takes, among `objects` (those
// that may take parts: alive, not tentative) whose type may hold it (the map's
// role feasibility; any part for a type the map does not know), the one whose
// box grown by container_margin holds at least container_share of its points
// (sampled to max_points); the smallest such box (then the larger share, then
// the lower id). A part never seen in one frame with its object, or whose mask
// the paper's G_camc test refused in every frame that saw both, still lies
// inside the object in 3D.
struct ContainerChoice {
  NodeId child{kNoNode};
  NodeId object{kNoNode};
  double share{0.0};  // of the child's sampled points inside the grown box
};
double share_inside(const std::vector<Eigen::Vector3f>& points, const Box3& box, double margin, int max_points);
std::vector<ContainerChoice> containers_for_orphans(const std::vector<const MapNode*>& orphans,
                                                    const std::map<NodeId, const MapNode*>& objects,
                                                    const InteractabilityMap& map, const HierarchyConfig& config);

// Does `object`'s box grown by container_margin hold container_share of
// `child`'s points (sampled to max_points)? Stage 4's test of a part's object
// (hierarchy.contained_orphans, hierarchy.holding_parent).
bool holds(const MapNode& object, const MapNode& child, const HierarchyConfig& config);

// hierarchy.holding_parent: a part lies within its object. When the object
// stage 3 chose (`chosen`) does not hold `child`, the best of its other
// candidates with L > 0 whose node `eligible` gives (alive, not tentative:
// nullptr otherwise) and that holds it, ranked by Λ, or with `by_count` (the
// No-GO-Count ablation) by the top-1 count, then L; nullptr when the chosen
// object holds the child or no other candidate does.
const CandidateState* holding_candidate(const MapNode& child, const MapNode& chosen,
                                        const std::vector<CandidateState>& candidates,
                                        const std::function<const MapNode*(NodeId)>& eligible, bool by_count,
                                        const HierarchyConfig& config);

// C_prior used by shaping (InteractabilityMap::carrier_unit_prior).
double shaping_prior(const InteractabilityMap& map, const std::string& carrier, const std::string& unit);

}  // namespace fsg
