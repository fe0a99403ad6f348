// A tiny hand-made fsg-sequence (8x6 pixels, 3 frames) for reader tests.
#pragma once

#include "engine/frame.h"

#include <nlohmann/json.hpp>

#include <string>

namespace fsg::test {

constexpr int kW = 8;
constexpr int kH = 6;

SequenceInfo tiny_info();
// Frame i: a depth ramp, a colour gradient, a "drawer" and a "knob" detection.
Frame tiny_frame(int i);
// Writes the 3-frame sequence into `folder` with SequenceWriter.
void write_tiny_sequence(const std::string& folder);

nlohmann::json read_json(const std::string& path);
void write_json(const std::string& path, const nlohmann::json& j);

}  // namespace fsg::test
