// Writes a rendered box scene (tests/engine/box_scene.h) as an fsg-sequence
// folder, for ingest tests that go through the readers and the CLI.
#pragma once

#include "tests/engine/box_scene.h"

#include <functional>
#include <string>
#include <vector>

namespace fsg::test {

// Frames sweep the camera along x in front of the scene.
std::vector<Frame> box_frames(const std::vector<SceneBox>& scene, const CameraIntrinsics& K, int frames);
// `edit` may change each frame's detections before it is written.
void write_box_sequence(const std::string& folder, const std::string& name, const std::vector<SceneBox>& scene,
                        const CameraIntrinsics& K, int frames, const std::function<void(Frame&)>& edit = {});

}  // namespace fsg::test
