#include "query/eval/answer_samples.h"

#include "fsg/query.h"

#include <algorithm>
#include <unordered_set>

namespace fsg::eval {

namespace {

// A label as an FSGQL string: quoted, so that a label of several words is one
// open-vocabulary term; `"` and `\` escaped (the grammar's STRING).
std::string quoted(const std::string& label) {
  std::string out = "\"";
  for (const char c : label) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::vector<AnswerQuery> answer_queries(const SceneGraph& truth) {
  std::unordered_map<NodeId, const Node*> by_id;
  for (const Node& n : truth.nodes) by_id[n.id] = &n;
  std::unordered_map<NodeId, std::vector<NodeId>> parents;  // child -> parents, edges of either kind
  for (const Edge& e : truth.edges)
    if (by_id.count(e.child_id) && by_id.count(e.parent_id)) parents[e.child_id].push_back(e.parent_id);

  std::map<std::pair<std::string, std::string>, AnswerQuery> queries;  // (shape, text)
  const auto add = [&](const std::string& shape, const std::vector<NodeId>& chain) {
    std::string text;
    for (const NodeId id : chain) text += (text.empty() ? "" : " <- ") + quoted(by_id.at(id)->label);
    AnswerQuery& q = queries[{shape, text}];
    q.shape = shape;
    q.text = text;
    q.chains.push_back(chain);
  };
  for (const Node& child : truth.nodes) {
    const auto up = parents.find(child.id);
    if (up == parents.end()) continue;
    for (const NodeId p : up->second) {
      const Node& parent = *by_id.at(p);
      if (child.role == Role::Unit && parent.role == Role::Object) add("U <- O", {child.id, p});
      if (child.role == Role::Carrier && parent.role == Role::Object) add("C <- O", {child.id, p});
      if (child.role != Role::Unit || parent.role != Role::Carrier) continue;
      const auto up2 = parents.find(p);
      if (up2 == parents.end()) continue;
      for (const NodeId o : up2->second)
        if (by_id.at(o)->role == Role::Object) add("U <- C <- O", {child.id, p, o});
    }
  }
  std::vector<AnswerQuery> out;
  for (auto& [key, q] : queries) {
    std::sort(q.chains.begin(), q.chains.end());
    q.chains.erase(std::unique(q.chains.begin(), q.chains.end()), q.chains.end());
    out.push_back(std::move(q));
  }
  return out;
}

bool answer_row_right(const AnswerQuery& query, const std::vector<NodeId>& chain,
                      const std::unordered_map<NodeId, NodeId>& truth_of) {
  if (query.chains.empty() || chain.size() != query.chains.front().size()) return false;
  std::vector<NodeId> matched;
  for (const NodeId id : chain) {
    const auto m = truth_of.find(id);
    if (m == truth_of.end()) return false;  // a false node (or a duplicate that lost the match)
    matched.push_back(m->second);
  }
  return std::binary_search(query.chains.begin(), query.chains.end(), matched);
}

AnswerSamples answer_samples(ql::Connection& connection, const std::string& scene, const SceneGraph& truth,
                             const EvalReport& matching) {
  std::unordered_map<NodeId, NodeId> truth_of;  // predicted -> ground truth
  for (const auto& [g, p] : matching.node_matches) truth_of[p] = g;
  ql::QueryOptions options;
  options.scene = scene;
  options.include_tentative = true;  // every row a planner could be shown ...
  options.min_p = 0.0;               // ... at any cut it could choose
  AnswerSamples out;
  for (const AnswerQuery& q : answer_queries(truth)) {
    ++out.queries;
    const ql::Result r = connection.execute(q.text, options);
    if (!r.ok()) {
      out.errors.push_back(q.text + ": " + r.error());
      continue;
    }
    for (const ql::Row& row : r.rows()) {
      std::vector<std::pair<int, NodeId>> terms;  // (term index, node): intermediate nodes have none
      for (const ql::PathStep& s : row.path)
        if (s.term >= 0) terms.emplace_back(s.term, s.id);
      std::sort(terms.begin(), terms.end());
      std::vector<NodeId> chain;
      for (const auto& [term, id] : terms) chain.push_back(id);
      const CalibrationSample sample{row.probability, answer_row_right(q, chain, truth_of)};
      out.rows.push_back(sample);
      out.by_shape[q.shape].push_back(sample);
    }
  }
  return out;
}

void append(AnswerSamples& total, const AnswerSamples& scene) {
  total.rows.insert(total.rows.end(), scene.rows.begin(), scene.rows.end());
  for (const auto& [shape, v] : scene.by_shape) {
    std::vector<CalibrationSample>& t = total.by_shape[shape];
    t.insert(t.end(), v.begin(), v.end());
  }
  total.queries += scene.queries;
  total.errors.insert(total.errors.end(), scene.errors.begin(), scene.errors.end());
}

}  // namespace fsg::eval
