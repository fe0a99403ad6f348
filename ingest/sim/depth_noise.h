// A Kinect-like depth sensor model applied to the renderer's exact depth.
#pragma once

#include "engine/frame.h"

#include <cstdint>

namespace fsg::sim {

struct DepthNoiseSettings {
  bool enabled{true};
  // Axial noise sigma(z) = a + b (z - 0.4)^2 metres (Nguyen et al. 2012, Kinect v1).
  double sigma_a{0.0012};
  double sigma_b{0.0019};
  double min_range{0.4};           // closer: no reading
  double max_range{4.5};           // farther: no reading
  double grazing_cos{0.17};        // |cos incidence| below this (about 80 degrees) ...
  double grazing_drop{0.8};        // ... drops the reading with this probability
  double edge_jump{0.04};          // a neighbour this much nearer or farther marks a depth edge ...
  double edge_drop{0.5};           // ... where readings drop with this probability
  double random_drop{0.005};       // everywhere else
};

// Deterministic in (seed, pixel). Returns metres, 0 = no reading.
DepthImage apply_depth_noise(const DepthImage& exact, const Image<float>& incidence, const DepthNoiseSettings& s,
                             std::uint64_t seed);

}  // namespace fsg::sim
