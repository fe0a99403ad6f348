#include "query/executor.h"

#include "io/number_text.h"
#include "query/errors.h"
#include "query/position_uncertainty.h"
#include "query/spatial.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <queue>
#include <set>
#include <sstream>
#include <unordered_set>

namespace fsg::ql {
namespace {

constexpr int kMaxReferenceDepth = 16;
constexpr std::size_t kReferenceProbeTests = 8;  // nearest references tried before a full radius search
constexpr double kNearestTie = 1e-3;  // nearest/farthest: gaps within 1 mm are tied

// A hop from an origin node along a link. For `<<-`/`->>` the intermediate
// nodes are not copied into each hop (that made a 2,000-node chain take 6 GB):
// they stay in the origin's closure, a predecessor tree, and a path is rebuilt
// only for the rows printed.
struct Hop {
  Index node;
  double weight;       // product of the edge posteriors on the way
  std::uint32_t edge;  // direct links: the edge; transitive ones: unused
  double prob;         // weight x the existence of the nodes strictly between (transitive links)
};

// The nodes one origin reaches through a transitive link, sorted, each with
// its predecessor on the most probable path and the edge from it.
struct Closure {
  Index origin{0};
  bool from_left{true};
  std::vector<Index> nodes, pred;
  std::vector<std::uint32_t> edge;
};

// A consistent (left term node, right term node) pair of one link, oriented
// left to right: one edge, or a path in closure `closure` of the link.
struct Pair {
  Index left, right;
  double weight;
  std::uint32_t edge;     // direct links
  std::uint32_t closure;  // transitive links: index into the link's closures
  double prob;            // weight x the existence of intermediate nodes
};

constexpr std::uint32_t kNoClosure = 0xffffffffu;

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string short_number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

void sort_unique(std::vector<Index>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

std::string fixed(double v, int digits) { return io::fixed(v, digits); }

// Strict: the statement as asked. Positions: the same, with each selector's
// pick widened by the candidates that could take its place under position
// uncertainty (alternatives). Relaxed: edges down to kNearMissPosteriorFloor
// and tentative nodes (near-misses).
enum class RunMode { Strict, Positions, Relaxed };

// A selector pick that could have gone to another candidate: for term `term`
// among the children of `parent` (or the scene, has_parent false).
struct TermFlip {
  int term{0};
  bool has_parent{false};
  Index parent{0};
  PositionFlip flip;
  std::string selector;  // "[top]"
};

class Run {
 public:
  Run(const Store& store, SceneContext& ctx, const BoundChain& chain, int depth, std::vector<std::string>& trace,
      QueryBudget& budget, RunMode mode = RunMode::Strict)
      : store_(store), ctx_(ctx), s_(ctx.data), chain_(chain), depth_(depth), trace_(trace), budget_(budget),
        mode_(mode),
        n_(static_cast<int>(chain.terms.size())), terms_(chain.terms.size()), sets_(chain.terms.size()),
        pairs_(chain.terms.size() > 0 ? chain.terms.size() - 1 : 0), closures_(pairs_.size()),
        group_cache_(pairs_.size()) {
    up_ = s_.scene.up.norm() > 1e-9 ? Eigen::Vector3d(s_.scene.up.normalized()) : Eigen::Vector3d(0, 0, 1);
    for (int i = 0; i < n_; ++i) {
      const BoundTerm& t = term(i);
      terms_[static_cast<std::size_t>(i)].materialize =
          (t.predicate && t.predicate->set_level) || (!t.source->selectors.empty() && t.parent_link < 0);
    }
  }

  void execute() {
    if (depth_ > kMaxReferenceDepth)
      throw QueryError(QueryError::Kind::Semantic, "predicate references nested more than 16 deep");
    seed_ = choose_seed(s_, chain_, [this](const BoundPredicate& p) { return refs(p).size(); });
    const int sd = seed_.term;
    {
      std::vector<Index> start;
      std::size_t scanned = 0;
      if (state(sd).materialize) {
        start = materialized(sd);
        scanned = state(sd).scanned;
      } else {
        const std::vector<Index> cand = candidates(sd, seed_.access, seed_.probe);
        scanned = cand.size();
        for (Index x : cand)
          if (accept(sd, x)) start.push_back(x);
      }
      if (start.empty())
        zero_steps_.emplace_back(trace_.size(), "term " + quoted(term(sd).source->text) + " kept none of its " +
                                                    std::to_string(scanned) + " candidate(s)");
      sets_[static_cast<std::size_t>(sd)] = std::move(start);
      log("seed " + describe_term(sd) + " via " + to_string(seed_.access) + probe_text() + ": " +
          std::to_string(scanned) + " candidate(s), kept " + std::to_string(set(sd).size()));
    }
    for (int i = sd - 1; i >= 0; --i) walk(i, /*from_left=*/false);
    for (int i = sd; i + 1 < n_; ++i) walk(i, /*from_left=*/true);
    reduce();
  }

  std::vector<Index> answers() const { return sets_[static_cast<std::size_t>(chain_.answer)]; }

  // Ranked rows (then ordered by `order`, ties kept in rank order); the first
  // `with_paths` of them carry their path. Rows whose node is in `skip` are
  // left out (near-misses and alternatives: not the answers already given).
  // Strict rows with a path get their reasons and parent alternatives; other
  // modes' rows get the reason they missed (what_missed).
  std::vector<Row> rows(std::size_t with_paths, const std::vector<ast::OrderKey>& order = {},
                        const std::unordered_set<std::int64_t>* skip = nullptr) {
    const int a = chain_.answer;
    const std::size_t A = static_cast<std::size_t>(a);
    // Most probable paths to the left (F, including the answer's own label
    // score and existence) and to the right (B) of the answer term; each slot
    // keeps that path's probability and confidence (no existence).
    struct Slot {
      double prob{0}, conf{0};
      const Pair* pair{nullptr};
    };
    std::vector<std::unordered_map<Index, Slot>> F(sets_.size()), B(sets_.size());
    for (Index x : sets_[0]) F[0][x] = {label_score(0, x) * existence(x), label_score(0, x), nullptr};
    for (int i = 0; i < a; ++i)
      for (const Pair& p : pairs_[static_cast<std::size_t>(i)]) {
        auto l = F[static_cast<std::size_t>(i)].find(p.left);
        if (l == F[static_cast<std::size_t>(i)].end()) continue;
        const double ls = label_score(i + 1, p.right);
        const double v = l->second.prob * p.prob * ls * existence(p.right);
        auto& slot = F[static_cast<std::size_t>(i + 1)][p.right];
        if (!slot.pair || v > slot.prob) slot = {v, l->second.conf * p.weight * ls, &p};
      }
    for (Index x : sets_.back()) B.back()[x] = {1.0, 1.0, nullptr};
    for (int i = n_ - 2; i >= a; --i)
      for (const Pair& p : pairs_[static_cast<std::size_t>(i)]) {
        auto r = B[static_cast<std::size_t>(i + 1)].find(p.right);
        if (r == B[static_cast<std::size_t>(i + 1)].end()) continue;
        const double ls = label_score(i + 1, p.right);
        const double v = r->second.prob * p.prob * ls * existence(p.right);
        auto& slot = B[static_cast<std::size_t>(i)][p.left];
        if (!slot.pair || v > slot.prob) slot = {v, r->second.conf * p.weight * ls, &p};
      }
    bool view_dependent = false;
    for (int i = 0; i < n_; ++i)
      if (!term(i).source->selectors.empty() && term(i).parent_link < 0) view_dependent = true;
    std::vector<Row> out;
    for (Index x : sets_[A]) {
      auto f = F[A].find(x);
      auto b = B[A].find(x);
      if (f == F[A].end() || b == B[A].end()) continue;
      if (skip && skip->count(s_.nodes[x].id)) continue;
      Row row = make_row(s_, x);
      row.confidence = f->second.conf * b->second.conf;
      row.probability = f->second.prob * b->second.prob;
      row.view_dependent = view_dependent;
      out.push_back(std::move(row));
    }
    std::sort(out.begin(), out.end(), [](const Row& l, const Row& r) {
      if (l.probability != r.probability) return l.probability > r.probability;
      return l.confidence != r.confidence ? l.confidence > r.confidence : l.id < r.id;
    });
    // Ranked by the product, then mapped (monotone: the order stands; rows the
    // map ties keep the product's order). A single term's probability is its
    // node's calibrated P(exists) x label score: no map.
    if (n_ >= 2)
      for (Row& row : out) row.probability = ctx_.answer_calibration.apply(row.probability);
    if (!order.empty()) order_rows(out, order);
    // Paths only for the rows that will be shown: one per answer node of a
    // deep `<<-` would otherwise cost (answers x depth) steps.
    for (std::size_t r = 0; r < out.size() && r < with_paths; ++r) {
      Row& row = out[r];
      const Index x = s_.by_id.at(row.id);
      // The path: walk back to term 0, then forward to the last term.
      std::vector<const Pair*> left_pairs, right_pairs;
      Index cur = x;
      for (int i = a; i > 0; --i) {
        const Pair* p = F[static_cast<std::size_t>(i)].at(cur).pair;
        left_pairs.push_back(p);
        cur = p->left;
      }
      std::reverse(left_pairs.begin(), left_pairs.end());
      cur = x;
      for (int i = a; i + 1 < n_; ++i) {
        const Pair* p = B[static_cast<std::size_t>(i)].at(cur).pair;
        right_pairs.push_back(p);
        cur = p->right;
      }
      std::vector<const Pair*> all = left_pairs;
      all.insert(all.end(), right_pairs.begin(), right_pairs.end());
      const Index first = all.empty() ? x : all.front()->left;
      row.path.push_back(step(first, 0));
      std::vector<PathEdge> path_edges;  // each edge of the path, with its link
      for (std::size_t k = 0; k < all.size(); ++k) {
        const Pair& p = *all[k];
        std::vector<Index> nodes;  // `all` holds one pair per link, in link order
        std::vector<std::uint32_t> edges;
        path_of(k, p, nodes, edges);
        for (std::size_t j = 0; j < nodes.size(); ++j) {
          const Edge& e = s_.edges[edges[j]];
          PathStep& prev = row.path.back();
          prev.posterior = e.posterior;
          prev.edge_kind = to_string(e.kind);
          prev.arrow = e.child_id == s_.nodes[prev_index(row)].id ? "<-" : "->";
          prev.relation = e.relation;
          path_edges.push_back({row.path.size() - 1, edges[j], static_cast<int>(k)});
          row.path.push_back(step(nodes[j], j + 1 == nodes.size() ? static_cast<int>(k) + 1 : -1));
        }
      }
      budget_.hold(row.path.size() * sizeof(PathStep));
      if (mode_ == RunMode::Strict)
        annotate(row, path_edges);
      else
        row.reason = what_missed(row, path_edges);
    }
    return out;
  }

  // The picks of this run's selectors that could have gone to another
  // candidate (Strict), or the candidates added to picks (Positions).
  const std::vector<TermFlip>& flips() const { return flips_; }

  // Does `row` pass through candidate `node` (a scene node index) at flip
  // `f`'s term, under the flip's parent when it has one?
  static bool passes(const Row& row, const TermFlip& f, Index node, const SceneData& s, int parent_term) {
    bool at_node = false, at_parent = !f.has_parent;
    for (const PathStep& st : row.path) {
      if (st.term == f.term && st.id == s.nodes[node].id) at_node = true;
      if (f.has_parent && st.term == parent_term && st.id == s.nodes[f.parent].id) at_parent = true;
    }
    return at_node && at_parent;
  }
  // A Positions row through the candidate flip `f` added.
  static bool passes_through(const Row& row, const TermFlip& f, const SceneData& s, int parent_term) {
    return passes(row, f, f.flip.other, s, parent_term);
  }
  // A row through the candidate the selector chose.
  static bool picks(const Row& row, const TermFlip& f, const SceneData& s, int parent_term) {
    return passes(row, f, f.flip.chosen, s, parent_term);
  }
  int parent_term_of(int t) const { return term(t).parent_term; }

  // The position reason of a flip, for people.
  std::string flip_text(const TermFlip& f) const {
    return "position: " + node_text(f.flip.other) + " may be " + f.selector +
           " instead of " + node_text(f.flip.chosen) + " (" + fixed(100 * f.flip.gap, 1) + " cm apart along " +
           f.flip.axis + ", uncertainty " + fixed(100 * f.flip.sigma, 1) + " cm; P(swap) " + fixed(f.flip.p_swap, 2) +
           ")";
  }

  // `order by`: a stable sort of the ranked rows by each key in turn. Directions
  // project centroids on the scene's reference view (right) and up axis, so
  // left-right orders are view dependent (the rows say so).
  void order_rows(std::vector<Row>& out, const std::vector<ast::OrderKey>& order) {
    const OrdinalFrame view = reference_frame(s_);
    bool by_view = false;
    std::vector<std::vector<double>> keys(out.size());
    for (std::size_t r = 0; r < out.size(); ++r) {
      const Index x = s_.by_id.at(out[r].id);
      const Eigen::Vector3d& c = s_.nodes[x].centroid;
      for (const ast::OrderKey& k : order) {
        double v = 0;
        switch (k.kind) {
          case ast::OrderKey::Kind::Direction:
            switch (k.from) {  // smaller first
              case ast::Side::Left: v = c.dot(view.right), by_view = true; break;
              case ast::Side::Right: v = -c.dot(view.right), by_view = true; break;
              case ast::Side::Top: v = -c.dot(up_); break;
              case ast::Side::Bottom: v = c.dot(up_); break;
            }
            break;
          case ast::OrderKey::Kind::Attribute: v = attr_value(k.attr, x); break;
          case ast::OrderKey::Kind::Confidence: v = out[r].confidence; break;
        }
        keys[r].push_back(k.descending ? -v : v);
      }
    }
    std::vector<std::size_t> perm(out.size());
    for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = i;
    std::stable_sort(perm.begin(), perm.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
    std::vector<Row> sorted;
    sorted.reserve(out.size());
    for (std::size_t i : perm) {
      sorted.push_back(std::move(out[i]));
      if (by_view) sorted.back().view_dependent = true;
    }
    out = std::move(sorted);
  }

  // Why nothing came out: the first term or reference that matched nothing.
  std::string empty_note() const {
    const std::string scene = quoted(s_.scene.name);
    for (int i = 0; i < n_; ++i) {
      const BoundTerm& t = term(i);
      if (t.node_missing) return "node " + quoted("#" + t.source->pattern.text) + " is not in scene " + scene;
      if (t.label_matches == 0)
        return "term " + quoted(t.source->text) + " matched no node in scene " + scene;
    }
    const std::string tentative =
        tentative_left_out_ == 0 ? ""
                                 : " (tentative nodes were left out; ask for them with " + ctx_.tentative_hint +
                                       " or a filter such as {existence >= 0})";
    for (const std::string& n : reference_notes_) return n + tentative;
    for (const auto& [order, text] : zero_steps_) {
      (void)order;
      return text + tentative;
    }
    return "no node satisfies the whole chain" + tentative;
  }

 private:
  struct TermState {
    bool materialize{false};
    bool done{false};
    std::vector<Index> members;
    std::size_t scanned{0};
    std::unordered_map<Index, bool> cache;
  };
  struct AtomState {
    bool evaluated{false};
    std::vector<Index> refs;
    bool probe_set{false};                     // satisfied holds every node that satisfies it
    std::unordered_set<Index> satisfied;
    std::unique_ptr<CentroidIndex> ref_index;  // or: a k-d tree of refs, probed per candidate
    double ref_max_radius{0};  // the largest box_radius of a reference
  };

  std::size_t tentative_left_out_{0};  // candidates rejected only for being tentative
  const BoundTerm& term(int i) const { return chain_.terms[static_cast<std::size_t>(i)]; }
  TermState& state(int i) { return terms_[static_cast<std::size_t>(i)]; }
  const std::vector<Index>& set(int i) const { return sets_[static_cast<std::size_t>(i)]; }
  void log(const std::string& line) { trace_.push_back(std::string(static_cast<std::size_t>(2 * depth_), ' ') + line); }
  void spend(double units) { budget_.spend(units); }

  Index prev_index(const Row& row) const { return s_.by_id.at(row.path.back().id); }

  // One edge of a row's path: the step it leaves from, the edge, its link.
  struct PathEdge {
    std::size_t step;
    std::uint32_t edge;
    int link;
  };

  // P(exists) of a node: 1 where the store has none (imported graphs).
  double existence(Index x) const { return s_.nodes[x].existence.value_or(1.0); }

  std::string node_text(Index x) const { return s_.nodes[x].label + " #" + std::to_string(s_.nodes[x].id); }

  // Does the statement as asked follow this edge on link l?
  bool passes(const Edge& e, const ast::EdgeFilter& f) const {
    return mode_ == RunMode::Relaxed ? edge_passes_relaxed(e, f) : edge_passes(e, f, ctx_.min_p);
  }

  // "knob #20 <-0.31 drawer #10": one edge of a path.
  std::string edge_text(const Row& row, const PathEdge& pe) const {
    const PathStep& a = row.path[pe.step];
    const PathStep& b = row.path[pe.step + 1];
    return a.label + " #" + std::to_string(a.id) + " " + a.arrow + fixed(s_.edges[pe.edge].posterior, 2) + " " +
           b.label + " #" + std::to_string(b.id);
  }

  // Would the statement as asked let this node answer term t (tentative)?
  bool strict_admits(int t, Index x) const {
    return !s_.nodes[x].tentative || ctx_.include_tentative || admits_tentative_strictly(term(t));
  }

  // The candidate-parent distribution of a child (the store's, read once per scene).
  const std::vector<Candidate>& candidates_of(NodeId child) {
    if (!ctx_.candidates) {
      ctx_.candidates.emplace();
      for (Candidate& c : store_.scene_candidates(s_.scene.id)) (*ctx_.candidates)[c.child_id].push_back(c);
    }
    static const std::vector<Candidate> none;
    auto it = ctx_.candidates->find(child);
    return it == ctx_.candidates->end() ? none : it->second;
  }

  // The covariance of a node's centroid (cached per scene).
  const Eigen::Matrix3d& covariance(Index x) {
    auto it = ctx_.centroid_cov.find(x);
    if (it != ctx_.centroid_cov.end()) return it->second;
    const Node& n = s_.nodes[x];
    std::optional<PointCloud> pc;
    if (n.point_count > 0 && n.observation_count > 0) pc = store_.geometry(n.id);
    spend(pc ? static_cast<double>(pc->xyz.size()) : 1.0);
    return ctx_.centroid_cov.emplace(x, centroid_covariance(n, pc ? &*pc : nullptr)).first->second;
  }

  // Applies term ci's selectors to `group` in frame f (children of `parent`,
  // or the scene's candidates), recording the picks that could have gone to
  // another candidate (Strict) or widening each pick by them (Positions).
  std::vector<Index> select(int ci, const OrdinalFrame& f, std::vector<Index> group, bool has_parent, Index parent) {
    for (const ast::Selector& sel : term(ci).source->selectors) {
      std::vector<Index> picked = apply_selector(s_, f, group, sel);
      if (mode_ != RunMode::Relaxed) {
        const auto cov = [this](Index x) -> const Eigen::Matrix3d& { return covariance(x); };
        for (const PositionFlip& pf : selector_flips(s_, f, group, picked, sel, cov)) {
          spend(static_cast<double>(group.size()));
          flips_.push_back({ci, has_parent, parent, pf, sel.text});
          if (mode_ == RunMode::Positions) picked.push_back(pf.other);
        }
        sort_unique(picked);
      }
      group = std::move(picked);
    }
    return group;
  }

  // Why a reasoned row is uncertain, and its parent alternatives (Strict rows
  // with a path): runner-up parents within kRunnerUpMargin, label matches
  // near the threshold, tentative nodes, position picks (flips_).
  void annotate(Row& row, const std::vector<PathEdge>& path_edges) {
    std::vector<std::string> reasons;
    for (const PathEdge& pe : path_edges) {
      const Edge& e = s_.edges[pe.edge];
      // The other parents the child could have: its stored distribution (the
      // null parent included) and its other parent edges of the same kind.
      std::vector<std::pair<double, NodeId>> others;
      bool edge_in_distribution = false;
      for (const Candidate& c : candidates_of(e.child_id)) {
        if (c.parent_id == e.parent_id) {
          edge_in_distribution = true;
          continue;
        }
        others.emplace_back(c.probability, c.parent_id);
      }
      // Stage 4 moves a unit's edge from its object to a carrier: the object
      // is then the distribution's entry with the edge's posterior.
      if (!edge_in_distribution) {
        auto same = std::find_if(others.begin(), others.end(),
                                 [&](const auto& o) { return std::abs(o.first - e.posterior) < 1e-9; });
        if (same != others.end()) others.erase(same);
      }
      for (std::uint32_t k : s_.parent_edges[s_.by_id.at(e.child_id)]) {
        const Edge& o = s_.edges[k];
        if (k == pe.edge || o.kind != e.kind || o.parent_id == e.parent_id) continue;
        // Two confirmed parents are both true (a switch for two lights), not rivals.
        if (o.status == EdgeStatus::Confirmed && e.status == EdgeStatus::Confirmed) continue;
        if (std::none_of(others.begin(), others.end(), [&](const auto& x) { return x.second == o.parent_id; }))
          others.emplace_back(o.posterior, o.parent_id);
      }
      const auto best = std::max_element(others.begin(), others.end());
      if (best == others.end() || e.posterior - best->first > kRunnerUpMargin) continue;
      const Index child = s_.by_id.at(e.child_id);
      const Node* parent = best->second == kNoNode ? nullptr : s_.find(best->second);
      const std::string parent_text = parent ? parent->label + " #" + std::to_string(parent->id) : "no parent";
      const std::string why = "runner-up parent of " + node_text(child) + ": " + parent_text + " (" +
                              fixed(best->first, 2) + " vs " + fixed(e.posterior, 2) + ")";
      reasons.push_back(why);
      Alternative alt;
      alt.kind = "parent";
      alt.probability = best->first;
      alt.id = parent ? parent->id : 0;
      alt.label = parent ? parent->label : "(no parent)";
      PathStep c = step(child, -1);
      c.posterior = best->first, c.edge_kind = to_string(e.kind), c.arrow = "<-";
      alt.path.push_back(c);
      PathStep ps;
      ps.id = alt.id, ps.label = alt.label, ps.role = parent ? to_string(parent->role) : "";
      if (parent) ps.external_id = parent->external_id;
      alt.path.push_back(ps);
      alt.reason = why;
      row.alternatives.push_back(std::move(alt));
    }
    for (const PathStep& st : row.path) {
      if (st.term < 0) continue;
      const Index x = s_.by_id.at(st.id);
      const BoundTerm& t = term(st.term);
      const double ls = label_score(st.term, x);
      if (const BoundTerm::VoteMatch* v = t.vote_match(x))
        reasons.push_back("label from votes: " + node_text(x) + " was also seen as '" + v->label + "' (" +
                          fixed(100.0 * v->share, 0) + "% of its label votes match '" + t.source->pattern.text +
                          "'; label score " + fixed(ls, 2) + ")");
      else if (t.source->pattern.kind == ast::PatternKind::Similar && ls < kLabelNearThreshold)
        reasons.push_back("label match near its threshold: '" + s_.nodes[x].label + "' for '" + t.source->pattern.text +
                          "' scores " + fixed(ls, 2) + " (threshold 0.75)");
      if (s_.nodes[x].tentative)
        reasons.push_back("tentative node on the chain: " + node_text(x) + " (exists " +
                          fixed(existence(x), 2) + ")");
    }
    for (const TermFlip& f : flips_)
      if (picks(row, f, s_, parent_term_of(f.term))) reasons.push_back(flip_text(f));
    for (const std::string& r : reasons) row.reason += (row.reason.empty() ? "" : "; ") + r;
  }

  // Why a Relaxed or Positions row is not an answer: the edges below the cut,
  // the tentative nodes the statement left out.
  std::string what_missed(const Row& row, const std::vector<PathEdge>& path_edges) const {
    std::map<std::string, std::vector<std::string>> below;  // cut -> edges
    for (const PathEdge& pe : path_edges) {
      const ast::EdgeFilter& f = chain_.source->links[static_cast<std::size_t>(pe.link)].filter;
      if (!edge_passes(s_.edges[pe.edge], f, ctx_.min_p)) below[edge_cut_text(f, ctx_.min_p)].push_back(edge_text(row, pe));
    }
    std::vector<std::string> parts;
    for (const auto& [cut, edges] : below) {
      std::string t = std::to_string(edges.size()) + (edges.size() == 1 ? " edge" : " edges") + " below " + cut + ": ";
      for (std::size_t k = 0; k < edges.size(); ++k) t += (k ? ", " : "") + edges[k];
      parts.push_back(t);
    }
    for (const PathStep& st : row.path) {
      if (st.term < 0) continue;
      const Index x = s_.by_id.at(st.id);
      if (!strict_admits(st.term, x))
        parts.push_back("tentative: " + node_text(x) + " (exists " + fixed(existence(x), 2) + ")");
    }
    std::string out;
    for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
    return out;
  }

  PathStep step(Index x, int term_index) const {
    const Node& n = s_.nodes[x];
    PathStep st;
    st.id = n.id, st.external_id = n.external_id, st.label = n.label, st.role = to_string(n.role);
    st.term = term_index;
    if (term_index >= 0) {
      st.label_score = label_score(term_index, x);
      st.label_from_votes = term(term_index).vote_match(x) != nullptr;
    }
    return st;
  }

  std::string describe_term(int i) const {
    return "term " + std::to_string(i + 1) + " " + quoted(term(i).source->text);
  }
  std::string probe_text() const {
    if (!seed_.probe) return "";
    return " around " + quoted(seed_.probe->source->text);
  }

  double label_score(int i, Index x) const { return term(i).label_score(s_, x); }

  double attr_value(ast::Attr a, Index x) const {
    const Node& n = s_.nodes[x];
    switch (a) {
      case ast::Attr::Posterior: return s_.best_parent_posterior[x];
      case ast::Attr::Score: return n.score;
      case ast::Attr::Seen: return static_cast<double>(n.observation_count);
      case ast::Attr::Points: return static_cast<double>(n.point_count);
      case ast::Attr::Volume: return n.box.volume();
      case ast::Attr::Height: {
        auto [lo, hi] = box_interval(n.box, up_);
        return n.box.is_empty() ? 0.0 : hi - lo;
      }
      case ast::Attr::X: return n.centroid.x();
      case ast::Attr::Y: return n.centroid.y();
      case ast::Attr::Z: return n.centroid.z();
      case ast::Attr::Id: return static_cast<double>(n.id);
      case ast::Attr::Existence: return n.existence.value_or(1.0);
    }
    return 0;
  }

  // Tentative nodes match a term only when the statement asks for them or
  // the term filters on existence.
  bool admits_tentative(const BoundTerm& t) const {
    if (mode_ == RunMode::Relaxed) return true;
    return ctx_.include_tentative || admits_tentative_strictly(t);
  }
  bool admits_tentative_strictly(const BoundTerm& t) const {
    for (const ast::AttrFilter& f : t.source->attrs)
      if (f.attr == ast::Attr::Existence) return true;
    return false;
  }

  bool base(int i, Index x) {
    spend(1);
    const BoundTerm& t = term(i);
    const Node& n = s_.nodes[x];
    if (n.status != NodeStatus::Active) return false;
    if (t.source->role && n.role != *t.source->role) return false;
    if (n.tentative && !admits_tentative(t)) {
      ++tentative_left_out_;
      return false;
    }
    switch (t.source->pattern.kind) {
      case ast::PatternKind::Any: break;
      case ast::PatternKind::NodeRef:
        if (!t.node || *t.node != x) return false;
        break;
      default:
        if (t.label_score(s_, x) <= 0) return false;
    }
    for (const ast::AttrFilter& f : t.source->attrs)
      if (!ast::compare(attr_value(f.attr, x), f.op, f.value)) return false;
    return true;
  }

  bool accept(int i, Index x) {
    TermState& st = state(i);
    if (st.materialize) {
      const std::vector<Index>& m = materialized(i);
      return std::binary_search(m.begin(), m.end(), x);
    }
    auto it = st.cache.find(x);
    if (it != st.cache.end()) return it->second;
    const BoundTerm& t = term(i);
    const bool ok = base(i, x) && (!t.predicate || eval_node(*t.predicate, x));
    st.cache.emplace(x, ok);
    return ok;
  }

  std::vector<Index> candidates(int i, Access access, const BoundPredicate* probe) {
    const BoundTerm& t = term(i);
    std::vector<Index> out;
    switch (access) {
      case Access::NodeRef:
        if (t.node) out.push_back(*t.node);
        break;
      case Access::LabelIndex:
        out = t.label_candidates(s_);
        break;
      case Access::FullScan:
        out.resize(s_.nodes.size());
        for (Index k = 0; k < out.size(); ++k) out[k] = k;
        break;
      case Access::RTreeProbe:
      case Access::KdTreeProbe:
        for (Index b : refs(*probe)) {
          for (Index x : probe_around(access, probe->op, probe->distance, b)) out.push_back(x);
        }
        sort_unique(out);
        break;
    }
    return out;
  }

  // Nodes that may satisfy `op` against b (a superset), from the store's indexes.
  std::vector<Index> probe_around(Access access, ast::SpatialOp op, double d, Index b) {
    const Node& nb = s_.nodes[b];
    const double reach = probe_reach(op, d, nb);
    std::vector<Index> out;
    if (access == Access::RTreeProbe) {
      Box3 q = nb.box;
      q.min.array() -= reach;
      q.max.array() += reach;
      for (NodeId id : store_.nodes_overlapping(s_.scene.id, q)) {
        auto it = s_.by_id.find(id);
        if (it != s_.by_id.end()) out.push_back(it->second);
      }
    } else {
      const double r = reach + box_radius(nb) + s_.max_box_radius;
      for (const Neighbor& nn : s_.kd_tree().within(nb.centroid, r)) out.push_back(static_cast<Index>(nn.id));
    }
    spend(static_cast<double>(out.size()));
    return out;
  }

  const std::vector<Index>& refs(const BoundPredicate& p) { return atom(p).refs; }

  AtomState& atom(const BoundPredicate& p) {
    AtomState& st = atoms_[&p];
    if (st.evaluated) return st;
    st.evaluated = true;
    Run sub(store_, ctx_, *p.reference, depth_ + 1, trace_, budget_);
    log("reference of " + quoted(p.source->text) + ":");
    sub.execute();
    st.refs = sub.answers();
    log("reference " + quoted(p.reference->source->text) + " matched " + std::to_string(st.refs.size()) + " node(s)");
    if (st.refs.empty())
      reference_notes_.push_back("reference " + quoted(p.reference->source->text) + " of " + quoted(p.source->text) +
                                 " matched nothing" + (sub.empty_note().empty() ? "" : ": " + sub.empty_note()));
    const bool unbounded = !std::isfinite(probe_reach(p.op, p.distance, Node{}));
    const bool set_level = p.op == ast::SpatialOp::Nearest || p.op == ast::SpatialOp::Farthest;
    if (!set_level && !unbounded && st.refs.size() > kBruteForceRefs) {
      // Two plans. Probing around every reference costs references x the
      // nodes near each: in a crowded scene (6,000 x 6,000 boxes within reach
      // of each other) that is every pair. Probing a k-d tree of the
      // references once per candidate stops at the first reference that
      // satisfies the predicate, usually one of the nearest few.
      double around_refs = 0;
      const Access a = choose_probe_index(s_, p.op, p.distance, st.refs.size(), &around_refs);
      const double candidates = static_cast<double>(candidate_estimate(p));
      const double per_candidate = candidates * (kKdProbeCost + kReferenceProbeTests);
      if (per_candidate < around_refs) {
        std::vector<NodeId> ids(st.refs.size());
        std::vector<Eigen::Vector3d> centroids(st.refs.size());
        for (std::size_t k = 0; k < st.refs.size(); ++k) {
          ids[k] = static_cast<NodeId>(k);
          centroids[k] = s_.nodes[st.refs[k]].centroid;
          st.ref_max_radius = std::max(st.ref_max_radius, box_radius(s_.nodes[st.refs[k]]));
        }
        st.ref_index = std::make_unique<CentroidIndex>(std::move(ids), std::move(centroids));
        budget_.hold(st.refs.size() * 64);
        log("predicate " + quoted(p.source->text) + ": " + std::to_string(st.refs.size()) +
            " references, a k-d tree of them probed per candidate (at most " +
            std::to_string(static_cast<std::size_t>(candidates)) + ")");
      } else {
        for (Index b : st.refs)
          for (Index x : probe_around(a, p.op, p.distance, b))
            if (test(p, x, b)) st.satisfied.insert(x);
        st.probe_set = true;
        log("predicate " + quoted(p.source->text) + ": " + std::to_string(st.refs.size()) + " references, " +
            to_string(a) + " -> " + std::to_string(st.satisfied.size()) + " nodes satisfy it");
      }
    } else if (!set_level) {
      log("predicate " + quoted(p.source->text) + ": " + std::to_string(st.refs.size()) +
          " reference(s), tested box by box");
    }
    return st;
  }

  bool test(const BoundPredicate& p, Index x, Index b) {
    spend(1);
    const OrdinalFrame* f = nullptr;
    if (p.op == ast::SpatialOp::LeftOf || p.op == ast::SpatialOp::RightOf) f = &node_frame(ctx_, b);
    return spatial_test(p.op, p.distance, s_.nodes[x], s_.nodes[b], up_, f);
  }

  // Does x satisfy p against a reference found through the references' k-d
  // tree? The nearest few first: in a crowded scene one of them nearly always
  // does, so the full radius search runs only for the others.
  bool reference_probe(const BoundPredicate& p, const AtomState& st, Index x) {
    const Node& nx = s_.nodes[x];
    const double radius = probe_reach(p.op, p.distance, nx) + box_radius(nx) + st.ref_max_radius;
    spend(kKdProbeCost);
    const std::vector<Neighbor> nearest = st.ref_index->nearest(nx.centroid, kReferenceProbeTests);
    for (const Neighbor& nb : nearest) {
      if (nb.distance > radius) return false;  // sorted: the rest are farther still
      if (test(p, x, st.refs[static_cast<std::size_t>(nb.id)])) return true;
    }
    if (nearest.size() < kReferenceProbeTests) return false;  // every reference was tested
    const std::vector<Neighbor> around = st.ref_index->within(nx.centroid, radius);
    spend(static_cast<double>(around.size()));
    for (std::size_t k = nearest.size(); k < around.size(); ++k)
      if (test(p, x, st.refs[static_cast<std::size_t>(around[k].id)])) return true;
    return false;
  }

  // How many nodes the term carrying predicate `p` may test (its label index
  // estimate): the per-candidate plan's cost.
  std::size_t candidate_estimate(const BoundPredicate& p) const {
    std::function<bool(const BoundExpr&)> holds = [&](const BoundExpr& e) {
      if (e.kind == ast::PredExpr::Kind::Atom) return e.atom.get() == &p;
      for (const auto& o : e.operands)
        if (holds(*o)) return true;
      return false;
    };
    for (int i = 0; i < n_; ++i) {
      const BoundTerm& t = term(i);
      if (!t.predicate || !holds(*t.predicate)) continue;
      if (t.source->pattern.kind == ast::PatternKind::NodeRef) return 1;
      if (t.source->pattern.kind == ast::PatternKind::Any) return s_.nodes.size();
      return t.label_matches;
    }
    return s_.nodes.size();
  }

  bool atom_test(const BoundPredicate& p, Index x) {
    AtomState& st = atom(p);
    if (st.probe_set) return st.satisfied.count(x) > 0;
    if (st.ref_index) return reference_probe(p, st, x);
    for (Index b : st.refs)
      if (test(p, x, b)) return true;
    return false;
  }

  bool eval_node(const BoundExpr& e, Index x) {
    switch (e.kind) {
      case ast::PredExpr::Kind::Atom: return atom_test(*e.atom, x);
      case ast::PredExpr::Kind::And:
        for (const auto& o : e.operands)
          if (!eval_node(*o, x)) return false;
        return true;
      case ast::PredExpr::Kind::Or:
        for (const auto& o : e.operands)
          if (eval_node(*o, x)) return true;
        return false;
      case ast::PredExpr::Kind::Not: return !eval_node(*e.operands[0], x);
    }
    return false;
  }

  // Set semantics (needed once nearest / farthest appear): `and` filters left
  // to right, `or` unites, `not` complements within the input set.
  std::vector<Index> eval_set(const BoundExpr& e, const std::vector<Index>& in) {
    std::vector<Index> out;
    switch (e.kind) {
      case ast::PredExpr::Kind::Atom: {
        const BoundPredicate& p = *e.atom;
        if (p.op != ast::SpatialOp::Nearest && p.op != ast::SpatialOp::Farthest) {
          for (Index x : in)
            if (atom_test(p, x)) out.push_back(x);
          return out;
        }
        const std::vector<Index>& r = refs(p);
        std::vector<std::pair<double, Index>> gaps;
        for (Index x : in) {
          double g = INFINITY;
          for (Index b : r) {
            spend(1);
            if (b != x) g = std::min(g, box_gap(s_.nodes[x].box, s_.nodes[b].box));
          }
          if (std::isfinite(g) && (p.op == ast::SpatialOp::Farthest || g <= p.distance)) gaps.emplace_back(g, x);
        }
        if (gaps.empty()) return out;
        double best = gaps.front().first;
        for (const auto& [g, x] : gaps) best = p.op == ast::SpatialOp::Nearest ? std::min(best, g) : std::max(best, g);
        for (const auto& [g, x] : gaps)
          if (std::abs(g - best) <= kNearestTie) out.push_back(x);
        return out;
      }
      case ast::PredExpr::Kind::And: {
        out = in;
        for (const auto& o : e.operands) out = eval_set(*o, out);
        return out;
      }
      case ast::PredExpr::Kind::Or: {
        for (const auto& o : e.operands) {
          std::vector<Index> part = eval_set(*o, in);
          out.insert(out.end(), part.begin(), part.end());
        }
        sort_unique(out);
        return out;
      }
      case ast::PredExpr::Kind::Not: {
        const std::vector<Index> sub = eval_set(*e.operands[0], in);
        std::set_difference(in.begin(), in.end(), sub.begin(), sub.end(), std::back_inserter(out));
        return out;
      }
    }
    return out;
  }

  // The whole candidate set of a term (for set-level predicates and ordinals
  // of a term with no parent in the query).
  const std::vector<Index>& materialized(int i) {
    TermState& st = state(i);
    if (st.done) return st.members;
    st.done = true;
    const BoundTerm& t = term(i);
    Access access = t.source->pattern.kind == ast::PatternKind::NodeRef ? Access::NodeRef
                    : t.source->pattern.kind == ast::PatternKind::Any   ? Access::FullScan
                                                                       : Access::LabelIndex;
    const BoundPredicate* probe = nullptr;
    if (seed_.term == i && seed_.probe) access = seed_.access, probe = seed_.probe;
    const std::vector<Index> cand = candidates(i, access, probe);
    st.scanned = cand.size();
    std::vector<Index> kept;
    for (Index x : cand)
      if (base(i, x)) kept.push_back(x);
    if (t.predicate) {
      if (t.predicate->set_level) {
        kept = eval_set(*t.predicate, kept);
      } else {
        std::vector<Index> k2;
        for (Index x : kept)
          if (eval_node(*t.predicate, x)) k2.push_back(x);
        kept = std::move(k2);
      }
    }
    if (!t.source->selectors.empty() && t.parent_link < 0) {
      const OrdinalFrame f = reference_frame(s_);
      const std::size_t before = kept.size();
      sort_unique(kept);
      kept = select(i, f, std::move(kept), false, 0);
      log("positions of " + describe_term(i) + " in the scene's reference view (right = " + vec(f.right) + "): " +
          std::to_string(before) + " -> " + std::to_string(kept.size()));
    }
    st.members = std::move(kept);
    return st.members;
  }

  static std::string vec(const Eigen::Vector3d& v) {
    std::ostringstream o;
    o.precision(2);
    o << std::fixed << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
    return o.str();
  }

  // ---- graph walks ----

  struct LinkWalk {
    bool up;          // toward parents
    bool transitive;  // <<- / ->>
  };
  LinkWalk link_walk(int l, bool from_left) const {
    const ast::Arrow a = chain_.source->links[static_cast<std::size_t>(l)].arrow;
    const bool left_is_child = a == ast::Arrow::ChildOf || a == ast::Arrow::DescendantOf;
    return {from_left == left_is_child,  // walking from the child side goes to parents
            a == ast::Arrow::DescendantOf || a == ast::Arrow::AncestorOf};
  }

  // The nodes x reaches along link l. For a transitive link `closure` (when
  // given) receives the predecessor tree; the work is linear in the edges
  // looked at, and so is the memory.
  std::vector<Hop> hops(int l, bool from_left, Index x, Closure* closure = nullptr) {
    const ast::EdgeFilter& filter = chain_.source->links[static_cast<std::size_t>(l)].filter;
    const LinkWalk w = link_walk(l, from_left);
    auto next_edges = [&](Index n) -> const std::vector<std::uint32_t>& {
      return w.up ? s_.parent_edges[n] : s_.child_edges[n];
    };
    auto other = [&](const Edge& e) { return s_.by_id.at(w.up ? e.parent_id : e.child_id); };
    std::vector<Hop> out;
    if (!w.transitive) {
      for (std::uint32_t e : next_edges(x)) {
        spend(1);
        const Edge& edge = s_.edges[e];
        if (passes(edge, filter)) out.push_back({other(edge), edge.posterior, e, edge.posterior});
      }
      return out;
    }
    // Best-first over products of posteriors and of the existence of the
    // nodes passed through (each <= 1), so the first time a node is popped
    // its path is the most probable one.
    if (stamp_.size() != s_.nodes.size()) {
      stamp_.assign(s_.nodes.size(), 0);
      best_.assign(s_.nodes.size(), 0.0);
      conf_.assign(s_.nodes.size(), 0.0);
      pred_.assign(s_.nodes.size(), 0);
      pred_edge_.assign(s_.nodes.size(), 0);
      done_.assign(s_.nodes.size(), 0);
    }
    if (++walk_id_ == 0) std::fill(stamp_.begin(), stamp_.end(), 0), walk_id_ = 1;
    auto seen = [&](Index n) { return stamp_[n] == walk_id_; };
    auto touch = [&](Index n) {
      if (!seen(n)) stamp_[n] = walk_id_, done_[n] = 0, best_[n] = -1.0;
    };
    struct Item {
      double w;
      Index n;
      bool operator<(const Item& o) const { return w < o.w || (w == o.w && n > o.n); }
    };
    std::priority_queue<Item> q;
    touch(x);
    best_[x] = 1.0;
    conf_[x] = 1.0;
    q.push({1.0, x});
    while (!q.empty()) {
      const Item it = q.top();
      q.pop();
      if (done_[it.n]) continue;
      done_[it.n] = 1;
      if (it.n != x) out.push_back({it.n, conf_[it.n], pred_edge_[it.n], it.w});
      const double through = it.n == x ? 1.0 : existence(it.n);
      for (std::uint32_t e : next_edges(it.n)) {
        spend(1);
        const Edge& edge = s_.edges[e];
        if (!passes(edge, filter)) continue;
        const Index o = other(edge);
        const double wt = it.w * edge.posterior * through;
        touch(o);
        if (done_[o] || best_[o] >= wt) continue;
        best_[o] = wt;
        conf_[o] = conf_[it.n] * edge.posterior;
        pred_[o] = it.n;
        pred_edge_[o] = e;
        q.push({wt, o});
      }
    }
    std::sort(out.begin(), out.end(), [](const Hop& a, const Hop& b) { return a.node < b.node; });
    if (closure) {
      closure->origin = x;
      closure->from_left = from_left;
      closure->nodes.reserve(out.size());
      closure->pred.reserve(out.size());
      closure->edge.reserve(out.size());
      for (const Hop& h : out) {
        closure->nodes.push_back(h.node);
        closure->pred.push_back(pred_[h.node]);
        closure->edge.push_back(pred_edge_[h.node]);
      }
    }
    return out;
  }

  // The nodes strictly between p.left and p.right (left to right) followed by
  // p.right, and the edges between consecutive nodes from p.left on.
  void path_of(std::size_t link, const Pair& p, std::vector<Index>& nodes, std::vector<std::uint32_t>& edges) const {
    nodes.clear();
    edges.clear();
    if (p.closure == kNoClosure) {
      nodes.push_back(p.right);
      edges.push_back(p.edge);
      return;
    }
    const Closure& c = closures_[link][p.closure];
    // Walk the predecessor tree from the far end back to the origin.
    std::vector<Index> rev;  // far end ... first hop
    for (Index n = c.from_left ? p.right : p.left; n != c.origin;) {
      const auto k = static_cast<std::size_t>(std::lower_bound(c.nodes.begin(), c.nodes.end(), n) - c.nodes.begin());
      rev.push_back(n);
      edges.push_back(c.edge[k]);
      n = c.pred[k];
    }
    // rev and edges run from the far end to the origin; the path runs left to right.
    if (c.from_left) {
      std::reverse(rev.begin(), rev.end());
      std::reverse(edges.begin(), edges.end());
      nodes = rev;  // first hop ... p.right
    } else {
      // Origin is p.right: left to right is far end (p.left) ... origin.
      nodes.assign(rev.begin() + 1, rev.end());
      nodes.push_back(c.origin);
    }
  }

  // Ordinals of a term with a query parent: is `child` among the selected
  // children of `parent` (in the parent's frame)?
  bool in_group(int l, bool child_is_left, Index child, Index parent) {
    auto& cache = group_cache_[static_cast<std::size_t>(l)];
    auto it = cache.find(parent);
    if (it == cache.end()) {
      const int ci = child_is_left ? l : l + 1;
      std::vector<Index> group;
      for (const Hop& h : hops(l, /*from_left=*/!child_is_left, parent))
        if (accept(ci, h.node)) group.push_back(h.node);
      sort_unique(group);
      const OrdinalFrame f = node_frame(ctx_, parent);
      group = select(ci, f, std::move(group), true, parent);
      it = cache.emplace(parent, std::move(group)).first;
    }
    return std::binary_search(it->second.begin(), it->second.end(), child);
  }

  bool ordinal_ok(int l, Index left, Index right) {
    const BoundTerm& L = term(l);
    const BoundTerm& R = term(l + 1);
    if (L.parent_link == l && !L.source->selectors.empty()) return in_group(l, true, left, right);
    if (R.parent_link == l && !R.source->selectors.empty()) return in_group(l, false, right, left);
    return true;
  }

  void walk(int l, bool from_left) {
    const int from = from_left ? l : l + 1, to = from_left ? l + 1 : l;
    std::vector<Pair>& pairs = pairs_[static_cast<std::size_t>(l)];
    std::vector<Closure>& closures = closures_[static_cast<std::size_t>(l)];
    const bool transitive = link_walk(l, from_left).transitive;
    std::vector<Index> reached;
    std::size_t visited = 0;
    for (Index x : set(from)) {
      Closure c;
      const std::uint32_t ci = transitive ? static_cast<std::uint32_t>(closures.size()) : kNoClosure;
      bool used = false;
      for (const Hop& h : hops(l, from_left, x, transitive ? &c : nullptr)) {
        ++visited;
        if (!accept(to, h.node)) continue;
        const Index left = from_left ? x : h.node, right = from_left ? h.node : x;
        if (!ordinal_ok(l, left, right)) continue;
        pairs.push_back({left, right, h.weight, h.edge, ci, h.prob});
        budget_.hold(sizeof(Pair));
        reached.push_back(h.node);
        used = true;
      }
      if (used && transitive) {
        budget_.hold(c.nodes.size() * (2 * sizeof(Index) + sizeof(std::uint32_t)) + sizeof(Closure));
        closures.push_back(std::move(c));
      }
    }
    sort_unique(reached);
    sets_[static_cast<std::size_t>(to)] = reached;
    const ast::Link& link = chain_.source->links[static_cast<std::size_t>(l)];
    std::string filter = link.filter.explicit_filter ? " " + link.filter.text : "";
    log("walk " + std::string(ast::to_string(link.arrow)) + filter + " from term " + std::to_string(from + 1) +
        " to " + describe_term(to) + ": " + std::to_string(visited) + " neighbours, kept " +
        std::to_string(reached.size()));
    if (reached.empty())
      zero_steps_.emplace_back(trace_.size(), "no " + quoted(term(to).source->text) + " is linked (" +
                                                  ast::to_string(link.arrow) + ") to the " +
                                                  std::to_string(set(from).size()) + " " +
                                                  quoted(term(from).source->text) + " candidate(s)");
  }

  // Semi-join reduction along the path, both ways: afterwards every node of
  // every term lies on at least one complete assignment.
  void reduce() {
    if (n_ < 2) return;
    auto keep = [](std::vector<Pair>& pairs, const std::vector<Index>& valid, bool by_right) {
      pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                                 [&](const Pair& p) {
                                   return !std::binary_search(valid.begin(), valid.end(), by_right ? p.right : p.left);
                                 }),
                  pairs.end());
    };
    for (int i = n_ - 2; i >= 0; --i) {
      std::vector<Pair>& pairs = pairs_[static_cast<std::size_t>(i)];
      keep(pairs, set(i + 1), true);
      std::vector<Index> lefts;
      for (const Pair& p : pairs) lefts.push_back(p.left);
      sort_unique(lefts);
      std::vector<Index> both;
      std::set_intersection(set(i).begin(), set(i).end(), lefts.begin(), lefts.end(), std::back_inserter(both));
      sets_[static_cast<std::size_t>(i)] = std::move(both);
    }
    for (int i = 0; i + 1 < n_; ++i) {
      std::vector<Pair>& pairs = pairs_[static_cast<std::size_t>(i)];
      keep(pairs, set(i), false);
      std::vector<Index> rights;
      for (const Pair& p : pairs) rights.push_back(p.right);
      sort_unique(rights);
      std::vector<Index> both;
      std::set_intersection(set(i + 1).begin(), set(i + 1).end(), rights.begin(), rights.end(),
                            std::back_inserter(both));
      sets_[static_cast<std::size_t>(i + 1)] = std::move(both);
    }
    log("consistent chains: " + std::to_string(set(chain_.answer).size()) + " answer node(s) for " +
        describe_term(chain_.answer));
  }

  const Store& store_;
  SceneContext& ctx_;
  const SceneData& s_;
  const BoundChain& chain_;
  int depth_;
  std::vector<std::string>& trace_;
  QueryBudget& budget_;
  RunMode mode_;
  int n_;
  Eigen::Vector3d up_;
  SeedChoice seed_;
  std::vector<TermState> terms_;
  std::vector<std::vector<Index>> sets_;
  std::vector<std::vector<Pair>> pairs_;
  std::vector<std::vector<Closure>> closures_;  // per link: the closures its pairs refer to
  std::vector<std::unordered_map<Index, std::vector<Index>>> group_cache_;
  // Scratch for best-first walks, one slot per node, reused by every origin
  // (a stamp marks which walk wrote a slot): no per-origin hash maps.
  std::vector<std::uint32_t> stamp_;
  std::vector<double> best_, conf_;
  std::vector<Index> pred_;
  std::vector<std::uint32_t> pred_edge_;
  std::vector<char> done_;
  std::uint32_t walk_id_{0};
  std::map<const BoundPredicate*, AtomState> atoms_;
  std::vector<std::string> reference_notes_;
  std::vector<std::pair<std::size_t, std::string>> zero_steps_;
  std::vector<TermFlip> flips_;
};

}  // namespace

std::vector<Index> part_children(const SceneData& s, Index node) {
  std::vector<Index> out;
  const ast::EdgeFilter defaults;
  for (std::uint32_t e : s.child_edges[node]) {
    const Edge& edge = s.edges[e];
    if (edge.kind == EdgeKind::Part && edge_passes(edge, defaults)) out.push_back(s.by_id.at(edge.child_id));
  }
  return out;
}

const OrdinalFrame& node_frame(SceneContext& ctx, Index node) {
  auto it = ctx.frames.find(node);
  if (it != ctx.frames.end()) return it->second;
  const SceneData& s = ctx.data;
  auto cams = s.cameras.find(node);
  static const std::vector<Eigen::Vector3d> none;
  return ctx.frames.emplace(node, parent_frame(s, node, cams == s.cameras.end() ? none : cams->second, part_children(s, node)))
      .first->second;
}

Row make_row(const SceneData& s, Index x) {
  const Node& n = s.nodes[x];
  Row r;
  r.scene = s.scene.name;
  r.scene_id = s.scene.id;
  r.id = n.id;
  r.external_id = n.external_id;
  r.label = n.label;
  r.role = to_string(n.role);
  r.centroid = n.centroid;
  r.box_min = n.box.min;
  r.box_max = n.box.max;
  r.box_center = n.box.center();
  r.box_half_extents = 0.5 * n.box.extent();
  r.score = n.score;
  r.confidence = 1.0;
  r.probability = n.existence.value_or(1.0);
  r.existence = n.existence;
  r.tentative = n.tentative;
  return r;
}

QueryBudget::QueryBudget(const QueryLimits& limits, const std::atomic<bool>* stop)
    : limits_(limits),
      stop_(stop),
      deadline_(std::chrono::steady_clock::now() +
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(std::min(limits.seconds, 1e9)))) {}

void QueryBudget::spend(double units) {
  work_ += units;
  if (stop_ && stop_->load(std::memory_order_relaxed)) throw QueryError(QueryError::Kind::Interrupted, "interrupted");
  if (work_ > limits_.work)
    throw QueryError(QueryError::Kind::Limit, "query too expensive: more than " + short_number(limits_.work) +
                                                  " tests and hops (narrow a term)");
  if (work_ >= next_clock_check_) {
    next_clock_check_ = work_ + 65536;
    if (std::chrono::steady_clock::now() > deadline_)
      throw QueryError(QueryError::Kind::Limit, "query stopped after its time limit of " +
                                                    short_number(limits_.seconds) + " s (narrow a term)");
  }
}

void QueryBudget::hold(std::size_t bytes) {
  held_ += bytes;
  if (held_ > limits_.memory_mb * std::size_t(1 << 20))
    throw QueryError(QueryError::Kind::Limit, "query stopped at its memory limit of " +
                                                  std::to_string(limits_.memory_mb) +
                                                  " MiB of intermediate results (narrow a term)");
}

ExecutionResult execute_chain(const Store& store, SceneContext& ctx, const BoundChain& chain,
                              const QueryLimits& limits, std::size_t with_paths, const std::atomic<bool>* stop,
                              const std::vector<ast::OrderKey>& order) {
  ExecutionResult out;
  QueryBudget budget(limits, stop);
  Run run(store, ctx, chain, 0, out.trace, budget);
  run.execute();
  out.rows = run.rows(with_paths, order);
  if (!order.empty()) {
    std::string keys;
    for (const ast::OrderKey& k : order) keys += (keys.empty() ? "" : ", ") + k.text;
    out.trace.push_back("order by " + keys + " (then probability, id)");
  }
  if (out.rows.empty()) out.note = run.empty_note();
  std::unordered_set<std::int64_t> given;  // answer nodes already shown (rows, alternatives)
  for (const Row& r : out.rows) given.insert(r.id);
  std::vector<std::string> scratch;  // the extra runs' own steps stay out of `explain`
  // Alternatives by position: the chains through the candidates a selector
  // could have picked, attached to the rows whose pick they could replace.
  if (!run.flips().empty() && with_paths > 0) {
    Run wide(store, ctx, chain, 0, scratch, budget, RunMode::Positions);
    wide.execute();
    for (Row& alt : wide.rows(SIZE_MAX, {}, &given)) {
      for (const TermFlip& f : run.flips()) {
        if (!Run::passes_through(alt, f, ctx.data, run.parent_term_of(f.term))) continue;
        for (std::size_t k = 0; k < out.rows.size() && k < with_paths; ++k) {
          Row& row = out.rows[k];
          if (!Run::picks(row, f, ctx.data, run.parent_term_of(f.term))) continue;
          Alternative a;
          a.kind = "position";
          a.probability = alt.probability;
          a.id = alt.id;
          a.label = alt.label;
          a.path = alt.path;
          a.reason = run.flip_text(f);
          row.alternatives.push_back(std::move(a));
        }
      }
    }
    for (Row& row : out.rows)
      std::stable_sort(row.alternatives.begin(), row.alternatives.end(),
                       [](const Alternative& l, const Alternative& r) { return l.probability > r.probability; });
  }
  for (std::size_t k = 0; k < out.rows.size() && k < with_paths; ++k)
    if (out.rows[k].uncertain())
      out.trace.push_back("uncertain: " + out.rows[k].label + " #" + std::to_string(out.rows[k].id) + ": " +
                          out.rows[k].reason);
  // Near-misses: a short answer's chains just below the cut.
  if (out.rows.size() < kShortAnswer) {
    Run relaxed(store, ctx, chain, 0, scratch, budget, RunMode::Relaxed);
    relaxed.execute();
    std::vector<Row> misses = relaxed.rows(kNearMissMax, {}, &given);
    if (misses.size() > kNearMissMax) misses.resize(kNearMissMax);
    for (Row& m : misses) {
      if (m.reason.empty()) m.reason = "picked only when the weaker links and tentative nodes count";
      out.trace.push_back("near miss: " + m.label + " #" + std::to_string(m.id) + " p=" + fixed(m.probability, 3) +
                          ": " + m.reason);
    }
    out.near_misses = std::move(misses);
  }
  return out;
}

}  // namespace fsg::ql
