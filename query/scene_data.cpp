#include "query/scene_data.h"

#include "query/spatial.h"

#include <algorithm>

namespace fsg::ql {

SceneData SceneData::build(const Scene& scene, std::vector<Node> nodes, std::vector<Edge> edges,
                           const std::vector<Observation>& observations,
                           const std::vector<std::pair<NodeId, LabelVotes>>& label_votes) {
  SceneData d;
  d.scene = scene;
  d.nodes = std::move(nodes);
  std::sort(d.nodes.begin(), d.nodes.end(), [](const Node& a, const Node& b) { return a.id < b.id; });
  d.edges = std::move(edges);
  const std::size_t n = d.nodes.size();
  d.by_id.reserve(n);
  d.parent_edges.resize(n);
  d.child_edges.resize(n);
  d.label_of.resize(n);
  d.best_parent_posterior.assign(n, 0.0);
  std::unordered_map<std::string, std::uint32_t> label_ids;
  for (Index i = 0; i < n; ++i) {
    const Node& node = d.nodes[i];
    d.by_id.emplace(node.id, i);
    if (!node.external_id.empty()) d.by_external_id.emplace(node.external_id, i);
    auto [it, fresh] = label_ids.emplace(node.label, static_cast<std::uint32_t>(d.labels.size()));
    if (fresh) d.labels.push_back(node.label), d.label_nodes.emplace_back();
    d.label_of[i] = it->second;
    d.label_nodes[it->second].push_back(i);
    d.max_box_radius = std::max(d.max_box_radius, box_radius(node));
    if (!node.box.is_empty()) d.bounds.extend(node.box);
  }
  if (n > 0) {
    std::vector<double> half(n);
    for (Index i = 0; i < n; ++i) half[i] = 0.5 * d.nodes[i].box.diagonal();
    std::nth_element(half.begin(), half.begin() + static_cast<long>(n / 2), half.end());
    d.median_half_diagonal = half[n / 2];
  }
  for (std::uint32_t e = 0; e < d.edges.size(); ++e) {
    const Edge& edge = d.edges[e];
    auto c = d.by_id.find(edge.child_id), p = d.by_id.find(edge.parent_id);
    if (c == d.by_id.end() || p == d.by_id.end()) continue;
    d.parent_edges[c->second].push_back(e);
    d.child_edges[p->second].push_back(e);
    d.best_parent_posterior[c->second] = std::max(d.best_parent_posterior[c->second], edge.posterior);
  }
  for (const Observation& o : observations) {
    auto it = d.by_id.find(o.node_id);
    if (it != d.by_id.end()) d.cameras[it->second].push_back(o.camera_position);
  }
  for (const auto& [id, votes] : label_votes) {
    auto it = d.by_id.find(id);
    if (it != d.by_id.end() && !votes.empty()) d.label_votes[it->second] = votes;
  }
  return d;
}

const CentroidIndex& SceneData::kd_tree() const {
  if (!kd) {
    std::vector<NodeId> idx(nodes.size());
    std::vector<Eigen::Vector3d> c(nodes.size());
    for (Index i = 0; i < nodes.size(); ++i) idx[i] = static_cast<NodeId>(i), c[i] = nodes[i].centroid;
    kd = std::make_shared<const CentroidIndex>(std::move(idx), std::move(c));
  }
  return *kd;
}

const Node* SceneData::find(NodeId id) const {
  auto it = by_id.find(id);
  return it == by_id.end() ? nullptr : &nodes[it->second];
}

}  // namespace fsg::ql
