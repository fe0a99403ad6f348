#include "bench/quality/evaluate.h"

#include "engine/association.h"

#include <cstdio>
#include <cstdlib>
#include <map>

namespace fsg::quality {

Recall& Recall::operator+=(const Recall& o) {
  objects += o.objects; carriers += o.carriers; units += o.units; tabletop_nodes += o.tabletop_nodes;
  nodes += o.nodes; hierarchical += o.hierarchical; tabletop_triplets += o.tabletop_triplets; triplets += o.triplets;
  return *this;
}

Recall evaluate(const SuiteScene& scene, const std::vector<Node>& nodes, const std::vector<Edge>& edges,
                const InteractabilityMap& map) {
  const auto& gt = scene.boxes;
  std::vector<WeightedPair> pairs;
  for (std::size_t g = 0; g < gt.size(); ++g)
    for (std::size_t p = 0; p < nodes.size(); ++p) {
      if (normalise_label(nodes[p].label) != normalise_label(gt[g].label)) continue;
      const double v = iou(gt[g].box, nodes[p].box);
      if (v > 0) pairs.push_back({static_cast<int>(g), static_cast<int>(p), 1000.0 + v});
    }
  const auto match = max_weight_matching(static_cast<int>(gt.size()), static_cast<int>(nodes.size()), pairs);
  Recall r;
  for (std::size_t g = 0; g < gt.size(); ++g) {
    const bool hit = match[g] >= 0;
    (gt[g].role == Role::Object ? r.objects : gt[g].role == Role::Carrier ? r.carriers : r.units).add(hit);
    if (scene.tabletop[g]) r.tabletop_nodes.add(hit);
    r.nodes.add(hit);
  }
  std::map<std::pair<NodeId, NodeId>, std::string> pred;
  for (const Edge& e : edges) pred[{e.child_id, e.parent_id}] = e.relation;
  for (std::size_t g = 0; g < gt.size(); ++g) {
    if (gt[g].parent < 0) continue;
    const auto& parent = gt[static_cast<std::size_t>(gt[g].parent)];
    const std::string rel = map.relation(gt[g].label, parent.role);
    bool hit = false;
    const int mc = match[g], mp = match[static_cast<std::size_t>(gt[g].parent)];
    if (mc >= 0 && mp >= 0) {
      const auto it = pred.find({nodes[static_cast<std::size_t>(mc)].id, nodes[static_cast<std::size_t>(mp)].id});
      hit = it != pred.end() && it->second == rel;
    }
    if (!hit && std::getenv("FSG_QUALITY_VERBOSE")) {
      std::string got = "unmatched";
      if (mc >= 0) {
        got = "no edge";
        for (const Edge& e : edges)
          if (e.child_id == nodes[static_cast<std::size_t>(mc)].id)
            for (const Node& n : nodes)
              if (n.id == e.parent_id) got = "edge to " + n.label + " #" + std::to_string(n.id) + " (" + e.relation + ")";
      }
      std::fprintf(stderr, "%s: missed %s #%zu -> %s #%d: %s; matched parent node %d\n", scene.name.c_str(),
                   gt[g].label.c_str(), g, parent.label.c_str(), gt[g].parent, got.c_str(),
                   mp >= 0 ? static_cast<int>(nodes[static_cast<std::size_t>(mp)].id) : -1);
    }
    if (gt[g].role == Role::Unit && parent.role == Role::Carrier) r.hierarchical.add(hit);
    if (scene.tabletop[g]) r.tabletop_triplets.add(hit);
    r.triplets.add(hit);
  }
  return r;
}

}  // namespace fsg::quality
