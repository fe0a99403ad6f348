#include "ingest/sim/depth_noise.h"

#include "ingest/sim/rng.h"

#include <cmath>

namespace fsg::sim {

DepthImage apply_depth_noise(const DepthImage& exact, const Image<float>& incidence, const DepthNoiseSettings& s,
                             std::uint64_t seed) {
  if (!s.enabled) return exact;
  DepthImage out(exact.width, exact.height, 0.0f);
  for (int y = 0; y < exact.height; ++y) {
    for (int x = 0; x < exact.width; ++x) {
      const float z = exact.at(x, y);
      if (z <= 0 || z < s.min_range || z > s.max_range) continue;
      Rng rng(mix64(seed, static_cast<std::uint64_t>(y) * 65537u + static_cast<std::uint64_t>(x)));
      bool edge = false;
      for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= exact.width || ny >= exact.height) continue;
        const float n = exact.at(nx, ny);
        if (n <= 0 || std::abs(n - z) > s.edge_jump) edge = true;
      }
      const double drop = edge ? s.edge_drop : incidence.at(x, y) < s.grazing_cos ? s.grazing_drop : s.random_drop;
      if (rng.chance(drop)) continue;
      const double sigma = s.sigma_a + s.sigma_b * (z - 0.4) * (z - 0.4);
      out.at(x, y) = static_cast<float>(z + rng.normal(0.0, sigma));
    }
  }
  return out;
}

}  // namespace fsg::sim
