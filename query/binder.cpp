#include "query/binder.h"

#include "query/errors.h"
#include "query/edge_rule.h"
#include "query/spatial.h"

#include <algorithm>
#include <cctype>

namespace fsg::ql {
namespace {

bool is_child_side(ast::Arrow a) { return a == ast::Arrow::ChildOf || a == ast::Arrow::DescendantOf; }

std::unique_ptr<BoundExpr> bind_expr(const ast::PredExpr& e, const SceneData& scene, const LabelMatcher& matcher,
                                     LabelScoreCache& cache, const std::string& q) {
  auto b = std::make_unique<BoundExpr>();
  b->kind = e.kind;
  if (e.kind == ast::PredExpr::Kind::Atom) {
    b->atom = std::make_unique<BoundPredicate>();
    b->atom->source = e.atom.get();
    b->atom->op = e.atom->op;
    b->atom->distance = e.atom->distance ? *e.atom->distance : default_distance(e.atom->op);
    b->atom->reference =
        std::make_unique<BoundChain>(bind_chain(e.atom->reference, nullptr, scene, matcher, cache, q));
    b->set_level = e.atom->op == ast::SpatialOp::Nearest || e.atom->op == ast::SpatialOp::Farthest;
  }
  for (const auto& op : e.operands) {
    b->operands.push_back(bind_expr(*op, scene, matcher, cache, q));
    b->set_level = b->set_level || b->operands.back()->set_level;
  }
  return b;
}

// A term's modifier the label lacks is supplied by the graph when an ancestor
// of the node (through edges of the default rule, any depth) matches that
// modifier as a term of its own: "oven door" is a door under an oven, or
// under an oven's front. Bounded: a graph is a forest, but a stored one may
// hold a cycle.
bool ancestors_supply(const SceneData& scene, Index x, const std::vector<std::string>& modifiers,
                      const LabelMatcher& matcher, LabelScoreCache& cache) {
  constexpr std::size_t kMaxAncestors = 64;
  std::vector<Index> ancestors, todo{x};
  const ast::EdgeFilter defaults;
  while (!todo.empty() && ancestors.size() < kMaxAncestors) {
    const Index n = todo.back();
    todo.pop_back();
    for (std::uint32_t e : scene.parent_edges[n]) {
      const Edge& edge = scene.edges[e];
      const Index p = scene.by_id.at(edge.parent_id);
      if (!edge_passes(edge, defaults) || p == x || std::find(ancestors.begin(), ancestors.end(), p) != ancestors.end())
        continue;
      ancestors.push_back(p);
      todo.push_back(p);
    }
  }
  for (const std::string& m : modifiers) {
    const std::vector<TermMatch>& scores = cache.matches(scene, matcher, ast::Pattern{ast::PatternKind::Similar, m, {}});
    const bool found = std::any_of(ancestors.begin(), ancestors.end(), [&](Index a) {
      const TermMatch& t = scores[scene.label_of[a]];
      return t.score > 0 && t.chain_modifiers.empty() && scene.nodes[a].status == NodeStatus::Active;
    });
    if (!found) return false;
  }
  return true;
}

// A node the term's label does not match, matched by its label votes: the
// share of its votes held by labels that match the pattern (with no modifier
// left for the graph to supply), each weighted by its match score. Below
// kMinVoteShare of the votes the node is not a match: a label a detector
// said once in a while is noise, not the map's doubt.
std::optional<BoundTerm::VoteMatch> match_by_votes(const LabelVotes& votes, const std::string& pattern,
                                                   const LabelMatcher& matcher, LabelScoreCache& cache) {
  double total = 0.0;
  for (const auto& [label, v] : votes) total += v;
  if (!(total > 0)) return std::nullopt;
  BoundTerm::VoteMatch m;
  double best = 0.0;
  for (const auto& [label, v] : votes) {
    const TermMatch& t = cache.vote_match(matcher, pattern, label);
    if (t.score <= 0 || !t.chain_modifiers.empty()) continue;
    const double share = v / total;
    m.score += share * t.score;
    m.share += share;
    if (share > best) best = share, m.label = label;
  }
  if (m.share < kMinVoteShare) return std::nullopt;
  return m;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

const std::vector<TermMatch>& LabelScoreCache::matches(const SceneData& scene, const LabelMatcher& matcher,
                                                       const ast::Pattern& p) {
  const int kind = p.kind == ast::PatternKind::Exact ? 1 : 0;
  auto key = std::make_pair(kind, p.text);
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
  std::vector<TermMatch> s(scene.labels.size());
  for (std::size_t i = 0; i < scene.labels.size(); ++i)
    s[i] = kind == 1 ? TermMatch{exact_label_match(p.text, scene.labels[i]) ? 1.0 : 0.0, {}}
                     : matcher.match(p.text, scene.labels[i]);
  return cache_.emplace(std::move(key), std::move(s)).first->second;
}

const TermMatch& LabelScoreCache::vote_match(const LabelMatcher& matcher, const std::string& pattern,
                                             const std::string& label) {
  auto key = std::make_pair(pattern, label);
  auto it = votes_.find(key);
  if (it != votes_.end()) return it->second;
  return votes_.emplace(std::move(key), matcher.match(pattern, label)).first->second;
}

double BoundTerm::label_score(const SceneData& scene, Index x) const {
  if (label_scores.empty()) return 1.0;
  const double s = label_scores[scene.label_of[x]];
  if (s > 0) return s;
  if (const auto it = node_scores.find(x); it != node_scores.end()) return it->second;
  if (const VoteMatch* v = vote_match(x)) return v->score;
  return 0.0;
}

const BoundTerm::VoteMatch* BoundTerm::vote_match(Index x) const {
  const auto it = vote_scores.find(x);
  return it == vote_scores.end() ? nullptr : &it->second;
}

std::vector<Index> BoundTerm::label_candidates(const SceneData& scene) const {
  std::vector<Index> out;
  for (std::size_t l = 0; l < scene.labels.size(); ++l)
    if (label_scores[l] > 0) out.insert(out.end(), scene.label_nodes[l].begin(), scene.label_nodes[l].end());
  for (const auto& [x, score] : node_scores) out.push_back(x);
  for (const auto& [x, vote] : vote_scores) out.push_back(x);
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<Index> resolve_node_ref(const SceneData& scene, const std::string& ref) {
  if (!ref.empty() && std::all_of(ref.begin(), ref.end(), [](unsigned char c) { return std::isdigit(c); }) &&
      ref.size() < 19) {
    auto it = scene.by_id.find(std::stoll(ref));
    if (it != scene.by_id.end()) return it->second;
  }
  auto it = scene.by_external_id.find(ref);
  if (it != scene.by_external_id.end()) return it->second;
  return std::nullopt;
}

BoundChain bind_chain(const ast::Chain& chain, const ast::Term* answer, const SceneData& scene,
                      const LabelMatcher& matcher, LabelScoreCache& cache, const std::string& q) {
  BoundChain b;
  b.source = &chain;
  const int n = static_cast<int>(chain.terms.size());
  for (int i = 0; i < n; ++i) {
    const ast::Term& t = chain.terms[static_cast<std::size_t>(i)];
    BoundTerm bt;
    bt.source = &t;
    switch (t.pattern.kind) {
      case ast::PatternKind::Any:
        bt.label_matches = scene.nodes.size();
        break;
      case ast::PatternKind::NodeRef:
        bt.node = resolve_node_ref(scene, t.pattern.text);
        bt.node_missing = !bt.node;
        bt.label_matches = bt.node ? 1 : 0;
        break;
      case ast::PatternKind::Similar:
      case ast::PatternKind::Exact: {
        const std::vector<TermMatch>& m = cache.matches(scene, matcher, t.pattern);
        bt.label_scores.assign(scene.labels.size(), 0.0);
        for (std::size_t l = 0; l < scene.labels.size(); ++l) {
          if (m[l].score <= 0) continue;
          if (m[l].chain_modifiers.empty()) {
            bt.label_scores[l] = m[l].score;
            bt.label_matches += scene.label_nodes[l].size();
            continue;
          }
          for (Index x : scene.label_nodes[l])
            if (ancestors_supply(scene, x, m[l].chain_modifiers, matcher, cache)) bt.node_scores.emplace(x, m[l].score);
        }
        if (t.pattern.kind == ast::PatternKind::Similar)
          for (const auto& [x, votes] : scene.label_votes) {
            if (bt.label_scores[scene.label_of[x]] > 0 || bt.node_scores.count(x)) continue;
            if (auto v = match_by_votes(votes, t.pattern.text, matcher, cache)) bt.vote_scores.emplace(x, std::move(*v));
          }
        bt.label_matches += bt.node_scores.size() + bt.vote_scores.size();
        break;
      }
    }
    if (t.predicate) bt.predicate = bind_expr(*t.predicate, scene, matcher, cache, q);
    // The query parent: the left neighbour when the left link reads "left -> this",
    // else the right neighbour when the right link reads "this <- right".
    if (i > 0 && !is_child_side(chain.links[static_cast<std::size_t>(i - 1)].arrow))
      bt.parent_link = i - 1, bt.parent_term = i - 1;
    else if (i + 1 < n && is_child_side(chain.links[static_cast<std::size_t>(i)].arrow))
      bt.parent_link = i, bt.parent_term = i + 1;
    b.terms.push_back(std::move(bt));
  }
  if (answer) {
    const std::string want = (answer->role ? std::string(to_string(*answer->role)) + ":" : std::string()) +
                             (answer->pattern.kind == ast::PatternKind::Exact ? "=" : "") + lower(answer->pattern.text);
    std::vector<int> hits;
    for (int i = 0; i < n; ++i) {
      const ast::Term& t = chain.terms[static_cast<std::size_t>(i)];
      const std::string have = (t.role ? std::string(to_string(*t.role)) + ":" : std::string()) +
                               (t.pattern.kind == ast::PatternKind::Exact ? "=" : "") + lower(t.pattern.text);
      if (have == want) hits.push_back(i);
    }
    if (hits.size() != 1)
      throw QueryError(QueryError::Kind::Semantic,
                       hits.empty() ? "answer '" + answer->text + "' is not a term of the chain"
                                    : "answer '" + answer->text + "' names " + std::to_string(hits.size()) +
                                          " terms of the chain",
                       answer->span, q, hits.empty() ? "write the label exactly as in the chain" : "");
    b.answer = hits.front();
  }
  return b;
}

namespace {

void collect_unmatched(const BoundChain& chain, std::vector<std::string>& out);

void collect_unmatched(const BoundExpr& e, std::vector<std::string>& out) {
  if (e.atom && e.atom->reference) collect_unmatched(*e.atom->reference, out);
  for (const auto& o : e.operands) collect_unmatched(*o, out);
}

void collect_unmatched(const BoundChain& chain, std::vector<std::string>& out) {
  for (const BoundTerm& t : chain.terms) {
    const ast::PatternKind k = t.source->pattern.kind;
    if ((k == ast::PatternKind::Similar || k == ast::PatternKind::Exact) && t.label_matches == 0 &&
        std::find(out.begin(), out.end(), t.source->pattern.text) == out.end())
      out.push_back(t.source->pattern.text);
    if (t.predicate) collect_unmatched(*t.predicate, out);
  }
}

}  // namespace

std::vector<std::string> unmatched_labels(const BoundChain& chain) {
  std::vector<std::string> out;
  collect_unmatched(chain, out);
  return out;
}

}  // namespace fsg::ql
