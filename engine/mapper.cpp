#include "engine/mapper.h"

#include "engine/association.h"
#include "engine/edge_candidates.h"
#include "engine/hierarchy.h"
#include "engine/lifting.h"
#include "engine/state_codec.h"
#include "engine/visibility.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace fsg {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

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
  return v ? existence_probability(v->existence_sum, config_.existence) : 0.0;
}

bool Mapper::tentative(NodeId id) const {
  const MapNode* v = node(id);
  return !v || !v->alive() || existence(id) < config_.existence.tentative_below;
}

void Mapper::relabel(MapNode& v) const {
  const Role role = v.role;
  v.label = choose_label(
      v.label_votes, [this, role](const std::string& l) { return map_.key_of(l, role); },
      config_.fusion.known_label_share);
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
  std::map<NodeId, NodeView> views;
  const auto view_of = [&](const MapNode& v) -> const NodeView& {
    auto it = views.find(v.id);
    if (it == views.end()) it = views.emplace(v.id, view_node(v.points, frame, K_, config_.association, v.voxel)).first;
    return it->second;
  };
  std::vector<NodeId> node_of(n, kNoNode);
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
    const std::vector<char> merged = merged_detections(frame, rows, match, cols, lifted, role, view_of);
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
      relabel(nodes_.back());
      node_of[i] = id;
      touch(id);
      ++report.created;
    }
  }
  const Eigen::Vector3d cam = frame.camera_to_world.topRightCorner<3, 1>();
  const Eigen::Matrix4d w2c = frame.camera_to_world.inverse();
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
    // how likely the detector was to see it).
    const double area = double(lifted[i].sampled_pixels) * lifted[i].stride * lifted[i].stride;
    const double depth = (w2c.topLeftCorner<3, 3>() * lifted[i].centroid + w2c.topRightCorner<3, 1>()).z();
    set_existence(v, frame.index, detection_evidence(miss_probability(area, depth, 0.0, image_area, ec), ec));
    detected.insert(v.id);
    delta_.existence.insert(v.id);
  }
  // Existence: every other node the frame should have shown counts a miss.
  // A node association did not project is projected here with fewer points
  // (existence.max_points): a share and an area need fewer than a box does.
  AssociationConfig sparse = ac;
  sparse.projection_max_points = std::min(ac.projection_max_points, ec.max_points);
  for (MapNode& v : nodes_) {
    if (!v.alive() || detected.count(v.id) || !box_may_be_in_view(v.box, frame, K_)) continue;
    const auto cached = views.find(v.id);
    const NodeView view =
        cached != views.end() ? cached->second : view_node(v.points, frame, K_, sparse, v.voxel);
    if (!should_have_seen(view, ec)) continue;
    const double p = miss_probability(view.confirmed_area, view.confirmed_depth, 1.0 - view.visible_fraction(),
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
  for (std::size_t u = 0; u < n; ++u) {
    if (roles[u] != Role::Unit || node_of[u] == kNoNode) continue;
    double best = -1;
    NodeId best_c = kNoNode;
    for (std::size_t c = 0; c < n; ++c) {
      if (roles[c] != Role::Carrier || node_of[c] == kNoNode) continue;
      if (!(map_.carrier_unit_prior(labels[c], labels[u]) > 0)) continue;
      if (!(std::min(dets[c].score, dets[u].score) > config_.candidates.tau_det)) continue;
      const double g = camc(dets[u].mask, dets[c].mask, config_.candidates.dilation);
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
    t0 = Clock::now();
    const std::set<NodeId> todo = std::move(touched_);
    touched_.clear();
    report.merged = reconcile(todo, frame.index);
    times_.reconciliation += seconds_since(t0);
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
// the detection's.
std::vector<char> Mapper::merged_detections(const Frame& frame, const std::vector<std::size_t>& rows,
                                            const std::vector<int>& match, const std::vector<NodeId>& cols,
                                            const std::vector<LiftedMask>& lifted, Role role,
                                            const std::function<const NodeView&(const MapNode&)>& view_of) const {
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
            share_a_frame(covered[a].first->frames, covered[b].first->frames))
          out[r] = 1;
  }
  return out;
}

void Mapper::snapshot_history(NodeId child, FrameIndex frame) {
  delta_.children.insert(child);
  for (const auto& c : posteriors_.at(child).candidates())
    delta_.history.push_back({child, frame, c.parent, c.z, c.log_odds});
}

int Mapper::reconcile_all() {
  if (!config_.reconcile.enabled) return 0;
  const auto t0 = Clock::now();
  std::set<NodeId> all;
  for (const MapNode& v : nodes_)
    if (v.alive()) all.insert(v.id);
  touched_.clear();
  const int merged = reconcile(all, last_frame_);
  times_.reconciliation += seconds_since(t0);
  return merged;
}

// Rounds until nothing merges: each round compares the `todo` nodes with
// their neighbours, orders the passing pairs (strongest containment first,
// then ids) and merges them greedily, each node at most once per round; the
// survivors are the next round's todo.
int Mapper::reconcile(const std::set<NodeId>& todo_in, FrameIndex frame) {
  const ReconcileConfig& rc = config_.reconcile;
  const auto J = [this](const std::string& a, const std::string& b) { return similarity(a, b); };
  std::set<NodeId> todo = todo_in;
  int merged = 0;
  while (!todo.empty()) {
    std::set<std::pair<NodeId, NodeId>> seen;
    struct Passing {
      double strength;
      NodeId a, b;
    };
    std::vector<Passing> passing;
    for (NodeId a : todo) {
      const MapNode* va = node(a);
      if (!va || !va->alive()) continue;
      for (NodeId b : hash_.near(va->box, rc.neighbour_margin)) {
        if (b == a) continue;
        const MapNode& vb = nodes_[static_cast<std::size_t>(b - 1)];
        if (!vb.alive() || (vb.role != va->role && (vb.role == Role::Object || va->role == Role::Object))) continue;
        const auto key = std::minmax(a, b);
        if (!seen.insert(key).second) continue;
        const MergeEvidence e = merge_evidence(*node(key.first), *node(key.second), J, rc);
        if (e.merge) passing.push_back({e.containment + e.reverse, key.first, key.second});
      }
    }
    std::sort(passing.begin(), passing.end(), [](const Passing& x, const Passing& y) {
      return x.strength != y.strength ? x.strength > y.strength : std::tie(x.a, x.b) < std::tie(y.a, y.b);
    });
    std::set<NodeId> used, next;
    for (const Passing& p : passing) {
      if (used.count(p.a) || used.count(p.b)) continue;
      used.insert(p.a);
      used.insert(p.b);
      const MapNode& a = *node(p.a);
      const MapNode& b = *node(p.b);
      // The survivor: more observations, then the lower id.
      const bool keep_a = a.observations != b.observations ? a.observations > b.observations : a.id < b.id;
      const NodeId keep = keep_a ? p.a : p.b, gone = keep_a ? p.b : p.a;
      merge_nodes(keep, gone, frame);
      next.insert(keep);
      ++merged;
    }
    todo = std::move(next);
  }
  return merged;
}

void Mapper::merge_nodes(NodeId keep, NodeId gone, FrameIndex frame) {
  MapNode& k = nodes_[static_cast<std::size_t>(keep - 1)];
  MapNode& g = nodes_[static_cast<std::size_t>(gone - 1)];
  absorb(k, g, config_.fusion);
  relabel(k);
  hash_.erase(gone);
  hash_.set(keep, k.box);
  // Its own candidate-parent distributions join the survivor's.
  std::set<NodeId> changed;
  for (auto* posteriors : {&posteriors_, &remote_posteriors_}) {
    const auto it = posteriors->find(gone);
    if (it == posteriors->end()) continue;
    const auto kt = posteriors->find(keep);
    if (kt == posteriors->end()) (*posteriors)[keep] = std::move(it->second);
    else kt->second.absorb_child(it->second, config_.edges);
    posteriors->erase(gone);
    if (posteriors == &posteriors_) changed.insert(keep);
  }
  // As a candidate parent of other children.
  for (auto& [child, p] : posteriors_)
    if (p.merge_parent(gone, keep)) changed.insert(child);
  for (auto& [child, p] : remote_posteriors_) p.merge_parent(gone, keep);
  // 2D containment support and the 2D-Hierarchy decisions.
  std::map<std::pair<NodeId, NodeId>, std::int64_t> moved;
  for (auto it = support_.begin(); it != support_.end();) {
    if (it->first.first != gone && it->first.second != gone) {
      ++it;
      continue;
    }
    const NodeId c = it->first.first == gone ? keep : it->first.first;
    const NodeId u = it->first.second == gone ? keep : it->first.second;
    moved[{c, u}] += it->second;
    it = support_.erase(it);
  }
  for (const auto& [key, count] : moved) support_[key] += count;
  if (const auto it = carrier_2d_.find(gone); it != carrier_2d_.end()) {
    carrier_2d_.try_emplace(keep, it->second);
    carrier_2d_.erase(it);
  }
  for (auto& [u, c] : carrier_2d_)
    if (c == gone) c = keep;
  for (NodeId child : changed) snapshot_history(child, frame);
  const NodeMerge m{gone, keep, frame};
  merges_.push_back(m);
  delta_.merges.push_back(m);
  delta_.nodes.insert(keep);
  delta_.nodes.insert(gone);
  delta_.existence.insert(keep);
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
  for (const auto& [f, p] : posteriors_) {
    const auto d = decide(p);
    if (!d) continue;
    const MapNode* child = node(f);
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
    for (const auto& ch : shape_hierarchy(fine, objects, support_, map_, config_.hierarchy)) {
      Edge& e = out[edge_of.at(ch.unit)];
      e.parent_id = ch.carrier;
      e.relation = map_.relation(node(ch.unit)->label, Role::Carrier);
      e.decision = ch.score;
    }
  }
  times_.hierarchy += seconds_since(t0);
  append_remote_edges(out);
  return out;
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

// ---- state snapshot (resume) ----

namespace {
constexpr std::uint32_t kStateMagic = 0x46534745;  // "FSGE"
constexpr std::uint32_t kStateVersion = 3;  // 2: top-1 counts, remote posteriors; 3: existence, merges

void write_posteriors(StateWriter& w, const std::map<NodeId, EdgePosterior>& posteriors) {
  w.u64(posteriors.size());
  for (const auto& [f, p] : posteriors) {
    w.i64(f);
    w.u64(p.candidates().size());
    for (const auto& c : p.candidates()) {
      w.i64(c.parent);
      w.f64(c.log_odds);
      w.i64(c.observations);
      w.i64(c.top1);
      w.f64(c.z);
      w.f64(c.log_z);
    }
  }
}

std::map<NodeId, EdgePosterior> read_posteriors(StateReader& r) {
  std::map<NodeId, EdgePosterior> out;
  const std::uint64_t n = r.count(16);
  for (std::uint64_t i = 0; i < n; ++i) {
    EdgePosterior& p = out[r.i64()];
    const std::uint64_t nc = r.count(48);
    for (std::uint64_t k = 0; k < nc; ++k) {
      CandidateState c;
      c.parent = r.i64();
      c.log_odds = r.f64();
      c.observations = r.i64();
      c.top1 = r.i64();
      c.z = r.f64();
      c.log_z = r.f64();
      p.mutable_candidates().push_back(c);
    }
  }
  return out;
}
}  // namespace

std::vector<std::uint8_t> Mapper::save_state(bool with_points) const {
  StateWriter w;
  w.u32(kStateMagic);
  w.u32(kStateVersion);
  w.u32(with_points ? 1 : 0);
  w.i64(frames_processed_);
  w.u64(nodes_.size());
  for (const MapNode& v : nodes_) {
    w.i64(v.id);
    w.i64(static_cast<std::int64_t>(v.role));
    w.u64(v.label_votes.size());
    for (const auto& [l, s] : v.label_votes) {
      w.str(l);
      w.f64(s);
    }
    w.str(v.label);
    w.f64(v.score_sum);
    if (with_points) {
      w.u64(v.points.size());
      for (const auto& p : v.points) {
        w.f32(p.x());
        w.f32(p.y());
        w.f32(p.z());
      }
      w.u64(v.colors.size());
      for (const auto& c : v.colors) w.bytes(c.data(), 3);
    }
    w.f64(v.voxel);
    for (int a = 0; a < 3; ++a) w.f64(v.centroid[a]);
    for (int a = 0; a < 3; ++a) w.f64(v.box.min[a]);
    for (int a = 0; a < 3; ++a) w.f64(v.box.max[a]);
    w.u64(v.histogram.size());
    for (float h : v.histogram) w.f32(h);
    w.i64(v.observations);
    w.i64(v.first_frame);
    w.i64(v.last_frame);
    w.u64(v.frames.size());
    for (FrameIndex f : v.frames) w.i64(f);
    w.u64(v.existence.size());
    for (const auto& [f, e] : v.existence) {
      w.i64(f);
      w.f64(e);
    }
    w.i64(v.merged_into);
  }
  w.i64(last_frame_);
  w.u64(merges_.size());
  for (const NodeMerge& m : merges_) {
    w.i64(m.old_id);
    w.i64(m.survivor_id);
    w.i64(m.frame);
  }
  w.u64(touched_.size());
  for (NodeId id : touched_) w.i64(id);
  write_posteriors(w, posteriors_);
  write_posteriors(w, remote_posteriors_);
  w.u64(support_.size());
  for (const auto& [k, v] : support_) {
    w.i64(k.first);
    w.i64(k.second);
    w.i64(v);
  }
  w.u64(carrier_2d_.size());
  for (const auto& [u, c] : carrier_2d_) {
    w.i64(u);
    w.i64(c);
  }
  return w.take();
}

void Mapper::load_state(const std::vector<std::uint8_t>& bytes, const std::function<PointCloud(NodeId)>& points) {
  StateReader r(bytes, "engine state");
  if (r.u32() != kStateMagic) throw std::invalid_argument("engine state: not an fsg engine snapshot");
  if (r.u32() != kStateVersion)
    throw std::invalid_argument("engine state: snapshot from another fsg version (ingest again without --resume)");
  const bool with_points = r.u32() != 0;
  if (!with_points && !points) throw std::invalid_argument("engine state: snapshot without points needs a point source");
  Mapper fresh(config_, map_, K_, J_);
  fresh.frames_processed_ = r.i64();
  const std::uint64_t nn = r.count(64);
  for (std::uint64_t i = 0; i < nn; ++i) {
    MapNode v;
    v.id = r.i64();
    if (v.id != static_cast<NodeId>(i + 1)) throw std::invalid_argument("engine state: node ids out of order");
    const auto role = r.i64();
    if (role < 0 || role > 2) throw std::invalid_argument("engine state: bad role");
    v.role = static_cast<Role>(role);
    const std::uint64_t nv = r.count(16);
    for (std::uint64_t k = 0; k < nv; ++k) {
      std::string l = r.str();
      v.label_votes[l] = r.f64();
    }
    v.label = r.str();
    v.score_sum = r.f64();
    if (with_points) {
      const std::uint64_t np = r.count(12);
      v.points.resize(np);
      for (auto& p : v.points) {
        p.x() = r.f32();
        p.y() = r.f32();
        p.z() = r.f32();
      }
      const std::uint64_t nc = r.count(3);
      v.colors.resize(nc);
      for (auto& c : v.colors) r.bytes(c.data(), 3);
    } else {
      PointCloud pc = points(v.id);
      v.points = std::move(pc.xyz);
      v.colors.assign(pc.rgb.begin(), pc.rgb.end());
    }
    v.voxel = r.f64();
    for (int a = 0; a < 3; ++a) v.centroid[a] = r.f64();
    for (int a = 0; a < 3; ++a) v.box.min[a] = r.f64();
    for (int a = 0; a < 3; ++a) v.box.max[a] = r.f64();
    const std::uint64_t nh = r.count(4);
    v.histogram.resize(nh);
    for (float& h : v.histogram) h = r.f32();
    v.observations = r.i64();
    v.first_frame = r.i64();
    v.last_frame = r.i64();
    const std::uint64_t nf = r.count(8);
    v.frames.resize(nf);
    for (FrameIndex& f : v.frames) f = r.i64();
    const std::uint64_t ne = r.count(16);
    for (std::uint64_t k = 0; k < ne; ++k) {
      const FrameIndex f = r.i64();
      set_existence(v, f, r.f64());
    }
    v.merged_into = r.i64();
    if (v.merged_into < 0 || v.merged_into > static_cast<NodeId>(nn) || v.merged_into == v.id)
      throw std::invalid_argument("engine state: node " + std::to_string(v.id) + " merged into an unknown node");
    v.reindex();
    fresh.nodes_.push_back(std::move(v));
  }
  fresh.last_frame_ = r.i64();
  const std::uint64_t nm = r.count(24);
  for (std::uint64_t i = 0; i < nm; ++i) {
    NodeMerge m;
    m.old_id = r.i64();
    m.survivor_id = r.i64();
    m.frame = r.i64();
    fresh.merges_.push_back(m);
  }
  const std::uint64_t nt = r.count(8);
  for (std::uint64_t i = 0; i < nt; ++i) fresh.touched_.insert(r.i64());
  fresh.posteriors_ = read_posteriors(r);
  fresh.remote_posteriors_ = read_posteriors(r);
  const std::uint64_t ns = r.count(24);
  for (std::uint64_t i = 0; i < ns; ++i) {
    const NodeId c = r.i64(), u = r.i64();
    fresh.support_[{c, u}] = r.i64();
  }
  const std::uint64_t n2 = r.count(16);
  for (std::uint64_t i = 0; i < n2; ++i) {
    const NodeId u = r.i64();
    fresh.carrier_2d_[u] = r.i64();
  }
  r.finish();
  nodes_ = std::move(fresh.nodes_);
  last_frame_ = fresh.last_frame_;
  merges_ = std::move(fresh.merges_);
  touched_ = std::move(fresh.touched_);
  hash_.clear();
  for (const MapNode& v : nodes_)
    if (v.alive()) hash_.set(v.id, v.box);
  posteriors_ = std::move(fresh.posteriors_);
  remote_posteriors_ = std::move(fresh.remote_posteriors_);
  support_ = std::move(fresh.support_);
  carrier_2d_ = std::move(fresh.carrier_2d_);
  frames_processed_ = fresh.frames_processed_;
  delta_ = MapperDelta{};
}

}  // namespace fsg
