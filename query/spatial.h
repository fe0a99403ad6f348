// The spatial predicates on 3D boxes (docs/query-language.md): near, on, in,
// above, below, left of, right of. nearest / farthest are set-level and live
// in the executor. Each takes the optional distance written in the query.
#pragma once

#include "query/ast.h"
#include "query/positions.h"

#include <optional>

namespace fsg::ql {

// Defaults (documented; each is overridden by the distance in `near(0.3m)`).
constexpr double kNearDistance = 0.5;        // near / next to: box gap <= 0.5 m
constexpr double kOnGap = 0.05;              // on: |A bottom - B top| <= 5 cm
constexpr double kInsideMargin = 0.0;        // in: B's box grown by this margin
constexpr double kInsideFraction = 0.5;      // in: more than half of A's volume
constexpr double kAboveFootprintGap = 0.1;   // above/below: footprints within 10 cm
constexpr double kAboveTolerance = 0.01;     // above/below: 1 cm interpenetration allowed
constexpr double kSideDistance = 1.0;        // left of / right of: box gap <= 1 m

double default_distance(ast::SpatialOp op);

// Does A satisfy `op` against B? `b_frame` is B's front frame (left/right of).
bool spatial_test(ast::SpatialOp op, double distance, const Node& a, const Node& b, const Eigen::Vector3d& up,
                  const OrdinalFrame* b_frame);

// How far from B's box a node satisfying op can be (for index probes): any A
// with box_gap(A, B) > reach(op, d) fails the test.
double probe_reach(ast::SpatialOp op, double distance, const Node& b);

// The distance from a node's centroid to the farthest point of its box: any
// point of the box lies within it of the centroid, even when an imported
// centroid lies off the box's centre (or outside it). Radius probes of the
// k-d tree over centroids rely on it.
double box_radius(const Node& n);

// Gap between footprints (boxes projected on the plane normal to up).
double footprint_gap(const Box3& a, const Box3& b, const Eigen::Vector3d& up);

}  // namespace fsg::ql
