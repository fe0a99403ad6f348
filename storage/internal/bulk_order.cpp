#include "storage/internal/bulk_order.h"

#include "storage/store.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

namespace fsg::bulk {
namespace {

using K = StoreError::Kind;

// Spreads the low 21 bits of v to every third bit.
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

std::vector<std::size_t> spatial_order(const std::vector<Node>& nodes) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Node& n : nodes) {
    lo = lo.cwiseMin(n.box.center());
    hi = hi.cwiseMax(n.box.center());
  }
  const Eigen::Vector3d extent = (hi - lo).cwiseMax(Eigen::Vector3d::Constant(1e-12));
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Eigen::Vector3d u = (nodes[i].box.center() - lo).cwiseQuotient(extent) * 2097151.0;
    keyed[i] = {spread3(static_cast<std::uint64_t>(u.x())) | spread3(static_cast<std::uint64_t>(u.y())) << 1 |
                    spread3(static_cast<std::uint64_t>(u.z())) << 2,
                i};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> order(nodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = keyed[i].second;
  return order;
}

void refuse_duplicate_external_ids(const std::vector<Node>& nodes) {
  std::vector<std::pair<SceneId, const std::string*>> ids;
  for (const Node& n : nodes)
    if (!n.external_id.empty()) ids.emplace_back(n.scene_id, &n.external_id);
  std::sort(ids.begin(), ids.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : *a.second < *b.second;
  });
  for (std::size_t i = 1; i < ids.size(); ++i)
    if (ids[i].first == ids[i - 1].first && *ids[i].second == *ids[i - 1].second)
      throw StoreError(K::Invalid, "two nodes of scene " + std::to_string(ids[i].first) + " have external id '" +
                                       *ids[i].second + "'");
}

}  // namespace fsg::bulk
