#include "engine/eval/evaluation.h"

#include "engine/eval/hungarian.h"
#include "engine/eval/relation_similarity.h"
#include "engine/labels/label_similarity.h"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

namespace fsg::eval {
namespace {

std::unordered_map<NodeId, std::size_t> index_of(const SceneGraph& g) {
  std::unordered_map<NodeId, std::size_t> m;
  for (std::size_t i = 0; i < g.nodes.size(); ++i) m[g.nodes[i].id] = i;
  return m;
}

std::vector<std::string> distinct(std::vector<std::string> v) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (auto& s : v)
    if (seen.insert(s).second) out.push_back(std::move(s));
  return out;
}

// Label hits are asked for many times with the same pair: cache them.
class HitCache {
 public:
  HitCache(const LabelSimilarity& l, std::vector<std::string> vocab, std::size_t k, double threshold)
      : l_(l), vocab_(std::move(vocab)), k_(k), threshold_(threshold) {}
  bool hit(const std::string& predicted, const std::string& truth) {
    const auto key = std::make_pair(predicted, truth);
    const auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
    const bool h = l_.vocabulary_hit(predicted, truth, vocab_, k_, threshold_);
    cache_.emplace(key, h);
    return h;
  }

 private:
  const LabelSimilarity& l_;
  std::vector<std::string> vocab_;
  std::size_t k_;
  double threshold_;
  std::map<std::pair<std::string, std::string>, bool> cache_;
};

void count(Recall& r, bool hit) {
  ++r.total;
  r.hits += hit ? 1 : 0;
}

}  // namespace

std::vector<char> tabletop_flags(const SceneGraph& g, double tabletop_extent) {
  const auto idx = index_of(g);
  std::unordered_map<NodeId, NodeId> part_parent;
  for (const Edge& e : g.edges)
    if (e.kind == EdgeKind::Part && idx.count(e.parent_id)) part_parent.emplace(e.child_id, e.parent_id);
  std::vector<char> flags(g.nodes.size(), 0);
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    NodeId root = g.nodes[i].id;
    for (std::size_t steps = 0; steps <= g.nodes.size(); ++steps) {  // bounded: cycles cannot hang
      const auto it = part_parent.find(root);
      if (it == part_parent.end()) break;
      root = it->second;
    }
    const Node& r = g.nodes[idx.at(root)];
    flags[i] = r.role == Role::Object && !r.box.is_empty() && r.box.extent().maxCoeff() <= tabletop_extent;
  }
  return flags;
}

EvalReport evaluate(const SceneGraph& predicted, const SceneGraph& gt, const LabelSimilarity& labels,
                    const EvalSettings& s) {
  // Retired (merged) nodes are not predictions, nor are tentative ones unless
  // asked for (queries skip them too); their edges go with them.
  SceneGraph pred;
  EvalReport rep;
  for (const Node& n : predicted.nodes) {
    if (n.status != NodeStatus::Active) continue;
    rep.tentative_nodes += n.tentative;
    if (!n.tentative || s.include_tentative) pred.nodes.push_back(n);
  }
  pred.edges = predicted.edges;
  rep.label_similarity = labels.name();
  rep.relation_similarity = kRelationSimilarityName;
  rep.predicted_nodes = pred.nodes.size();
  const auto gt_idx = index_of(gt), pred_idx = index_of(pred);
  std::vector<std::string> gt_labels, gt_relations;
  for (const Node& n : gt.nodes) gt_labels.push_back(n.label);
  for (const Edge& e : gt.edges) gt_relations.push_back(e.relation);
  HitCache node_hits(labels, distinct(gt_labels), s.node_top_k, s.node_threshold);
  HitCache end_hits(labels, distinct(gt_labels), s.triplet_top_k, s.triplet_threshold);
  const std::vector<std::string> relation_vocab = distinct(gt_relations);

  // IoU of every (GT, predicted) pair; most are 0 and skip the label test.
  std::vector<std::vector<double>> iou_gp(gt.nodes.size(), std::vector<double>(pred.nodes.size(), 0.0));
  for (std::size_t g = 0; g < gt.nodes.size(); ++g)
    for (std::size_t p = 0; p < pred.nodes.size(); ++p) iou_gp[g][p] = iou(gt.nodes[g].box, pred.nodes[p].box);

  // Nodes: one-to-one, most hits first, then the most pairs of the same role
  // (the protocol does not look at roles; among matchings with as many hits,
  // a knob goes to the knob node rather than to the lid around it), then the
  // largest total IoU. A hit weighs more than any sum of role terms, and a
  // role term more than any sum of IoUs (each <= 1), so the order is strict.
  const double big = static_cast<double>(std::max(gt.nodes.size(), pred.nodes.size())) + 1.0;
  std::vector<std::vector<double>> w(gt.nodes.size(), std::vector<double>(pred.nodes.size(), 0.0));
  for (std::size_t g = 0; g < gt.nodes.size(); ++g)
    for (std::size_t p = 0; p < pred.nodes.size(); ++p)
      if (iou_gp[g][p] > 0 && node_hits.hit(pred.nodes[p].label, gt.nodes[g].label))
        w[g][p] = big * big + (gt.nodes[g].role == pred.nodes[p].role ? big : 0.0) + iou_gp[g][p];
  const std::vector<int> match = max_weight_assignment(w);
  const std::vector<char> tabletop = tabletop_flags(gt, s.tabletop_extent);
  std::vector<int> pred_matched_to(pred.nodes.size(), -1);
  for (std::size_t g = 0; g < gt.nodes.size(); ++g) {
    const bool hit = match[g] >= 0;
    if (hit) {
      pred_matched_to[static_cast<std::size_t>(match[g])] = static_cast<int>(g);
      rep.node_matches.emplace_back(gt.nodes[g].id, pred.nodes[static_cast<std::size_t>(match[g])].id);
    }
    const Role r = gt.nodes[g].role;
    count(r == Role::Object ? rep.objects : r == Role::Carrier ? rep.carriers : rep.units, hit);
    if (tabletop[g]) count(rep.tabletop_nodes, hit);
    count(rep.nodes_overall, hit);
  }
  for (int m : pred_matched_to) rep.false_nodes += m < 0;

  // Predicted edges taken into account.
  std::vector<const Edge*> pred_edges;
  for (const Edge& e : pred.edges)
    if ((!s.confirmed_edges_only || e.status == EdgeStatus::Confirmed) && pred_idx.count(e.child_id) && pred_idx.count(e.parent_id))
      pred_edges.push_back(&e);
  rep.predicted_triplets = pred_edges.size();

  // Wrong parents among matched units.
  std::unordered_map<NodeId, std::vector<NodeId>> pred_parents;
  for (const Edge* e : pred_edges) pred_parents[e->child_id].push_back(e->parent_id);
  std::unordered_map<NodeId, NodeId> gt_to_pred;
  for (const auto& [g, p] : rep.node_matches) gt_to_pred[g] = p;
  for (const Edge& e : gt.edges) {
    const auto gc = gt_idx.find(e.child_id);
    if (gc == gt_idx.end() || !gt_idx.count(e.parent_id)) continue;
    const auto pc = gt_to_pred.find(e.child_id);
    const auto pp = gt_to_pred.find(e.parent_id);
    bool right = false;
    if (pc != gt_to_pred.end() && pp != gt_to_pred.end()) {
      const auto& parents = pred_parents[pc->second];
      right = std::find(parents.begin(), parents.end(), pp->second) != parents.end();
    }
    count(rep.matched_triplets, right);
    if (gt.nodes[gc->second].role != Role::Unit || pc == gt_to_pred.end()) continue;
    ++rep.matched_units;
    rep.wrong_parent_units += right ? 0 : 1;
  }

  // Triplets: both endpoints hit (looser label test) and the relation matches.
  std::vector<std::vector<double>> tw(gt.edges.size(), std::vector<double>(pred_edges.size(), 0.0));
  for (std::size_t t = 0; t < gt.edges.size(); ++t) {
    const Edge& ge = gt.edges[t];
    const auto gc = gt_idx.find(ge.child_id), gp = gt_idx.find(ge.parent_id);
    if (gc == gt_idx.end() || gp == gt_idx.end()) continue;
    for (std::size_t q = 0; q < pred_edges.size(); ++q) {
      const Edge& pe = *pred_edges[q];
      const std::size_t pc = pred_idx.at(pe.child_id), pp = pred_idx.at(pe.parent_id);
      const double ic = iou_gp[gc->second][pc], ip = iou_gp[gp->second][pp];
      if (ic <= 0 || ip <= 0) continue;
      if (!end_hits.hit(pred.nodes[pc].label, gt.nodes[gc->second].label)) continue;
      if (!end_hits.hit(pred.nodes[pp].label, gt.nodes[gp->second].label)) continue;
      if (!relation_hit(pe.relation, ge.relation, relation_vocab, s.triplet_top_k, s.triplet_threshold)) continue;
      tw[t][q] = big + 0.5 * (ic + ip);
    }
  }
  const std::vector<int> tmatch = max_weight_assignment(tw);
  rep.triplet_hits.assign(gt.edges.size(), 0);
  for (std::size_t t = 0; t < gt.edges.size(); ++t) {
    const Edge& ge = gt.edges[t];
    const auto gc = gt_idx.find(ge.child_id), gp = gt_idx.find(ge.parent_id);
    if (gc == gt_idx.end() || gp == gt_idx.end()) continue;
    const bool hit = tmatch[t] >= 0;
    rep.triplet_hits[t] = hit;
    const Node& child = gt.nodes[gc->second];
    const Node& parent = gt.nodes[gp->second];
    bool hierarchical = false;
    if (child.role == Role::Unit && parent.role == Role::Carrier)
      for (const Edge& up : gt.edges)
        if (up.child_id == parent.id && up.kind == EdgeKind::Part && gt_idx.count(up.parent_id) &&
            gt.nodes[gt_idx.at(up.parent_id)].role == Role::Object)
          hierarchical = true;
    if (hierarchical) count(rep.hierarchical, hit);
    if (tabletop[gc->second]) count(rep.tabletop_triplets, hit);
    count(rep.triplets_overall, hit);
  }
  return rep;
}

void accumulate(EvalReport& total, const EvalReport& scene) {
  for (auto member : {&EvalReport::objects, &EvalReport::carriers, &EvalReport::units, &EvalReport::tabletop_nodes,
                      &EvalReport::nodes_overall, &EvalReport::hierarchical, &EvalReport::tabletop_triplets,
                      &EvalReport::triplets_overall, &EvalReport::matched_triplets}) {
    (total.*member).hits += (scene.*member).hits;
    (total.*member).total += (scene.*member).total;
  }
  total.predicted_nodes += scene.predicted_nodes;
  total.false_nodes += scene.false_nodes;
  total.tentative_nodes += scene.tentative_nodes;
  total.predicted_triplets += scene.predicted_triplets;
  total.matched_units += scene.matched_units;
  total.wrong_parent_units += scene.wrong_parent_units;
  total.label_similarity = scene.label_similarity;
  total.relation_similarity = scene.relation_similarity;
}

}  // namespace fsg::eval
