#include "query/edge_rule.h"

namespace fsg::ql {

bool edge_passes(const Edge& e, const ast::EdgeFilter& f) {
  if (e.kind == EdgeKind::Part ? !f.part : !f.remote) return false;
  if (f.status && e.status != *f.status) return false;
  if (f.any) return true;
  if (f.posterior) return ast::compare(e.posterior, f.posterior->first, f.posterior->second);
  if (f.status) return true;
  return e.status == EdgeStatus::Confirmed || e.posterior >= kDefaultPosteriorThreshold;
}

}  // namespace fsg::ql
