// The per-frame detections file of an fsg-sequence ("fsg-detections", version 1;
// docs/sequence-format.md): detections with masks, and the VLM's 2D edge scores.
#pragma once

#include "engine/frame.h"

#include <string>
#include <vector>

namespace fsg {

constexpr const char* kDetectionsFormatName = "fsg-detections";
constexpr int kDetectionsFormatVersion = 1;

struct FrameDetections {
  std::vector<Detection> detections;
  std::vector<EdgeScore> edge_scores;
};

// Where a detections document comes from, for validation and error messages.
struct DetectionsContext {
  std::string file;             // shown in messages
  std::string frame;            // frame id, shown in messages
  int image_width{0};           // boxes and masks must fit this image
  int image_height{0};
  std::string sequence_folder;  // PNG masks are resolved (safely) against it
};

// Parses and validates; throws SequenceError naming file, frame and field.
FrameDetections parse_detections_json(const std::string& text, const DetectionsContext& where);
FrameDetections read_detections_file(const DetectionsContext& where);

// Serialises with masks as uncompressed COCO RLE over the full image.
std::string write_detections_json(const std::string& frame_id, const FrameDetections& d, int image_width,
                                  int image_height);

// The integer pixel window a box covers: [floor x0, ceil x1) x [floor y0, ceil y1).
struct PixelWindow {
  int x0{0}, y0{0}, width{0}, height{0};
};
PixelWindow box_window(const Eigen::Vector4d& box);

}  // namespace fsg
