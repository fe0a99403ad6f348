#include "engine/mapper.h"

#include "engine/association.h"
#include "engine/edge_candidates.h"
#include "engine/edge_remote_targets.h"
#include "engine/hierarchy.h"
#include "engine/lifting.h"
#include "engine/stopwatch.h"
#include "engine/visibility.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace fsg {

namespace {

std::set<std::string> words(const std::string& label) {
  std::set<std::string> out;
  std::istringstream in(normalise_label(label));
  std::string w;
  while (in >> w) {
    if (w.size() > 3 && w.back() == 's') w.pop_back();
    out.insert(w);
  }
  return out;
}

// An edge a rule made with no candidate distribution behind it: provisional,
// L = 0 (the orphan, contained and sole-target rules below).
Edge rule_edge(NodeId child, NodeId parent, EdgeKind kind, std::string relation, double posterior, double decision) {
  Edge e;
  e.child_id = child;
  e.parent_id = parent;
  e.kind = kind;
  e.relation = std::move(relation);
  e.posterior = posterior;
  e.log_odds = 0.0;
  e.decision = decision;
  e.status = EdgeStatus::Provisional;
  return e;
}

}  // namespace

double token_label_similarity(const std::string& a, const std::string& b) {
  if (normalise_label(a) == normalise_label(b)) return 1.0;
  const auto wa = words(a), wb = words(b);
  if (wa.empty() || wb.empty()) return 0.0;
  std::size_t common = 0;
  for (const auto& w : wa) common += wb.count(w);
  return double(common) / double(wa.size() + wb.size() - common);
}

Mapper::Mapper(EngineConfig config, InteractabilityMap map, CameraIntrinsics intrinsics, LabelSimilarityFn J)
    : config_(std::move(config)), map_(std::move(map)), K_(intrinsics), J_(std::move(J)) {
  if (!J_) J_ = token_label_similarity;
  hash_ = SpatialHash(config_.reconcile.grid_cell);
}

double Mapper::similarity(const std::string& a, const std::string& b) const {
  const auto key = a < b ? std::make_pair(a, b) : std::make_pair(b, a);
  const auto it = j_cache_.find(key);
  if (it != j_cache_.end()) return it->second;
  const double s = std::clamp(J_(a, b), 0.0, 1.0);
  j_cache_.emplace(key, s);
  return s;
}

const MapNode* Mapper::node(NodeId id) const {
  if (id < 1 || id > static_cast<NodeId>(nodes_.size())) return nullptr;
  return &nodes_[static_cast<std::size_t>(id - 1)];
}

NodeId Mapper::current(NodeId id) const {
  for (const MapNode* v = node(id); v && !v->alive(); v = node(id)) id = v->merged_into;
  return id;
}

double Mapper::existence(NodeId id) const {
  const MapNode* v = node(id);
  // What the store and the evaluation see: the model's posterior through the calibration map.
  return v ? config_.calibration.existence.apply(existence_probability(v->existence_sum, config_.existence)) : 0.0;
}

bool Mapper::tentative(NodeId id) const {
  const MapNode* v = node(id);
  // The model's own posterior, uncalibrated: the map changes no decision (engine/config.h).
  return !v || !v->alive() || existence_probability(v->existence_sum, config_.existence) < config_.existence.tentative_below;
}

void Mapper::relabel(MapNode& v) const {
  const Role role = v.role;
  v.label = choose_label(
      v.label_votes, [this, role](const std::string& l) { return map_.key_of(l, role); },
      config_.fusion.known_label_share, [this](const std::string& a, const std::string& b) { return similarity(a, b); },
      config_.fusion.label_pool_similarity,
      config_.fusion.part_words_lend_votes
          ? std::function<std::set<std::string>(const std::string&)>(
                [this](const std::string& l) { return map_.parts_named(l); })
          : std::function<std::set<std::string>(const std::string&)>());
}

void Mapper::touch(NodeId id) {
  touched_.insert(id);
  hash_.set(id, nodes_[static_cast<std::size_t>(id - 1)].box);
}

FrameReport Mapper::process(const Frame& frame) {
  FrameReport report;
  report.frame = frame.index;
  report.detections = static_cast<int>(frame.detections.size());
  if (frame.depth.width != K_.width || frame.depth.height != K_.height)
    throw std::invalid_argument("frame " + std::to_string(frame.index) + " (" + frame.frame_id + "): depth is " +
                                std::to_string(frame.depth.width) + "x" + std::to_string(frame.depth.height) +
                                ", the intrinsics say " + std::to_string(K_.width) + "x" + std::to_string(K_.height));
  const auto& dets = frame.detections;
  const std::size_t n = dets.size();

  // Roles: the front end's, else the map's.
  std::vector<Role> roles(n);
  std::vector<std::string> labels(n);
  for (std::size_t i = 0; i < n; ++i) {
    labels[i] = normalise_label(dets[i].label);
    roles[i] = dets[i].role && map_.may_take(labels[i], *dets[i].role) ? *dets[i].role : map_.role_of(labels[i]);
  }
  if (config_.candidates.parts_inside_objects) roles = parts_inside_objects(frame, roles, map_, config_.candidates);

  // Lifting.
  auto t0 = Clock::now();
  std::vector<LiftedMask> lifted(n);
  for (std::size_t i = 0; i < n; ++i) {
    lifted[i] = lift_mask(dets[i].mask, frame, K_, config_.lifting);
    report.lifted += lifted[i].ok;
  }
  times_.lifting += seconds_since(t0);

  // Node association, per role. A node's view (its points projected into
  // this frame and depth-tested) is computed once, when first needed.
  t0 = Clock::now();
  const Eigen::Matrix4d w2c = frame.camera_to_world.inverse();  // once per frame, for every node's projection
  std::map<NodeId, NodeView> views;
  const auto view_of = [&](const MapNode& v) -> const NodeView& {
    auto it = views.find(v.id);
    if (it == views.end())
      it = views.emplace(v.id, view_node(v.points, frame, w2c, K_, config_.association, v.voxel)).first;
    return it->second;
  };
  std::vector<NodeId> node_of(n, kNoNode);
  std::set<NodeId> in_merged;  // nodes a left-out merged detection covered: seen, though not fused
  const bool openfg = config_.ablation == Ablation::AssocOpenFG;
  const AssociationConfig& ac = config_.association;
  // Every gate passes only nodes whose box comes within tau_d <= max(tau_d_max,
  // tau_d_floor) of the detection's points (the compared centroid lies in the
  // node's box), so the spatial hash lists all candidates.
  const double reach = std::max(ac.tau_d_max, ac.tau_d_floor);
  for (Role role : {Role::Object, Role::Carrier, Role::Unit}) {
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < n; ++i)
      if (roles[i] == role && lifted[i].ok) rows.push_back(i);
    if (rows.empty()) continue;
    std::vector<NodeId> cols;
    std::map<NodeId, int> col_of;
    std::vector<WeightedPair> pairs;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const std::size_t i = rows[r];
      for (NodeId id : hash_.near(lifted[i].box, reach)) {
        const MapNode& v = nodes_[static_cast<std::size_t>(id - 1)];
        if (v.role != role || !v.alive()) continue;
        double score = 0;
        if (openfg) {
          const double iou3 = iou(lifted[i].box, v.box);
          if (!(iou3 > 0)) continue;
          score = ac.openfg_iou_weight * iou3 + (1.0 - ac.openfg_iou_weight) * similarity(labels[i], v.label);
          if (!(score >= ac.tau_ass)) continue;
        } else {
          ScoreTerms t;
          const double scale = ac.gate_uses_detection_size ? std::max(v.box.diagonal(), lifted[i].box.diagonal())
                                                           : v.box.diagonal();
          const double tau_d = distance_gate(scale, ac);
          t.dist = (lifted[i].centroid - v.centroid).norm();
          const bool visible = ac.visible_centroid == VisibleCentroid::Always ||
                               (ac.visible_centroid == VisibleCentroid::Truncated &&
                                touches_border(dets[i].box, K_, ac.border_margin));
          // A partial view's centroid can sit up to half the node's size away from μ_v.
          if (!(t.dist < (visible ? tau_d + 0.5 * v.box.diagonal() : tau_d))) continue;
          const NodeView& view = view_of(v);
          if (!view.box) continue;
          if (visible) t.dist = (lifted[i].centroid - view.visible_median).norm();
          t.iou = box_iou(dets[i].box, *view.box);
          if (!(t.iou > 0)) continue;
          t.cos = cosine(lifted[i].histogram, v.histogram);
          t.sem = similarity(labels[i], v.label);
          score = association_score(t, ac);
          if (gate(t, score, scale, ac) != GateResult::Pass) continue;
        }
        auto cit = col_of.find(v.id);
        if (cit == col_of.end()) {
          cit = col_of.emplace(v.id, static_cast<int>(cols.size())).first;
          cols.push_back(v.id);
        }
        pairs.push_back({static_cast<int>(r), cit->second, score});
      }
    }
    const auto match = max_weight_matching(static_cast<int>(rows.size()), static_cast<int>(cols.size()), pairs);
    const std::vector<char> merged =
        merged_detections(frame, rows, match, cols, lifted, role, view_of, role == Role::Carrier ? &in_merged : nullptr);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const std::size_t i = rows[r];
      if (merged[r]) {
        ++report.merged_detections;
        continue;
      }
      if (match[r] >= 0) {
        const NodeId id = cols[static_cast<std::size_t>(match[r])];
        MapNode& v = nodes_[static_cast<std::size_t>(id - 1)];
        fuse(v, labels[i], dets[i].score, lifted[i], frame.index, config_.fusion);
        v.frame_boxes[frame.index] = dets[i].box;
        relabel(v);
        node_of[i] = id;
        touch(id);
        ++report.matched;
      }
    }
    // New nodes after all matches of this role, in detection order.
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (match[r] >= 0 || merged[r]) continue;
      const std::size_t i = rows[r];
      const NodeId id = static_cast<NodeId>(nodes_.size()) + 1;
      nodes_.push_back(make_node(id, role, labels[i], dets[i].score, lifted[i], frame.index, config_.fusion));
      nodes_.back().frame_boxes[frame.index] = dets[i].box;
      relabel(nodes_.back());
      node_of[i] = id;
      touch(id);
      ++report.created;
    }
    if (ac.split_merged && !openfg && role == Role::Carrier)
      report.split_nodes += split_merged_nodes(frame, rows, match, cols, merged, node_of, lifted, [&](NodeId id) {
        const auto it = views.find(id);  // computed before this frame's fusion, or not at all
        return it == views.end() ? nullptr : &it->second;
      });
  }
  const Eigen::Vector3d cam = frame.camera_to_world.topRightCorner<3, 1>();
  const double image_area = double(K_.width) * double(K_.height);
  const ExistenceConfig& ec = config_.existence;
  std::set<NodeId> detected;
  for (std::size_t i = 0; i < n; ++i) {
    if (node_of[i] == kNoNode) continue;
    MapNode& v = nodes_[static_cast<std::size_t>(node_of[i] - 1)];
    delta_.nodes.insert(v.id);
    Observation o;
    o.node_id = v.id;
    o.frame = frame.index;
    o.box2d = dets[i].box;
    o.score = dets[i].score;
    o.camera_position = cam;
    const Eigen::Vector3d d = v.centroid - cam;
    o.view_direction = d.norm() > 0 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::Zero();
    delta_.observations.push_back(o);
    // Existence: this frame detected the node (the mask's size and depth set
    // how likely the detector was to see it; its score how likely it is a
    // false positive).
    const double area = double(lifted[i].sampled_pixels) * lifted[i].stride * lifted[i].stride;
    const double depth = (w2c.topLeftCorner<3, 3>() * lifted[i].centroid + w2c.topRightCorner<3, 1>()).z();
    set_existence(v, frame.index,
                  detection_evidence(miss_probability(area, depth, 0.0, image_area, ec), ec) +
                      score_evidence(dets[i].score, ec));
    // A mask cut by the image border shows part of the thing: no measure of its size.
    if (!touches_border(dets[i].box, K_, ac.border_margin)) v.mask_sizes[frame.index] = area * depth * depth;
    detected.insert(v.id);
    delta_.existence.insert(v.id);
  }
  // Existence: every other node the frame should have shown counts a miss.
  // A node association did not project is projected here with fewer points
  // (existence.max_points): a share and an area need fewer than a box does.
  AssociationConfig sparse = ac;
  sparse.projection_max_points = std::min(ac.projection_max_points, ec.max_points);
  for (MapNode& v : nodes_) {
    if (!v.alive() || detected.count(v.id) || !box_may_be_in_view(v.box, w2c, K_)) continue;
    // Inside a merged mask left out of association the detector did see it:
    // no miss (association.merged_seen_not_missed).
    if (ac.merged_seen_not_missed && in_merged.count(v.id)) continue;
    const auto cached = views.find(v.id);
    const NodeView view =
        cached != views.end() ? cached->second : view_node(v.points, frame, w2c, K_, sparse, v.voxel);
    const double area = expected_area(view, v.mask_sizes, ec);
    if (!should_have_seen(view, area, ec)) continue;
    const double p = miss_probability(area, view.confirmed_depth, 1.0 - view.visible_fraction(),
                                      image_area, ec);
    set_existence(v, frame.index, miss_evidence(p, ec));
    delta_.existence.insert(v.id);
  }
  times_.association += seconds_since(t0);

  // 2D edge candidates -> evidence -> re-solved distributions.
  t0 = Clock::now();
  const auto cands = edge_candidates(frame, roles, map_, config_.candidates);
  std::map<NodeId, std::vector<std::pair<NodeId, double>>> frame_pairs, remote_pairs;  // child -> (parent, s2d)
  for (const auto& c : cands) {
    const NodeId o = node_of[c.object], f = node_of[c.fine];
    if (o == kNoNode || f == kNoNode) continue;  // not reconstructed in 3D
    (c.kind == EdgeKind::Remote ? remote_pairs : frame_pairs)[f].emplace_back(o, c.s2d);
    ++report.edge_candidates;
    report.fallback_scores += c.fallback;
  }
  // Remote edges get the same temporal optimisation, in their own distribution
  // (a switch has a part parent, the wall plate, and a remote target, the light).
  for (const auto& [f, pairs] : remote_pairs) {
    EdgePosterior& p = remote_posteriors_[f];
    p.observe_frame(pairs);
    p.update(config_.edges);
  }
  for (const auto& [f, pairs] : frame_pairs) {
    EdgePosterior& p = posteriors_[f];
    p.observe_frame(pairs);
    p.update(config_.edges);
    snapshot_history(f, frame.index);
  }
  // Carrier <- unit containment in 2D: support for stage 4, and the per-frame
  // decision of the 2D-Hierarchy ablation.
  Containment inside(frame, config_.candidates);
  for (std::size_t u = 0; u < n; ++u) {
    if (roles[u] != Role::Unit || node_of[u] == kNoNode) continue;
    double best = -1;
    NodeId best_c = kNoNode;
    for (std::size_t c = 0; c < n; ++c) {
      if (roles[c] != Role::Carrier || node_of[c] == kNoNode) continue;
      if (!(map_.carrier_unit_prior(labels[c], labels[u]) > 0)) continue;
      if (!(std::min(dets[c].score, dets[u].score) > config_.candidates.tau_det)) continue;
      const double g = inside(u, c);
      if (!(g > config_.candidates.tau_geo)) continue;
      support_[{node_of[c], node_of[u]}] += 1;
      if (g > best) {
        best = g;
        best_c = node_of[c];
      }
    }
    if (best_c != kNoNode) carrier_2d_[node_of[u]] = best_c;
  }
  times_.edges += seconds_since(t0);
  ++frames_processed_;
  last_frame_ = frame.index;
  const ReconcileConfig& rc = config_.reconcile;
  if (rc.enabled && rc.every_frames > 0 && frames_processed_ % rc.every_frames == 0) {
    const std::set<NodeId> todo = std::move(touched_);
    touched_.clear();
    report.merged = reconcile(todo, frame.index);
  }
  return report;
}

// A detection whose box covers the projections of two nodes of its role
// that lie side by side in the image (projected boxes overlapping by IoU <=
// merged_max_overlap) and were detected apart in some frame (two things the
// front end has told apart before) is two things seen as one (adjacent
// drawers, bottles in a row): fusing it would make one node of two, starting
// one would add a node that is neither. It is left out of association.
// "Covers" a node: at least merged_cover of the node's projected box lies
// inside the detection's box, and that box is at least merged_min_share of
// the detection's. The two nodes that make a detection two things go into `seen`.
std::vector<char> Mapper::merged_detections(const Frame& frame, const std::vector<std::size_t>& rows,
                                            const std::vector<int>& match, const std::vector<NodeId>& cols,
                                            const std::vector<LiftedMask>& lifted, Role role,
                                            const std::function<const NodeView&(const MapNode&)>& view_of,
                                            std::set<NodeId>* seen) const {
  const AssociationConfig& ac = config_.association;
  std::vector<char> out(rows.size(), 0);
  if (!ac.merged_guard || config_.ablation == Ablation::AssocOpenFG) return out;
  std::set<NodeId> matched;
  for (int m : match)
    if (m >= 0) matched.insert(cols[static_cast<std::size_t>(m)]);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Detection& d = frame.detections[rows[r]];
    const double det_area = std::max(0.0, d.box[2] - d.box[0]) * std::max(0.0, d.box[3] - d.box[1]);
    if (!(det_area > 0)) continue;
    const NodeId own = match[r] >= 0 ? cols[static_cast<std::size_t>(match[r])] : kNoNode;
    std::vector<std::pair<const MapNode*, Eigen::Vector4d>> covered;  // with the projected box
    if (own != kNoNode) {
      const NodeView& view = view_of(*node(own));
      if (view.box) covered.emplace_back(node(own), *view.box);
    }
    for (NodeId id : hash_.near(lifted[rows[r]].box, 0.0)) {
      const MapNode& v = nodes_[static_cast<std::size_t>(id - 1)];
      if (id == own || v.role != role || !v.alive() || matched.count(id) || tentative(id)) continue;
      const NodeView& view = view_of(v);
      if (!view.box) continue;
      const Eigen::Vector4d& b = *view.box;
      const double area = (b[2] - b[0]) * (b[3] - b[1]);
      if (!(area >= ac.merged_min_share * det_area)) continue;
      const double iw = std::min(b[2], d.box[2]) - std::max(b[0], d.box[0]);
      const double ih = std::min(b[3], d.box[3]) - std::max(b[1], d.box[1]);
      if (iw > 0 && ih > 0 && iw * ih >= ac.merged_cover * area) covered.emplace_back(&v, b);
    }
    // Two of them side by side in the image, known apart: two things. (Two
    // nodes projecting onto the same pixels are more likely one thing
    // reported twice, which existence sorts out.)
    for (std::size_t a = 0; a < covered.size() && !out[r]; ++a)
      for (std::size_t b = a + 1; b < covered.size() && !out[r]; ++b)
        if (box_iou(covered[a].second, covered[b].second) <= ac.merged_max_overlap &&
            share_a_frame(covered[a].first->frames, covered[b].first->frames)) {
          out[r] = 1;
          if (seen) seen->insert({covered[a].first->id, covered[b].first->id});
        }
  }
  return out;
}

void Mapper::snapshot_history(NodeId child, FrameIndex frame) {
  delta_.children.insert(child);
  for (const auto& c : posteriors_.at(child).candidates())
    delta_.history.push_back({child, frame, c.parent, c.z, c.log_odds});
}

std::vector<NodeId> Mapper::fine_nodes() const {
  std::vector<NodeId> out;
  for (const auto& [f, p] : posteriors_) {
    (void)p;
    out.push_back(f);
  }
  for (const auto& [f, p] : remote_posteriors_) {
    (void)p;
    if (!posteriors_.count(f)) out.push_back(f);
  }
  return out;
}

std::optional<EdgeDecision> Mapper::decide(const EdgePosterior& p) const {
  const bool by_count = config_.ablation == Ablation::NoGoCount;
  const auto established = [this](NodeId id) { return !tentative(id); };
  if (auto d = p.decide(config_.edges, by_count, established)) return d;
  return p.decide(config_.edges, by_count, [this](NodeId id) {
    const MapNode* v = node(id);
    return v && v->alive();
  });
}

std::vector<Edge> Mapper::edges(bool shaped) const {
  std::vector<Edge> out;
  std::map<NodeId, std::size_t> edge_of;
  std::vector<HierarchyInput> fine;
  std::map<NodeId, const MapNode*> objects;
  const bool holding = shaped && config_.hierarchy.holding_parent && config_.ablation != Ablation::Hierarchy2D;
  for (const auto& [f, p] : posteriors_) {
    auto d = decide(p);
    if (!d) continue;
    const MapNode* child = node(f);
    if (holding) holding_parent(*child, p, *d);
    Edge e;
    e.child_id = f;
    e.parent_id = d->parent;
    e.kind = EdgeKind::Part;
    e.relation = map_.relation(child->label, Role::Object);
    e.posterior = d->z;
    e.log_odds = d->log_odds;
    e.decision = d->decision;
    e.status = d->provisional ? EdgeStatus::Provisional : EdgeStatus::Confirmed;
    edge_of[f] = out.size();
    out.push_back(e);
    // A tentative carrier takes no units in stage 4 (it keeps its own edge).
    if (child->role != Role::Carrier || !tentative(f)) fine.push_back({child, d->parent});
    objects[d->parent] = node(d->parent);
  }
  if (!shaped) {
    append_remote_edges(out);
    return out;
  }
  auto t0 = Clock::now();
  if (config_.ablation == Ablation::Hierarchy2D) {
    for (const auto& [u, c] : carrier_2d_) {
      const auto it = edge_of.find(u);
      if (it == edge_of.end() || tentative(c)) continue;
      out[it->second].parent_id = c;
      out[it->second].relation = map_.relation(node(u)->label, Role::Carrier);
    }
  } else {
    std::map<NodeId, const MapNode*> pool;  // carriers that may take units (as for orphans)
    if (config_.hierarchy.supported_carriers)
      for (const MapNode& v : nodes_)
        if (v.alive() && v.role == Role::Carrier && !tentative(v.id)) pool[v.id] = &v;
    for (const auto& ch : shape_hierarchy(fine, objects, support_, map_, config_.hierarchy, pool)) {
      Edge& e = out[edge_of.at(ch.unit)];
      e.parent_id = ch.carrier;
      e.relation = map_.relation(node(ch.unit)->label, Role::Carrier);
      e.decision = ch.score;
    }
    if (config_.hierarchy.orphan_units) append_orphan_edges(out, edge_of);
    if (config_.hierarchy.contained_orphans) append_contained_edges(out);
  }
  times_.hierarchy += seconds_since(t0);
  append_remote_edges(out);
  return out;
}

// Stage 4 (hierarchy.holding_parent; hierarchy.h): the chosen object must
// hold the child, else a candidate that does takes its place, provisional.
void Mapper::holding_parent(const MapNode& child, const EdgePosterior& p, EdgeDecision& d) const {
  const MapNode* chosen = node(d.parent);
  if (!chosen) return;
  const CandidateState* best = holding_candidate(
      child, *chosen, p.candidates(), [this](NodeId id) { return tentative(id) ? nullptr : node(id); },
      config_.ablation == Ablation::NoGoCount, config_.hierarchy);
  if (!best) return;
  d.parent = best->parent;
  d.log_odds = best->log_odds;
  d.z = best->z;
  d.decision = best->decision();
  d.provisional = true;
}

// A unit detected only in frames without its object has no candidate parent
// (stage 3 pairs fine parts with objects), yet its mask lay inside a
// carrier's: stage 4's score over those carriers gives it one. Such an edge
// has no distribution: L = 0, so it is provisional (as the reference marks
// an edge whose L <= 0), and its posterior and decision are the score.
void Mapper::append_orphan_edges(std::vector<Edge>& out, const std::map<NodeId, std::size_t>& edge_of) const {
  std::vector<const MapNode*> orphans;
  std::map<NodeId, const MapNode*> carriers;
  for (const MapNode& v : nodes_) {
    if (!v.alive()) continue;
    if (v.role == Role::Unit && !edge_of.count(v.id)) orphans.push_back(&v);
    if (v.role == Role::Carrier && !tentative(v.id)) carriers[v.id] = &v;
  }
  for (const auto& ch : carriers_for_orphans(orphans, carriers, support_, map_, config_.hierarchy)) {
    out.push_back(rule_edge(ch.unit, ch.carrier, EdgeKind::Part, map_.relation(node(ch.unit)->label, Role::Carrier),
                            ch.score, ch.score));
  }
}

// A carrier or unit that no stage gave a part edge (its object never passed
// stage 1 with it in one frame) takes the object that holds it in 3D, if any.
// Like an orphan unit's edge it has no distribution: provisional, L = 0, its
// posterior and decision the share of its points inside the object's box.
void Mapper::append_contained_edges(std::vector<Edge>& out) const {
  std::set<NodeId> has_parent;
  for (const Edge& e : out) has_parent.insert(e.child_id);
  std::vector<const MapNode*> orphans;
  std::map<NodeId, const MapNode*> objects;
  for (const MapNode& v : nodes_) {
    if (!v.alive()) continue;
    if ((v.role == Role::Carrier || v.role == Role::Unit) && !has_parent.count(v.id)) orphans.push_back(&v);
    if (v.role == Role::Object && !tentative(v.id)) objects[v.id] = &v;
  }
  for (const auto& ch : containers_for_orphans(orphans, objects, map_, config_.hierarchy)) {
    out.push_back(rule_edge(ch.child, ch.object, EdgeKind::Part, map_.relation(node(ch.child)->label, Role::Object),
                            ch.share, ch.share));
  }
}

void Mapper::append_remote_edges(std::vector<Edge>& out) const {
  for (const auto& [f, p] : remote_posteriors_) {
    const auto d = decide(p);
    if (!d) continue;
    Edge e;
    e.child_id = f;
    e.parent_id = d->parent;
    e.kind = EdgeKind::Remote;
    e.relation = map_.remote_relation(node(f)->label);
    e.posterior = d->z;
    e.log_odds = d->log_odds;
    e.decision = d->decision;
    e.status = d->provisional ? EdgeStatus::Provisional : EdgeStatus::Confirmed;
    out.push_back(e);
  }
  if (config_.edges.sole_remote_target) append_sole_target_edges(out);
}

// A remote unit no frame showed with a target: the scene's only object it may
// operate (engine/edge_remote_targets.h). No evidence either way from 2D: a
// provisional edge, L = 0, posterior 0.5.
void Mapper::append_sole_target_edges(std::vector<Edge>& out) const {
  std::set<NodeId> has_remote;
  for (const Edge& e : out)
    if (e.kind == EdgeKind::Remote) has_remote.insert(e.child_id);
  std::vector<const MapNode*> units;
  std::map<NodeId, const MapNode*> objects;
  for (const MapNode& v : nodes_) {
    if (!v.alive()) continue;
    if (v.role == Role::Unit && !has_remote.count(v.id)) units.push_back(&v);
    if (v.role == Role::Object && !tentative(v.id)) objects[v.id] = &v;
  }
  for (const auto& t : sole_remote_targets(units, objects, map_)) {
    out.push_back(rule_edge(t.unit, t.target, EdgeKind::Remote, map_.remote_relation(node(t.unit)->label), 0.5, 0.0));
  }
}

std::size_t Mapper::edge_count() const {
  std::size_t n = 0;
  for (const auto& [f, p] : posteriors_) {
    (void)f;
    for (const auto& c : p.candidates())
      if (c.parent != kNoNode && std::isfinite(c.log_z)) {
        ++n;
        break;
      }
  }
  return n;
}

std::vector<Candidate> Mapper::candidates(NodeId child) const {
  std::vector<Candidate> out;
  const auto it = posteriors_.find(child);
  if (it == posteriors_.end()) return out;
  for (const auto& c : it->second.candidates()) {
    if (!std::isfinite(c.log_z)) continue;  // observed but not yet solved
    out.push_back({child, c.parent, c.z, c.log_odds, c.observations, c.decision()});
  }
  calibrate_candidates(out, config_.calibration.edges);  // as stored; decisions use the solver's z
  return out;
}

Node Mapper::describe(const MapNode& v) const {
  Node nd;
  nd.id = v.id;
  nd.role = v.role;
  nd.label = v.label;
  nd.score = v.score();
  nd.centroid = v.centroid;
  nd.box = v.box;
  nd.point_count = static_cast<std::int64_t>(v.points.size());
  nd.observation_count = v.observations;
  nd.first_frame = v.first_frame;
  nd.last_frame = v.last_frame;
  nd.status = v.alive() ? NodeStatus::Active : NodeStatus::Retired;
  nd.existence = existence(v.id);
  nd.tentative = tentative(v.id);
  return nd;
}

SceneGraph Mapper::graph(bool with_geometry, bool shaped) const {
  SceneGraph g;
  for (const MapNode& v : nodes_) {
    g.nodes.push_back(describe(v));
    if (with_geometry) {
      PointCloud pc;
      pc.xyz = v.points;
      pc.rgb.assign(v.colors.begin(), v.colors.end());
      g.geometry.emplace_back(v.id, std::move(pc));
    }
  }
  g.edges = edges(shaped);
  for (const auto& [f, p] : posteriors_) {
    (void)p;
    for (const auto& c : candidates(f)) g.candidates.push_back(c);
  }
  return g;
}

MapperDelta Mapper::take_delta() {
  MapperDelta d;
  std::swap(d, delta_);
  return d;
}

}  // namespace fsg
