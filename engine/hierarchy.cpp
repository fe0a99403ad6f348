#include "engine/hierarchy.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsg {

double nearest_point_distance(const std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b,
                              int max_points) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  const std::size_t sa = std::max<std::size_t>(1, a.size() / std::max(1, max_points));
  const std::size_t sb = std::max<std::size_t>(1, b.size() / std::max(1, max_points));
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < a.size(); i += sa)
    for (std::size_t j = 0; j < b.size(); j += sb) best = std::min(best, (a[i] - b[j]).squaredNorm());
  return std::sqrt(double(best));
}

double hierarchy_score(double prior, double distance, double support, const HierarchyConfig& c) {
  return c.w_prior * prior + c.w_near * std::exp(-distance / c.near_scale) + c.w_support * support;
}

double shaping_prior(const InteractabilityMap& map, const std::string& carrier, const std::string& unit) {
  return map.carrier_unit_prior(carrier, unit);
}

namespace {

// The unit's carrier among `carriers`: the best score over those with
// C_prior > 0 within the gate, if it reaches min_score.
std::optional<HierarchyChoice> best_carrier(const MapNode& u, const std::vector<const MapNode*>& carriers,
                                            const std::map<std::pair<NodeId, NodeId>, std::int64_t>& support,
                                            const InteractabilityMap& map, const HierarchyConfig& config) {
  HierarchyChoice best;
  best.unit = u.id;
  best.score = -1;
  for (const MapNode* c : carriers) {
    const double prior = shaping_prior(map, c->label, u.label);
    if (!(prior > 0)) continue;
    if (box_gap(c->box, u.box) > config.gate) continue;  // cheap bound before the point distance
    const double d = nearest_point_distance(c->points, u.points, config.max_points);
    if (!(d <= config.gate)) continue;
    const auto s = support.find({c->id, u.id});
    const double sup = s == support.end() || u.observations == 0
                           ? 0.0
                           : std::min(1.0, double(s->second) / double(u.observations));
    const double score = hierarchy_score(prior, d, sup, config);
    if (score > best.score || (score == best.score && c->id < best.carrier)) {
      best.score = score;
      best.carrier = c->id;
      best.distance = d;
    }
  }
  // min_score is met at equality (docs/method.md: half the frames inside an
  // undescribed carrier type reach 0.65 exactly), up to the rounding of the sum.
  if (best.carrier == kNoNode || !(best.score >= config.min_score - 1e-9)) return std::nullopt;
  return best;
}

}  // namespace

std::vector<HierarchyChoice> shape_hierarchy(const std::vector<HierarchyInput>& fine,
                                             const std::map<NodeId, const MapNode*>& objects,
                                             const std::map<std::pair<NodeId, NodeId>, std::int64_t>& support,
                                             const InteractabilityMap& map, const HierarchyConfig& config,
                                             const std::map<NodeId, const MapNode*>& pool) {
  std::vector<HierarchyChoice> out;
  // Group children by their object.
  std::map<NodeId, std::vector<const MapNode*>> carriers, units;
  for (const auto& f : fine) {
    if (!f.node || f.parent == kNoNode) continue;
    const auto it = objects.find(f.parent);
    const std::string olabel = it != objects.end() && it->second ? it->second->label : "";
    const bool known = map.knows_object(olabel);
    if (f.node->role == Role::Carrier && (!known || map.carrier_feasible(olabel, f.node->label)))
      carriers[f.parent].push_back(f.node);
    else if (f.node->role == Role::Unit && (!known || map.unit_feasible(olabel, f.node->label)))
      units[f.parent].push_back(f.node);
  }
  // unit -> the carriers of the pool whose 2D mask held it in some frame.
  std::map<NodeId, std::vector<const MapNode*>> held;
  if (config.supported_carriers)
    for (const auto& [pair, count] : support) {
      const auto it = pool.find(pair.first);
      if (count > 0 && it != pool.end() && it->second) held[pair.second].push_back(it->second);
    }
  static const std::vector<const MapNode*> none;
  for (const auto& [o, us] : units) {
    const auto cit = carriers.find(o);
    const std::vector<const MapNode*>& own = cit != carriers.end() ? cit->second : none;
    for (const MapNode* u : us) {
      std::vector<const MapNode*> options = own;
      const auto hit = held.find(u->id);
      if (hit != held.end())
        for (const MapNode* c : hit->second)
          if (std::find(options.begin(), options.end(), c) == options.end()) options.push_back(c);
      if (auto best = best_carrier(*u, options, support, map, config)) out.push_back(*best);
    }
  }
  return out;
}

std::vector<HierarchyChoice> carriers_for_orphans(const std::vector<const MapNode*>& orphans,
                                                  const std::map<NodeId, const MapNode*>& carriers,
                                                  const std::map<std::pair<NodeId, NodeId>, std::int64_t>& support,
                                                  const InteractabilityMap& map, const HierarchyConfig& config) {
  std::map<NodeId, std::vector<const MapNode*>> held;  // unit -> carriers its mask lay inside
  for (const auto& [pair, count] : support) {
    const auto it = carriers.find(pair.first);
    if (count > 0 && it != carriers.end() && it->second) held[pair.second].push_back(it->second);
  }
  std::vector<HierarchyChoice> out;
  for (const MapNode* u : orphans) {
    const auto it = u ? held.find(u->id) : held.end();
    if (it == held.end()) continue;
    if (auto best = best_carrier(*u, it->second, support, map, config)) out.push_back(*best);
  }
  return out;
}

double share_inside(const std::vector<Eigen::Vector3f>& points, const Box3& box, double margin, int max_points) {
  if (points.empty() || box.is_empty()) return 0.0;
  const Eigen::Vector3d lo = box.min.array() - margin, hi = box.max.array() + margin;
  const std::size_t step = std::max<std::size_t>(1, points.size() / std::max(1, max_points));
  std::size_t in = 0, n = 0;
  for (std::size_t i = 0; i < points.size(); i += step, ++n) {
    const Eigen::Vector3d p = points[i].cast<double>();
    in += (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
  return double(in) / double(n);
}

namespace {

// The share of `child`'s sampled points inside `object`'s box grown by
// container_margin; 0 when the boxes lie further apart than the margin (the
// cheap bound before the points).
double held_share(const MapNode& object, const MapNode& child, const HierarchyConfig& config) {
  if (box_gap(object.box, child.box) > config.container_margin) return 0.0;
  return share_inside(child.points, object.box, config.container_margin, config.max_points);
}

}  // namespace

bool holds(const MapNode& object, const MapNode& child, const HierarchyConfig& config) {
  return held_share(object, child, config) >= config.container_share;
}

const CandidateState* holding_candidate(const MapNode& child, const MapNode& chosen,
                                        const std::vector<CandidateState>& candidates,
                                        const std::function<const MapNode*(NodeId)>& eligible, bool by_count,
                                        const HierarchyConfig& config) {
  if (holds(chosen, child, config)) return nullptr;
  const CandidateState* best = nullptr;
  for (const auto& c : candidates) {
    if (c.parent == kNoNode || c.parent == chosen.id || !(c.log_odds > 0)) continue;
    const MapNode* o = eligible(c.parent);
    if (!o || !holds(*o, child, config)) continue;
    const bool better = !best || (by_count ? c.top1 > best->top1 || (c.top1 == best->top1 && c.log_odds > best->log_odds)
                                           : c.decision() > best->decision());
    if (better) best = &c;
  }
  return best;
}

std::vector<ContainerChoice> containers_for_orphans(const std::vector<const MapNode*>& orphans,
                                                    const std::map<NodeId, const MapNode*>& objects,
                                                    const InteractabilityMap& map, const HierarchyConfig& config) {
  std::vector<ContainerChoice> out;
  for (const MapNode* f : orphans) {
    if (!f || (f->role != Role::Carrier && f->role != Role::Unit)) continue;
    ContainerChoice best;
    best.child = f->id;
    double best_volume = std::numeric_limits<double>::infinity();
    for (const auto& [id, o] : objects) {
      if (!o || id == f->id) continue;
      if (map.knows_object(o->label) && !(f->role == Role::Carrier ? map.carrier_feasible(o->label, f->label)
                                                                    : map.unit_feasible(o->label, f->label)))
        continue;
      const double share = held_share(*o, *f, config);
      if (!(share >= config.container_share)) continue;
      const double volume = o->box.volume();
      if (volume < best_volume || (volume == best_volume && share > best.share)) {
        best_volume = volume;
        best.object = id;
        best.share = share;
      }
    }
    if (best.object != kNoNode) out.push_back(best);
  }
  return out;
}

}  // namespace fsg
