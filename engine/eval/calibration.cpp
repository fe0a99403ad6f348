#include "engine/eval/calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

namespace fsg::eval {

Reliability reliability(const std::vector<CalibrationSample>& samples, std::size_t bins) {
  Reliability r;
  bins = std::max<std::size_t>(bins, 1);
  r.bins.resize(bins);
  std::vector<double> sum_p(bins, 0.0);
  std::vector<std::size_t> hits(bins, 0);
  double total_p = 0;
  std::size_t total_hits = 0;
  for (const CalibrationSample& s : samples) {
    const double p = std::isfinite(s.probability) ? std::clamp(s.probability, 0.0, 1.0) : 0.0;
    const std::size_t b = std::min(bins - 1, static_cast<std::size_t>(p * static_cast<double>(bins)));
    ++r.bins[b].count;
    sum_p[b] += p;
    hits[b] += s.outcome;
    total_p += p;
    total_hits += s.outcome;
  }
  r.samples = samples.size();
  for (std::size_t b = 0; b < bins; ++b) {
    ReliabilityBin& bin = r.bins[b];
    bin.lower = static_cast<double>(b) / static_cast<double>(bins);
    bin.upper = static_cast<double>(b + 1) / static_cast<double>(bins);
    if (bin.count == 0) continue;
    const double n = static_cast<double>(bin.count);
    bin.mean_probability = sum_p[b] / n;
    bin.observed_fraction = static_cast<double>(hits[b]) / n;
    r.expected_calibration_error += n / static_cast<double>(r.samples) * std::abs(bin.mean_probability - bin.observed_fraction);
  }
  if (r.samples) {
    r.mean_probability = total_p / static_cast<double>(r.samples);
    r.observed_fraction = static_cast<double>(total_hits) / static_cast<double>(r.samples);
  }
  return r;
}

namespace {

// The ground-truth node's object: the first Object up its part edges (itself
// excluded), or kNoNode. Bounded by the node count, so a cycle cannot hang.
NodeId object_of(const SceneGraph& truth, NodeId id, const std::unordered_map<NodeId, NodeId>& part_parent) {
  for (std::size_t steps = 0; steps <= truth.nodes.size(); ++steps) {
    const auto up = part_parent.find(id);
    if (up == part_parent.end()) return kNoNode;
    id = up->second;
    const Node* n = truth.find_node(id);
    if (n && n->role == Role::Object) return id;
  }
  return kNoNode;
}

}  // namespace

CalibrationSamples calibration_samples(const SceneGraph& predicted, const SceneGraph& truth, const EvalReport& matching) {
  std::unordered_map<NodeId, NodeId> truth_of;  // predicted -> ground truth
  for (const auto& [g, p] : matching.node_matches) truth_of[p] = g;
  std::unordered_map<NodeId, NodeId> part_parent;
  for (const Edge& e : truth.edges)
    if (e.kind == EdgeKind::Part) part_parent.emplace(e.child_id, e.parent_id);

  CalibrationSamples out;
  std::unordered_map<NodeId, const Node*> active;
  for (const Node& n : predicted.nodes) {
    if (n.status != NodeStatus::Active) continue;
    active[n.id] = &n;
    if (n.existence) out.existence.push_back({*n.existence, truth_of.count(n.id) > 0});
  }
  for (const Candidate& c : predicted.candidates) {
    if (!active.count(c.child_id)) continue;
    const auto child = truth_of.find(c.child_id);
    if (child == truth_of.end()) continue;  // a false child: no true parent to ask about
    const NodeId true_object = object_of(truth, child->second, part_parent);
    bool outcome;
    if (c.parent_id == kNoNode) outcome = true_object == kNoNode;
    else {
      const auto parent = truth_of.find(c.parent_id);
      outcome = parent != truth_of.end() && true_object != kNoNode && parent->second == true_object;
    }
    out.edges.push_back({c.probability, outcome});
  }
  return out;
}

void append(CalibrationSamples& total, const CalibrationSamples& scene) {
  total.existence.insert(total.existence.end(), scene.existence.begin(), scene.existence.end());
  total.edges.insert(total.edges.end(), scene.edges.begin(), scene.edges.end());
}

}  // namespace fsg::eval

namespace fsg::eval {

std::string reliability_table(const Reliability& r) {
  std::string out = "    bin          samples  mean p  observed\n";
  char line[96];
  for (const ReliabilityBin& b : r.bins) {
    if (b.count == 0) continue;
    std::snprintf(line, sizeof line, "    [%.2f, %.2f%c %7zu   %5.3f     %5.3f\n", b.lower, b.upper,
                  b.upper >= 1.0 ? ']' : ')', b.count, b.mean_probability, b.observed_fraction);
    out += line;
  }
  std::snprintf(line, sizeof line, "    all          %7zu   %5.3f     %5.3f   ECE %.3f\n", r.samples, r.mean_probability,
                r.observed_fraction, r.expected_calibration_error);
  return out + line;
}

}  // namespace fsg::eval
