#include "query/approach.h"

#include <Eigen/Eigenvalues>

#include <algorithm>

namespace fsg::ql {
namespace {

Eigen::Vector3d scene_up(const SceneData& s) {
  return s.scene.up.norm() > 1e-9 ? Eigen::Vector3d(s.scene.up.normalized()) : Eigen::Vector3d::UnitZ();
}

// Rules 1-3: what the node itself says, or nullopt.
std::optional<OrdinalFrame> own_frame(const Store& store, const SceneContext& ctx, Index x) {
  const SceneData& s = ctx.data;
  const Node& n = s.nodes[x];
  const Eigen::Vector3d up = scene_up(s);
  const auto cams = s.cameras.find(x);
  if (cams != s.cameras.end() && n.point_count >= static_cast<std::int64_t>(kFacePointsMin)) {
    const std::optional<PointCloud> pc = store.geometry(n.id);
    if (pc)
      if (const auto normal = face_normal(pc->xyz, cams->second, up)) return make_frame(up, *normal, "face normal");
  }
  if (cams != s.cameras.end()) {
    const OrdinalFrame f = parent_frame(s, x, cams->second, {});
    if (f.source == "cameras") return f;
  }
  const OrdinalFrame f = parent_frame(s, x, {}, part_children(s, x));
  if (f.source == "part children") return f;
  return std::nullopt;
}

// The most probable part parent over the default rule, or nullopt.
std::optional<Index> best_parent(const SceneData& s, Index x) {
  const Edge* best = nullptr;
  const ast::EdgeFilter defaults;
  for (std::uint32_t e : s.parent_edges[x]) {
    const Edge& edge = s.edges[e];
    if (edge.kind == EdgeKind::Part && edge_passes(edge, defaults) && (!best || edge.posterior > best->posterior))
      best = &edge;
  }
  if (!best) return std::nullopt;
  return s.by_id.at(best->parent_id);
}

}  // namespace

std::optional<Eigen::Vector3d> face_of_box(const Box3& b, const Eigen::Vector3d& p) {
  if (b.is_empty()) return std::nullopt;
  const std::pair<double, Eigen::Vector3d> faces[] = {{std::abs(p.x() - b.min.x()), {-1, 0, 0}},
                                                      {std::abs(p.x() - b.max.x()), {1, 0, 0}},
                                                      {std::abs(p.y() - b.min.y()), {0, -1, 0}},
                                                      {std::abs(p.y() - b.max.y()), {0, 1, 0}}};
  const auto* best = &faces[0];
  for (const auto& f : faces)
    if (f.first < best->first) best = &f;
  if (best->first > kOnFaceMax) return std::nullopt;
  for (const auto& f : faces)
    if (&f != best && f.first < std::max(kOnFaceRatio * best->first, best->first + kOnFaceMargin)) return std::nullopt;
  return best->second;
}

std::optional<Eigen::Vector3d> face_normal(const std::vector<Eigen::Vector3f>& points,
                                           const std::vector<Eigen::Vector3d>& cameras, const Eigen::Vector3d& up) {
  if (points.size() < kFacePointsMin || cameras.empty()) return std::nullopt;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3f& p : points) mean += p.cast<double>();
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);  // eigenvalues ascending
  if (!(eig.eigenvalues()(0) < kFaceFlatness * eig.eigenvalues()(1))) return std::nullopt;
  Eigen::Vector3d normal = eig.eigenvectors().col(0);
  const Eigen::Vector3d horizontal = normal - normal.dot(up) * up;
  if (horizontal.norm() < kFaceHorizontalMin) return std::nullopt;
  // The side it was seen from: toward the mean camera position.
  Eigen::Vector3d cam = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& c : cameras) cam += c;
  cam /= static_cast<double>(cameras.size());
  Eigen::Vector3d front = horizontal.normalized();
  if (front.dot(cam - mean) < 0) front = -front;
  return front;
}

const OrdinalFrame& approach_frame(const Store& store, SceneContext& ctx, Index node) {
  if (auto it = ctx.approaches.find(node); it != ctx.approaches.end()) return it->second;
  const SceneData& s = ctx.data;
  // Up the chain until a node says where it faces (or was settled before).
  std::vector<Index> chain{node};
  std::optional<OrdinalFrame> found;
  for (int depth = 0; depth <= kApproachParentDepth; ++depth) {
    const Index x = chain.back();
    if (auto it = ctx.approaches.find(x); it != ctx.approaches.end() && x != node) {
      found = it->second;
      break;
    }
    if ((found = own_frame(store, ctx, x))) break;
    const auto p = best_parent(s, x);
    if (!p || std::find(chain.begin(), chain.end(), *p) != chain.end()) break;
    // Boxes are axis-aligned in the scene frame, so only a +z-up scene has vertical faces.
    const Eigen::Vector3d up = scene_up(s);
    if (up == Eigen::Vector3d::UnitZ())
      if (const auto n = face_of_box(s.nodes[*p].box, s.nodes[x].centroid)) {
        found = make_frame(up, *n, "face of its parent " + s.nodes[*p].label + " #" + std::to_string(s.nodes[*p].id));
        break;
      }
    chain.push_back(*p);
  }
  const Index settled = chain.back();
  const bool nobody = !found;  // no node of the chain says: the viewer's frame for all of them
  if (nobody) found = reference_frame(s);
  // The nodes below the one that settled it borrow its front.
  const OrdinalFrame own = *found;
  for (std::size_t k = chain.size(); k-- > 0;) {
    const Index x = chain[k];
    if (ctx.approaches.count(x)) continue;
    OrdinalFrame f = own;
    if (!nobody && x != settled && own.source.rfind("parent ", 0) != 0)
      f.source = "parent " + s.nodes[settled].label + " #" + std::to_string(s.nodes[settled].id) + " (" + own.source + ")";
    ctx.approaches.emplace(x, std::move(f));
  }
  return ctx.approaches.at(node);
}

}  // namespace fsg::ql
