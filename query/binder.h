// Binder: an AST statement + a scene snapshot -> bound terms: label patterns
// resolved to per-label scores (the project's label similarity, or exact),
// node references resolved to nodes, each term's query parent found (for
// ordinals), and the answer term chosen.
#pragma once

#include "query/ast.h"
#include "query/label_matcher.h"
#include "query/scene_data.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace fsg::ql {

struct BoundChain;

// The least share of a node's label votes that labels matching a term must
// hold for the votes to match it (binder.cpp, match_by_votes): the engine's
// own bar for a label the map can reason about (FusionConfig::known_label_share).
constexpr double kMinVoteShare = 0.25;

struct BoundPredicate {
  const ast::Predicate* source{nullptr};
  ast::SpatialOp op{ast::SpatialOp::Near};
  double distance{0.0};
  std::unique_ptr<BoundChain> reference;
};

struct BoundExpr {
  ast::PredExpr::Kind kind{ast::PredExpr::Kind::Atom};
  std::unique_ptr<BoundPredicate> atom;
  std::vector<std::unique_ptr<BoundExpr>> operands;
  bool set_level{false};  // contains nearest / farthest: needs the term's whole candidate set
};

struct BoundTerm {
  const ast::Term* source{nullptr};
  // Similar/Exact: score per distinct label of the scene (0: no match).
  // Any / NodeRef: empty.
  std::vector<double> label_scores;
  // Nodes whose label matched on condition (modifiers the label lacks) and
  // whose ancestors supply them: node -> score. Their labels score 0 above.
  std::unordered_map<Index, double> node_scores;
  // Similar patterns only: nodes whose label does not match (neither above)
  // but whose label votes do (SceneData::label_votes): node -> the vote
  // match, its score the share of the node's votes held by matching labels,
  // each weighted by its match score (docs/query-language.md, "label score").
  struct VoteMatch {
    double score{0.0};
    std::string label;   // the matching voted label with the largest share
    double share{0.0};   // the share of the node's votes all matching labels hold
  };
  std::unordered_map<Index, VoteMatch> vote_scores;
  std::size_t label_matches{0};         // nodes whose label matched (the label-index estimate)
  std::optional<Index> node;            // NodeRef: the node it names
  bool node_missing{false};             // NodeRef naming no node of the scene
  std::unique_ptr<BoundExpr> predicate; // null: none
  int parent_link{-1};                  // the link to this term's query parent (ordinals), -1: none
  int parent_term{-1};

  // The label-match score of node x (1 for `*` and `#ref`, 0: no match).
  double label_score(const SceneData& scene, Index x) const;
  // The vote match of node x, or null when its label (or modifiers) matched or no vote did.
  const VoteMatch* vote_match(Index x) const;
  // Every node whose label matches (label index, node_scores, vote_scores), sorted.
  std::vector<Index> label_candidates(const SceneData& scene) const;
};

struct BoundChain {
  const ast::Chain* source{nullptr};
  std::vector<BoundTerm> terms;
  int answer{0};
};

// Caches label matches per (matcher, pattern) for one scene snapshot: one per
// distinct label of the scene.
class LabelScoreCache {
 public:
  const std::vector<TermMatch>& matches(const SceneData& scene, const LabelMatcher& matcher, const ast::Pattern& p);
  // The match of a Similar pattern with one voted label (any label, not only the scene's).
  const TermMatch& vote_match(const LabelMatcher& matcher, const std::string& pattern, const std::string& label);

 private:
  std::map<std::pair<int, std::string>, std::vector<TermMatch>> cache_;
  std::map<std::pair<std::string, std::string>, TermMatch> votes_;
};

// Binds a chain (its answer is its leftmost term unless `answer` names another).
// Throws QueryError when `answer` names no term (or several) of the chain.
BoundChain bind_chain(const ast::Chain& chain, const ast::Term* answer, const SceneData& scene,
                      const LabelMatcher& matcher, LabelScoreCache& cache, const std::string& query_text);

// The label patterns (as written, unquoted) of the chain's terms and of its
// predicates' references that matched no node of the scene, in query order,
// each once: what an empty answer's "did you mean" is about.
std::vector<std::string> unmatched_labels(const BoundChain& chain);

// A node reference (#12, 12, #external-id, "external-id") in a scene.
std::optional<Index> resolve_node_ref(const SceneData& scene, const std::string& ref);

}  // namespace fsg::ql
