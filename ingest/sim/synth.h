// `fsg synth`: a procedural scene rendered into an fsg-sequence folder with
// simulated detections and the ground-truth graph (gt.json).
#pragma once

#include "ingest/sim/depth_noise.h"
#include "ingest/sim/detector_settings.h"

#include <cstdint>
#include <string>

namespace fsg::sim {

struct SynthOptions {
  std::string kind{"kitchen"};
  std::uint64_t seed{1};
  int frames{30};
  int width{320};
  int height{240};
  double focal_per_width{525.0 / 640.0};  // fx = fy = width * this (a Kinect-like 62 degree field of view)
  DetectorSettings detector;
  DepthNoiseSettings depth;
  int threads{1};  // rendering threads; the output does not depend on it
};

struct SynthReport {
  std::size_t frames{0};
  std::size_t instances{0};
  std::size_t detections{0};
  double render_seconds{0};
  double total_seconds{0};
};

// Writes OUT (created; existing files are overwritten). Throws on bad options.
SynthReport synthesize(const std::string& out, const SynthOptions& options);

}  // namespace fsg::sim
