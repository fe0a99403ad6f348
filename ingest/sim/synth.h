// `fsg synth`: a procedural scene rendered into an fsg-sequence folder with
// simulated detections and the ground-truth graph (gt.json).
#pragma once

#include "ingest/sim/depth_noise.h"
#include "ingest/sim/detector_settings.h"
#include "ingest/sim/sim_scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace fsg::sim {

struct SynthOptions {
  std::string kind{"kitchen"};
  std::string from_graph;  // a real layout (SceneFun3D scene or fsg-graph file) instead of `kind`
  std::uint64_t seed{1};
  int frames{30};
  int width{320};
  int height{240};
  double focal_per_width{525.0 / 640.0};  // fx = fy = width * this (a Kinect-like 62 degree field of view)
  DetectorSettings detector;
  std::string profile{"v1"};  // the front-end profile `detector` came from (recorded in sim.json)
  DepthNoiseSettings depth;
  int threads{1};  // rendering threads; the output does not depend on it
  std::string overlay_frame;  // frame id whose detection overlay is written ...
  std::string overlay_path;   // ... to this PNG
};

struct SynthReport {
  std::size_t frames{0};
  std::size_t instances{0};
  std::size_t detections{0};
  double render_seconds{0};
  double total_seconds{0};
};

// The scene's camera keyframes (position, look-at target) under the settings:
// with camera_distance in (0, 1) every position moves towards its target, so
// that large objects are seen piecewise (a cabinet run, a table, a bed).
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> camera_keyframes(const SimScene& scene, const DetectorSettings& s);

// Writes OUT (created; existing files are overwritten). Throws on bad options.
SynthReport synthesize(const std::string& out, const SynthOptions& options);

// A camera placed at `position` looking at `look_at` (world = scene frame, z up).
struct CameraView {
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};
  Eigen::Vector3d look_at{Eigen::Vector3d::Zero()};
};

// Renders `views` as new frames after the last of SEQ, a folder `synthesize`
// wrote: the same scene (sim.json's kind or layout, and seed), front-end
// settings, depth noise and camera; frame ids, timestamps and per-frame seeds
// continue the sequence's, so the extended folder is what synthesize would
// have written with those poses at its end. Rewrites SEQ/manifest.json.
// Closes the loop of `fsg look` (docs/planning.md). Throws std::runtime_error.
SynthReport render_views(const std::string& seq, const std::vector<CameraView>& views, int threads = 1);

// `frames` views on an arc of `degrees` around the vertical through look_at,
// centred on `view` (1 frame: the view itself): a short sweep.
std::vector<CameraView> sweep(const CameraView& view, int frames, double degrees);

}  // namespace fsg::sim
