// The detector simulator: the open-vocabulary front end's per-frame output
// (detections with masks, VLM 2D edge scores) made from an instance buffer,
// with the seeded noise model of DetectorSettings (docs/simulator.md).
#pragma once

#include "engine/frame.h"
#include "ingest/sim/detector_settings.h"
#include "ingest/sim/sim_scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace fsg::sim {

// What the simulator knows about one ground-truth instance.
struct InstanceInfo {
  std::string label;  // canonical
  Role role{Role::Object};
  int parent{-1};
  EdgeKind kind{EdgeKind::Part};
};

struct DetectorInput {
  const Image<std::int32_t>* instance{nullptr};  // leaf instance per pixel (-1: background)
  const DepthImage* depth{nullptr};              // for distance and occlusion (0 = unknown)
  const std::vector<InstanceInfo>* instances{nullptr};
  Eigen::Matrix4d camera_to_world{Eigen::Matrix4d::Identity()};  // for viewpoint-dependent flips
  // For viewing directions and angles of the realistic modes (null: the
  // camera's yaw stands in for the direction, and there is no angle term).
  const CameraIntrinsics* intrinsics{nullptr};
  // Persistent failure modes draw from (sequence seed, instance, block of
  // frames or of viewing direction) instead of the frame's seed.
  std::uint64_t sequence_seed{0};
  int frame{0};
};

struct SimulatedDetections {
  std::vector<Detection> detections;
  std::vector<EdgeScore> edge_scores;
  std::vector<int> source;          // per detection: its instance, -1 for a false positive
  std::vector<int> merged_with;     // per detection: a second instance it swallowed, else -1
  std::vector<int> visible;         // instances that were detectable (>= min_pixels)
  std::vector<int> phantom_of;      // per detection: the instance a persistent false positive sits on, else -1
};

// The instances of a procedural scene, as the simulator needs them.
std::vector<InstanceInfo> instance_infos(const SimScene& scene);

// Deterministic in (input, settings, seed).
SimulatedDetections simulate_detections(const DetectorInput& in, const DetectorSettings& s, std::uint64_t seed);

}  // namespace fsg::sim
