// A noisy box-scene suite for bench_quality: kitchens with side-by-side
// cabinets (drawers, doors, handles near shared edges) and a table top with
// bottles, caps and a pot with a lid, knob and side handle, rendered with
// tests/engine/box_scene.h and then corrupted the way real front ends are:
// depth noise and holes, pose jitter, detection drop-out, label swaps, masks
// that miss thin parts or fill in what is in front, shuffled detection order,
// and VLM scores for every 2D-contained pair (true pairs high, false ones low).
#pragma once

#include "tests/engine/box_scene.h"

#include <cstdint>
#include <vector>

namespace fsg::quality {

struct NoiseModel {
  double depth_sigma{0.003};       // m, plus 0.002 z^2
  double hole_rate{0.02};
  double pose_sigma_t{0.005};      // m
  double pose_sigma_r{0.3};        // degrees
  double drop_object{0.10};
  double drop_fine{0.25};
  double label_swap{0.05};         // handle <-> knob, drawer <-> door
  double miss_thin_part{0.35};     // an object mask loses a unit's pixels
  double fill_object_mask{0.5};    // an object mask is filled row by row (covers what is in front)
  double carrier_grow{0.5};        // a carrier mask grows by 3 px
  bool clean{false};
};

struct SuiteScene {
  std::string name;
  std::vector<test::SceneBox> boxes;
  std::vector<bool> tabletop;      // per box: part of a table-top object
  std::vector<Frame> frames;
};

CameraIntrinsics suite_camera();
// Scene `index` of the suite (the layout varies with the index), frames rendered and corrupted with `seed`.
SuiteScene make_scene(int index, std::uint32_t seed, int frames, const NoiseModel& noise);

}  // namespace fsg::quality
