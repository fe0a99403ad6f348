// Fragment absorption (a project extension; docs/method.md, "Reconciliation",
// "Fragments inside a larger node"): a node whose box lies inside a larger
// node of the same role and label, the two never seen in one frame, is a
// piece of that node seen on its own (a TV's lower edge seen from one view,
// a second "double bed" from another), even when the point tests fail
// because its points lie on a surface the larger node's cloud does not hold.
#pragma once

#include "engine/config.h"
#include "engine/node_fusion.h"
#include "engine/reconcile.h"

#include <functional>
#include <string>

namespace fsg {

// The share of `small`'s box volume inside `large`'s box grown by `pad` on
// every side (each extent of `small` at least 1 mm, so a planar slice has a volume).
double box_share_inside(const Box3& small, const Box3& large, double pad);

// Whether one of a, b lies inside the other (reconcile.inside_share > 0; off by default):
// same role, objects or carriers, never in one frame (`e`: not covisible, not
// nested), own top labels alike (J >= inside_min_label_similarity), and the
// smaller box at least inside_share inside the larger one grown by
// reconcile.overlap_radius.
bool fragment_inside(const MapNode& a, const MapNode& b, const MergeEvidence& e,
                     const std::function<double(const std::string&, const std::string&)>& J,
                     const ReconcileConfig& c);

}  // namespace fsg
