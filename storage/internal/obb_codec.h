// The stored form of a node's oriented box, the `obb` column of both
// backends: 10 doubles in host byte order, centre x y z, half extents x y z,
// rotation w x y z. One writer and one reader for every path that stores or
// reads it (single inserts, bulk rows, the server's COPY and parameters).
#pragma once

#include "engine/graph.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace fsg::obb_codec {

constexpr std::size_t kBytes = 10 * sizeof(double);

inline std::array<double, 10> encode(const OrientedBox& b) {
  return {b.center.x(),       b.center.y(),       b.center.z(),   b.half_extents.x(),
          b.half_extents.y(), b.half_extents.z(), b.rotation.w(), b.rotation.x(),
          b.rotation.y(),     b.rotation.z()};
}

// Throws std::runtime_error unless `bytes` is kBytes.
inline OrientedBox decode(const std::uint8_t* data, std::size_t bytes) {
  if (bytes != kBytes) throw std::runtime_error("oriented box blob has the wrong size");
  double v[10];
  std::memcpy(v, data, sizeof v);
  OrientedBox b;
  b.center = {v[0], v[1], v[2]};
  b.half_extents = {v[3], v[4], v[5]};
  b.rotation = Eigen::Quaterniond(v[6], v[7], v[8], v[9]);  // w x y z
  return b;
}

}  // namespace fsg::obb_codec
