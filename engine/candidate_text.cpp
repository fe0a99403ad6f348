#include "engine/candidate_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fsg {
namespace {

std::string fixed3(double v) {
  if (!std::isfinite(v)) return v > 0 ? "inf" : v < 0 ? "-inf" : "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return std::string(buf) == "-0.000" ? "0.000" : buf;
}

std::string padded(std::string s, std::size_t width) {
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}

// What the chosen object has to do with the parent the node has.
std::string carrier_decision(const Candidate* chosen, const std::vector<Edge>& parent_edges,
                             const CandidateTextLookup& lookup) {
  const Edge* parent = main_parent_edge(parent_edges);
  if (!parent) return "none: it has no parent edge";
  const std::string name = candidate_node_name(parent->parent_id, lookup);
  if (!chosen || chosen->parent_id == kNoNode)
    return name + " is its parent, although no object was chosen (the null candidate wins)";
  if (parent->parent_id == chosen->parent_id) return "none: its parent is the chosen object " + name + " itself";
  const auto p = lookup.node(parent->parent_id);
  if (p && p->role == Role::Carrier) {
    const Edge* above = main_parent_edge(lookup.parent_edges(parent->parent_id));
    if (above && above->parent_id == chosen->parent_id)
      return name + ", a carrier of the chosen object, is its parent";
  }
  return name + " is its parent, not under the chosen object " + candidate_node_name(chosen->parent_id, lookup);
}

}  // namespace

std::string candidate_node_name(NodeId id, const CandidateTextLookup& lookup) {
  if (id == kNoNode) return "(no object)";
  const auto n = lookup.node(id);
  if (!n) return "#" + std::to_string(id);
  return "#" + std::to_string(id) + " " + n->label + " (" + to_string(n->role) + ")";
}

const Edge* main_parent_edge(const std::vector<Edge>& parent_edges) {
  const Edge* best = nullptr;
  auto better = [](const Edge& a, const Edge* b) {
    if (!b) return true;
    const bool ap = a.kind == EdgeKind::Part, bp = b->kind == EdgeKind::Part;
    if (ap != bp) return ap;
    if (a.posterior != b->posterior) return a.posterior > b->posterior;
    return a.parent_id < b->parent_id;
  };
  for (const Edge& e : parent_edges)
    if (better(e, best)) best = &e;
  return best;
}

const Candidate* chosen_candidate(const std::vector<Candidate>& candidates) {
  const Candidate* best = nullptr;
  for (const Candidate& c : candidates)
    if (!best || c.decision > best->decision || (c.decision == best->decision && c.parent_id < best->parent_id))
      best = &c;
  return best;
}

const std::vector<std::string>& candidate_legend() {
  static const std::vector<std::string> lines = {
      "z: the posterior probability that the node is part of that object (stage 3, frame by frame)",
      "L: its 2D evidence, the sum of logit(2D edge score) over the frames the pair was seen in",
      "decision: L + log of the model's own z (before calibration); the highest is the chosen object. p (parents, children): the edge's posterior",
  };
  return lines;
}

std::string candidate_section(const std::vector<Candidate>& candidates,
                              const std::vector<Edge>& parent_edges, const CandidateTextLookup& lookup,
                              const std::string& indent) {
  std::string out = indent + "candidate objects (stage 3: which object it is part of; calibrated z, summing to at most 1):";
  if (candidates.empty()) return out + " (none stored)\n";
  out += "\n";
  // Most probable first, as a reader scans it; the chosen one marked.
  std::vector<const Candidate*> order;
  for (const Candidate& c : candidates) order.push_back(&c);
  std::stable_sort(order.begin(), order.end(), [](const Candidate* a, const Candidate* b) {
    return a->probability != b->probability ? a->probability > b->probability : a->parent_id < b->parent_id;
  });
  const Candidate* chosen = chosen_candidate(candidates);
  std::vector<std::string> names, decisions;
  std::size_t name_w = 0, dec_w = 0;
  for (const Candidate* c : order) {
    names.push_back(candidate_node_name(c->parent_id, lookup));
    decisions.push_back("decision=" + fixed3(c->decision));
    name_w = std::max(name_w, names.back().size());
    dec_w = std::max(dec_w, decisions.back().size());
  }
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Candidate& c = *order[i];
    out += indent + "  " + padded(names[i], name_w) + "  z=" + fixed3(c.probability) + "  L=" + fixed3(c.log_odds) +
           "  " + padded(decisions[i], dec_w) + "  seen in " + std::to_string(c.observations) +
           (c.observations == 1 ? " frame" : " frames") + (order[i] == chosen ? "  chosen" : "") + "\n";
  }
  out += indent + "carrier decision (stage 4): " + carrier_decision(chosen, parent_edges, lookup) + "\n";
  for (const std::string& l : candidate_legend()) out += indent + "  " + l + "\n";
  return out;
}

}  // namespace fsg
