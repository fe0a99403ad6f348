// Spatial look-ups: R*Tree prefilter + exact box test; k-d tree on centroids.
#include "storage/internal/store_impl.h"

#include <cmath>
#include <limits>

namespace fsg {

const CentroidIndex& Store::Impl::centroid_index(SceneId scene) {
  const std::int64_t data_version = db.query_int64("PRAGMA data_version");
  CachedIndex& cached = centroid_indexes[scene];
  if (cached.index && cached.data_version == data_version && cached.local_writes == local_writes)
    return *cached.index;
  std::vector<NodeId> ids;
  std::vector<Eigen::Vector3d> centroids;
  sql::Statement st = db.cached("SELECT id, cx, cy, cz FROM nodes WHERE scene_id = ? ORDER BY id");
  st.bind(1, scene);
  while (st.step()) {
    ids.push_back(st.column_int64(0));
    centroids.emplace_back(st.column_double(1), st.column_double(2), st.column_double(3));
  }
  cached.index = std::make_unique<CentroidIndex>(std::move(ids), std::move(centroids));
  cached.data_version = data_version;
  cached.local_writes = local_writes;
  return *cached.index;
}

std::vector<NodeId> SqliteBackend::nodes_overlapping(SceneId scene, const Box3& box) const {
  if (box.is_empty() || !box.min.allFinite() || !box.max.allFinite()) return {};
  return guarded(*impl_, [&] {
    // The R*Tree holds float32 boxes rounded outwards, so its answer is a
    // superset; widen the query by one float ulp too and re-test on doubles.
    auto down = [](double v) { return std::nextafter(static_cast<float>(v), -std::numeric_limits<float>::infinity()); };
    auto up = [](double v) { return std::nextafter(static_cast<float>(v), std::numeric_limits<float>::infinity()); };
    sql::Statement st = impl_->db.cached(
        "SELECT n.id, n.min_x, n.min_y, n.min_z, n.max_x, n.max_y, n.max_z FROM node_boxes r "
        "JOIN nodes n ON n.id = r.id "
        "WHERE r.max_x >= ? AND r.min_x <= ? AND r.max_y >= ? AND r.min_y <= ? AND r.max_z >= ? AND r.min_z <= ? "
        "AND r.scene_id = ? ORDER BY n.id");
    for (int k = 0; k < 3; ++k) {
      st.bind(1 + 2 * k, static_cast<double>(down(box.min[k])));
      st.bind(2 + 2 * k, static_cast<double>(up(box.max[k])));
    }
    st.bind(7, scene);
    std::vector<NodeId> out;
    while (st.step()) {
      const Box3 b{{st.column_double(1), st.column_double(2), st.column_double(3)},
                   {st.column_double(4), st.column_double(5), st.column_double(6)}};
      if (boxes_overlap(b, box)) out.push_back(st.column_int64(0));
    }
    return out;
  });
}

std::vector<Neighbor> SqliteBackend::nodes_within(SceneId scene, const Eigen::Vector3d& p, double radius) const {
  return guarded(*impl_, [&] { return impl_->centroid_index(scene).within(p, radius); });
}

std::vector<Neighbor> SqliteBackend::nearest_nodes(SceneId scene, const Eigen::Vector3d& p, std::size_t k) const {
  return guarded(*impl_, [&] { return impl_->centroid_index(scene).nearest(p, k); });
}

}  // namespace fsg
