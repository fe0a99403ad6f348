#include "query/binder.h"

#include "query/errors.h"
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

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

const std::vector<double>& LabelScoreCache::scores(const SceneData& scene, const LabelMatcher& matcher,
                                                   const ast::Pattern& p) {
  const int kind = p.kind == ast::PatternKind::Exact ? 1 : 0;
  auto key = std::make_pair(kind, p.text);
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
  std::vector<double> s(scene.labels.size(), 0.0);
  for (std::size_t i = 0; i < scene.labels.size(); ++i)
    s[i] = kind == 1 ? (exact_label_match(p.text, scene.labels[i]) ? 1.0 : 0.0) : matcher.match(p.text, scene.labels[i]);
  return cache_.emplace(std::move(key), std::move(s)).first->second;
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
        bt.label_scores = cache.scores(scene, matcher, t.pattern);
        for (std::size_t l = 0; l < scene.labels.size(); ++l)
          if (bt.label_scores[l] > 0) bt.label_matches += scene.label_nodes[l].size();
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

}  // namespace fsg::ql
