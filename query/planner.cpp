#include "query/planner.h"

#include "query/spatial.h"

#include <cmath>

namespace fsg::ql {
namespace {

bool probe_able(ast::SpatialOp op) {
  return op == ast::SpatialOp::Near || op == ast::SpatialOp::On || op == ast::SpatialOp::Inside ||
         op == ast::SpatialOp::LeftOf || op == ast::SpatialOp::RightOf;
}

void collect_conjuncts(const BoundExpr& e, std::vector<const BoundPredicate*>& out) {
  if (e.kind == ast::PredExpr::Kind::Atom) out.push_back(e.atom.get());
  if (e.kind == ast::PredExpr::Kind::And)
    for (const auto& o : e.operands) collect_conjuncts(*o, out);
}

double scene_volume(const SceneData& s) {
  const Eigen::Vector3d e = s.bounds.extent().cwiseMax(0.1);
  return e.prod();
}

}  // namespace

const char* to_string(Access a) {
  switch (a) {
    case Access::NodeRef: return "node reference";
    case Access::LabelIndex: return "label index";
    case Access::FullScan: return "full scan";
    case Access::RTreeProbe: return "R*Tree box probes (SQLite)";
    case Access::KdTreeProbe: return "k-d tree radius probes (in memory)";
  }
  return "?";
}

bool is_top_level_conjunct(const BoundExpr& expr, const BoundPredicate& atom) {
  if (expr.set_level) return false;
  std::vector<const BoundPredicate*> c;
  collect_conjuncts(expr, c);
  for (const BoundPredicate* p : c)
    if (p == &atom) return true;
  return false;
}

Access choose_probe_index(const SceneData& s, ast::SpatialOp op, double d, std::size_t refs, double* cost) {
  // Expected hits from the node density: the R*Tree probes B's box grown by d;
  // the k-d tree must search centroids within d + B's half-diagonal + the
  // largest half-diagonal of the scene, so one huge node makes it poor.
  const double n = static_cast<double>(s.nodes.size());
  const double density = n / scene_volume(s);
  const double typical = s.median_half_diagonal;
  const double rt_side = 2 * (typical + d);
  const double rt_hits = std::min(n, density * rt_side * rt_side * rt_side);
  const double kd_r = d + typical + s.max_box_radius;
  const double kd_hits = std::min(n, density * 4.18879 * kd_r * kd_r * kd_r);
  const double rt = static_cast<double>(refs) * (kRTreeProbeCost + rt_hits);
  const double kd = static_cast<double>(refs) * (kKdProbeCost + kd_hits);
  (void)op;
  if (cost) *cost = std::min(rt, kd);
  return kd <= rt ? Access::KdTreeProbe : Access::RTreeProbe;
}

SeedChoice choose_seed(const SceneData& s, const BoundChain& chain,
                       const std::function<std::size_t(const BoundPredicate&)>& ref_size) {
  SeedChoice best;
  best.cost = INFINITY;
  for (int i = 0; i < static_cast<int>(chain.terms.size()); ++i) {
    const BoundTerm& t = chain.terms[static_cast<std::size_t>(i)];
    SeedChoice c;
    c.term = i;
    if (t.source->pattern.kind == ast::PatternKind::NodeRef) {
      c.access = Access::NodeRef, c.cost = 1;
    } else if (t.source->pattern.kind == ast::PatternKind::Any) {
      c.access = Access::FullScan, c.cost = static_cast<double>(s.nodes.size());
    } else {
      c.access = Access::LabelIndex, c.cost = static_cast<double>(t.label_matches);
    }
    if (t.predicate && c.access != Access::NodeRef) {
      std::vector<const BoundPredicate*> conj;
      if (!t.predicate->set_level) collect_conjuncts(*t.predicate, conj);
      for (const BoundPredicate* p : conj) {
        if (!probe_able(p->op)) continue;
        double cost = 0;
        const Access a = choose_probe_index(s, p->op, p->distance, ref_size(*p), &cost);
        if (cost < c.cost) c.cost = cost, c.access = a, c.probe = p;
      }
    }
    if (c.cost < best.cost) best = c;
  }
  return best;
}

}  // namespace fsg::ql
