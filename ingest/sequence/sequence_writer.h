// Writes an fsg-sequence folder (docs/sequence-format.md): used by the
// simulator and by `fsg synth project`. Output is deterministic: the same
// frames give byte-identical files.
#pragma once

#include "engine/frame.h"

#include <string>
#include <vector>

namespace fsg {

class SequenceWriter {
 public:
  // Creates `folder` (and rgb/, depth/, detections/). Uses info's name,
  // intrinsics, depth_scale and up; frame_count is counted by write_frame.
  SequenceWriter(std::string folder, SequenceInfo info);

  // Writes rgb/<id>.png (or .jpg, see set_colour_jpeg), depth/<id>.png (depth
  // * depth_scale, rounded, 0 = invalid) and detections/<id>.json. The frame
  // id must be a plain file name ([A-Za-z0-9_.-]) and unique. Throws
  // std::runtime_error.
  void write_frame(const Frame& frame);

  // Lists a frame already in the folder (files written earlier) in the
  // manifest, before the frames written next: how a sequence is extended
  // (`fsg synth view`). The id must not repeat.
  void keep_frame(const std::string& id, const std::string& rgb, double timestamp, const Eigen::Matrix4d& camera_to_world);

  // Colour as JPEG at this IJG quality (1-100) instead of PNG: for colour
  // that came from JPEG files (`fsg synth project` of a 7-Scenes sequence),
  // where PNG stores the JPEG's artefacts losslessly at several times the size.
  void set_colour_jpeg(int quality);

  // Optional companions, as paths relative to the folder (written by the caller).
  void set_ground_truth(const std::string& relative_path) { ground_truth_ = relative_path; }
  void set_interactability(const std::string& relative_path) { interactability_ = relative_path; }

  // Writes manifest.json. Call once, after the last frame.
  void finish();

  const std::string& folder() const { return folder_; }

 private:
  struct Written {
    std::string id;
    std::string rgb;  // relative path
    double timestamp;
    Eigen::Matrix4d pose;
  };
  std::string folder_;
  SequenceInfo info_;
  std::vector<Written> frames_;
  std::string ground_truth_, interactability_;
  int jpeg_quality_{0};  // 0: PNG
};

// Depth in metres -> raw 16-bit units (0 for invalid, non-finite or out of range).
Image<std::uint16_t> depth_to_raw(const DepthImage& depth, double depth_scale);

}  // namespace fsg
