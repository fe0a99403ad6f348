// A k-d tree over node centroids for k-nearest and radius look-ups.
// nanoflann lives only in centroid_index.cpp; this header is nanoflann-free.
#pragma once

#include "storage/store.h"

#include <memory>
#include <vector>

namespace fsg {

class CentroidIndex {
 public:
  CentroidIndex(std::vector<NodeId> ids, std::vector<Eigen::Vector3d> centroids);
  ~CentroidIndex();
  CentroidIndex(const CentroidIndex&) = delete;
  CentroidIndex& operator=(const CentroidIndex&) = delete;

  std::size_t size() const;
  // Exact results: distance <= radius (inclusive), sorted by (distance, id).
  std::vector<Neighbor> within(const Eigen::Vector3d& p, double radius) const;
  // The k nearest, sorted by (distance, id); ties at the k-th distance are
  // broken by id, so the answer never depends on the tree's layout.
  std::vector<Neighbor> nearest(const Eigen::Vector3d& p, std::size_t k) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fsg
