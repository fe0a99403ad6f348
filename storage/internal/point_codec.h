// Binary encoding of a node's points: one blob per node instead of a row per
// point. Layout (little-endian): "FSGP" magic, u8 version (1), u8 flags
// (bit 0: colours present), u16 reserved, u32 count, then count x 3 float32
// positions, then (if coloured) count x 3 uint8 RGB. 15 bytes per coloured point.
#pragma once

#include "engine/graph.h"

#include <cstdint>
#include <vector>

namespace fsg::point_codec {

std::vector<std::uint8_t> encode(const PointCloud& cloud);
// The same bytes into `out` (cleared first), reusing its capacity: bulk
// inserts encode every node's points into one buffer, allocating once.
void encode_into(const PointCloud& cloud, std::vector<std::uint8_t>& out);
// The same bytes appended to `out`: a multi-row insert's blobs side by side.
void append_to(const PointCloud& cloud, std::vector<std::uint8_t>& out);
// Throws std::runtime_error when the blob is malformed (hostile databases).
PointCloud decode(const std::vector<std::uint8_t>& blob);

}  // namespace fsg::point_codec
