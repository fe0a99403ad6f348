#include "storage/centroid_index.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsg {
// A named namespace, not an anonymous one: Impl (a member of a class with
// external linkage) holds these, and gcc warns (-Wsubobject-linkage) when the
// unity build makes this file a non-main file of its unit.
namespace centroid_index_detail {

struct CentroidCloud {
  std::vector<Eigen::Vector3d> points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][static_cast<Eigen::Index>(dim)]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, CentroidCloud>,
                                                 CentroidCloud, 3, std::size_t>;

}  // namespace centroid_index_detail

namespace {
using centroid_index_detail::CentroidCloud;
using centroid_index_detail::Tree;

bool by_distance_then_id(const Neighbor& a, const Neighbor& b) {
  return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
}

}  // namespace

struct CentroidIndex::Impl {
  std::vector<NodeId> ids;
  CentroidCloud cloud;
  Tree tree;
  Impl(std::vector<NodeId> i, std::vector<Eigen::Vector3d> c)
      : ids(std::move(i)), cloud{std::move(c)}, tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    if (!cloud.points.empty()) tree.buildIndex();
  }
  double exact_distance(std::size_t i, const Eigen::Vector3d& p) const { return (cloud.points[i] - p).norm(); }
};

CentroidIndex::CentroidIndex(std::vector<NodeId> ids, std::vector<Eigen::Vector3d> centroids)
    : impl_(std::make_unique<Impl>(std::move(ids), std::move(centroids))) {}
CentroidIndex::~CentroidIndex() = default;

std::size_t CentroidIndex::size() const { return impl_->ids.size(); }

std::vector<Neighbor> CentroidIndex::within(const Eigen::Vector3d& p, double radius) const {
  std::vector<Neighbor> out;
  if (impl_->ids.empty() || !(radius >= 0.0) || !p.allFinite()) return out;
  // nanoflann 1.4.3 takes the *squared* radius and keeps d^2 < r^2 strictly;
  // widen a little, then filter exactly on our own distance (inclusive).
  const double r2 = radius * radius;
  const double widened = r2 * (1.0 + 1e-9) + std::numeric_limits<double>::min();
  std::vector<std::pair<std::size_t, double>> hits;
  impl_->tree.radiusSearch(p.data(), widened, hits, nanoflann::SearchParams(32, 0.0f, false));
  for (const auto& [index, d2] : hits) {
    (void)d2;
    const double d = impl_->exact_distance(index, p);
    if (d <= radius) out.push_back({impl_->ids[index], d});
  }
  std::sort(out.begin(), out.end(), by_distance_then_id);
  return out;
}

std::vector<Neighbor> CentroidIndex::nearest(const Eigen::Vector3d& p, std::size_t k) const {
  std::vector<Neighbor> out;
  if (k == 0 || impl_->ids.empty() || !p.allFinite()) return out;
  const std::size_t want = std::min(k, impl_->ids.size());
  std::vector<std::size_t> idx(want);
  std::vector<double> d2(want);
  const std::size_t found = impl_->tree.knnSearch(p.data(), want, idx.data(), d2.data());
  if (found == 0) return out;
  // Every point at most as far as the k-th one, so ties are decided by id.
  double kth = 0.0;
  for (std::size_t i = 0; i < found; ++i) kth = std::max(kth, impl_->exact_distance(idx[i], p));
  out = within(p, kth);
  if (out.size() > want) out.resize(want);
  return out;
}

}  // namespace fsg
