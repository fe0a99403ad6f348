// The seed paper's reference front end (HHOpenFunGraph, `save_frame2d_result`):
// one run folder holds frames/<frame_key>.json (a Frame2DResult, schema
// version 1, 2 or 3) and frames/<frame_key>.npz (boxes, scores, masks and their
// _raw / _inference variants). This reads one frame into the engine's
// detections; docs/interchange.md ("HHOpenFunGraph front-end runs") maps every
// field and says what is ignored.
#pragma once

#include "ingest/sequence/detections_json.h"

#include <string>

namespace fsg {

// What a frame's JSON says about itself, read when a run is opened.
struct HhofgFrameHeader {
  std::string frame_key;
  std::int64_t frame_idx{0};
  int schema_version{1};
  int image_width{0};
  int image_height{0};
};

// Reads the header fields of a frame JSON; throws SequenceError naming the file and field.
HhofgFrameHeader read_hhofg_frame_header(const std::string& json_text, const std::string& json_path);

// Reads one frame (its JSON text and the path of its NPZ) into detections
// with masks over their box windows and 2D edge scores. `image_width` and
// `image_height` are the RGB-D frame's: the result must have that raw size.
// Throws SequenceError "FILE: frame KEY: FIELD: problem".
FrameDetections read_hhofg_frame(const std::string& json_text, const std::string& json_path,
                                 const std::string& npz_path, int image_width, int image_height);

// Is `folder` a front-end run (it has a frames/ folder with at least one .npz)?
bool is_hhofg_run(const std::string& folder);

}  // namespace fsg
