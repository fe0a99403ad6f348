#include "query/spatial.h"

#include <algorithm>
#include <cmath>

namespace fsg::ql {
namespace {

// Two horizontal unit axes for `up`.
std::pair<Eigen::Vector3d, Eigen::Vector3d> horizontal_axes(const Eigen::Vector3d& up) {
  Eigen::Vector3d a = std::abs(up.z()) < 0.9 ? Eigen::Vector3d(0, 0, 1) : Eigen::Vector3d(1, 0, 0);
  a = (a - a.dot(up) * up).normalized();
  return {a, up.cross(a).normalized()};
}

double interval_gap(std::pair<double, double> a, std::pair<double, double> b) {
  return std::max({0.0, b.first - a.second, a.first - b.second});
}

}  // namespace

double default_distance(ast::SpatialOp op) {
  switch (op) {
    case ast::SpatialOp::Near: return kNearDistance;
    case ast::SpatialOp::On: return kOnGap;
    case ast::SpatialOp::Inside: return kInsideMargin;
    case ast::SpatialOp::Above:
    case ast::SpatialOp::Below: return kAboveFootprintGap;
    case ast::SpatialOp::LeftOf:
    case ast::SpatialOp::RightOf: return kSideDistance;
    case ast::SpatialOp::Nearest:
    case ast::SpatialOp::Farthest: return INFINITY;
  }
  return 0;
}

double box_radius(const Node& n) {
  if (n.box.is_empty()) return 0.0;
  return (n.centroid - n.box.min).cwiseAbs().cwiseMax((n.centroid - n.box.max).cwiseAbs()).norm();
}

double footprint_gap(const Box3& a, const Box3& b, const Eigen::Vector3d& up) {
  const auto [h1, h2] = horizontal_axes(up);
  const double g1 = interval_gap(box_interval(a, h1), box_interval(b, h1));
  const double g2 = interval_gap(box_interval(a, h2), box_interval(b, h2));
  return std::hypot(g1, g2);
}

bool spatial_test(ast::SpatialOp op, double d, const Node& a, const Node& b, const Eigen::Vector3d& up,
                  const OrdinalFrame* b_frame) {
  if (a.id == b.id) return false;  // nothing is near, on or inside itself
  switch (op) {
    case ast::SpatialOp::Near: return box_gap(a.box, b.box) <= d;
    case ast::SpatialOp::On: {
      const double a_bottom = box_interval(a.box, up).first, b_top = box_interval(b.box, up).second;
      return std::abs(a_bottom - b_top) <= d && footprint_gap(a.box, b.box, up) <= 0.0;
    }
    case ast::SpatialOp::Inside: {
      Box3 grown = b.box;
      grown.min.array() -= d;
      grown.max.array() += d;
      const double va = a.box.volume();
      if (va <= 0) return grown.contains(a.centroid);
      return intersection(a.box, grown).volume() > kInsideFraction * va;
    }
    case ast::SpatialOp::Above:
    case ast::SpatialOp::Below: {
      const auto ia = box_interval(a.box, up), ib = box_interval(b.box, up);
      const bool ok = op == ast::SpatialOp::Above ? ia.first >= ib.second - kAboveTolerance
                                                  : ia.second <= ib.first + kAboveTolerance;
      return ok && footprint_gap(a.box, b.box, up) <= d;
    }
    case ast::SpatialOp::LeftOf:
    case ast::SpatialOp::RightOf: {
      const Eigen::Vector3d right = b_frame ? b_frame->right : Eigen::Vector3d(1, 0, 0);
      const auto ib = box_interval(b.box, right);
      const double ca = a.centroid.dot(right);
      const bool side = op == ast::SpatialOp::LeftOf ? ca < ib.first : ca > ib.second;
      return side && box_gap(a.box, b.box) <= d;
    }
    case ast::SpatialOp::Nearest:
    case ast::SpatialOp::Farthest: return true;  // set-level: handled by the executor
  }
  return false;
}

double probe_reach(ast::SpatialOp op, double d, const Node& b) {
  switch (op) {
    case ast::SpatialOp::Near:
    case ast::SpatialOp::LeftOf:
    case ast::SpatialOp::RightOf: return d;
    case ast::SpatialOp::On: return d;  // footprints overlap and bottom within d of the top
    case ast::SpatialOp::Inside: return d;
    case ast::SpatialOp::Above:
    case ast::SpatialOp::Below: return INFINITY;  // unbounded along up
    default: break;
  }
  (void)b;
  return INFINITY;
}

}  // namespace fsg::ql
