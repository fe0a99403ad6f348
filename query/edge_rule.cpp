#include "query/edge_rule.h"

#include <sstream>

namespace fsg::ql {

bool edge_passes(const Edge& e, const ast::EdgeFilter& f, double threshold) {
  if (e.kind == EdgeKind::Part ? !f.part : !f.remote) return false;
  if (f.status && e.status != *f.status) return false;
  if (f.any) return true;
  if (f.posterior) return ast::compare(e.posterior, f.posterior->first, f.posterior->second);
  if (f.status) return true;
  return e.status == EdgeStatus::Confirmed || e.posterior >= threshold;
}

bool edge_passes_relaxed(const Edge& e, const ast::EdgeFilter& f, double floor) {
  if (e.kind == EdgeKind::Part ? !f.part : !f.remote) return false;
  if (f.status && e.status != *f.status) return false;
  if (f.any) return true;
  if (f.posterior) {
    const ast::CmpOp op = f.posterior->first;
    if (op == ast::CmpOp::Ge || op == ast::CmpOp::Gt) return e.posterior >= floor;
    return ast::compare(e.posterior, op, f.posterior->second);
  }
  return e.status == EdgeStatus::Confirmed || e.posterior >= floor;
}

std::string edge_cut_text(const ast::EdgeFilter& f, double threshold) {
  std::ostringstream o;
  if (f.posterior)
    o << "p " << ast::to_string(f.posterior->first) << " " << f.posterior->second;
  else
    o << "p >= " << threshold;
  return o.str();
}

}  // namespace fsg::ql
