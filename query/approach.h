// The approach frame of a row's node (docs/query-language.md, "Results"): the
// frame a grasp comes in by, along -front. Ordinals use the contract's frame
// of a parent (positions.h); a planner needs a front for every node, a knob or
// a handle included, so this one tries, in order:
//  1. "face normal": the node's own points, seen by cameras: the normal of the
//     plane they lie in (their least principal axis, when the points are flat
//     and the normal mostly horizontal), on the side the cameras saw it from;
//  2. "cameras": the mean horizontal direction toward the cameras that saw it;
//  3. "part children": its part children, when they determine a side;
//  4. "face of its parent LABEL #ID": it sits on one vertical face of its most
//     probable part parent's box (a handle on a fridge door): that face's
//     outward normal;
//  5. "parent ...": the approach frame of that parent (a knob faces where its
//     control panel faces), up the chain;
//  6. "reference view": facing the viewer of the scene's reference view.
#pragma once

#include "query/executor.h"

namespace fsg::ql {

constexpr std::size_t kFacePointsMin = 20;   // fewer stored points: no face normal
constexpr double kFaceFlatness = 0.25;       // least principal variance below this share of the middle one
constexpr double kFaceHorizontalMin = 0.7;   // the normal's horizontal part at least this (a vertical face)
constexpr int kApproachParentDepth = 8;      // how far up the chain a front is borrowed
constexpr double kOnFaceMax = 0.05;          // rule 4: centroid within 5 cm of one vertical face of the parent's box...
constexpr double kOnFaceRatio = 2.0;         // ...and every other one at least twice as far...
constexpr double kOnFaceMargin = 0.01;       // ...and 1 cm farther (a corner is no face)

// Cached per node in ctx.approaches; reads the node's points from `store` once.
const OrdinalFrame& approach_frame(const Store& store, SceneContext& ctx, Index node);

// Rule 4: the outward normal of the one vertical face of `parent` (a box in
// a frame with +z up) that `p` lies on, or nullopt.
std::optional<Eigen::Vector3d> face_of_box(const Box3& parent, const Eigen::Vector3d& p);

// The face normal of points seen from `cameras` (rule 1), or nullopt when the
// points are not flat, the normal not horizontal enough, or there are too few.
std::optional<Eigen::Vector3d> face_normal(const std::vector<Eigen::Vector3f>& points,
                                           const std::vector<Eigen::Vector3d>& cameras, const Eigen::Vector3d& up);

}  // namespace fsg::ql
