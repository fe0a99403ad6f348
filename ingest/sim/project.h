// `fsg synth project`: detections for a real posed RGB-D sequence from 3D box
// annotations. Each depth pixel is back-projected; the smallest annotated box
// that contains the 3D point owns the pixel (the real depth is the depth test:
// only the visible part of a box gets pixels). The detector simulator then
// turns that instance buffer into detections, with the same noise model.
#pragma once

#include "engine/frame.h"
#include "ingest/sim/annotations.h"
#include "ingest/sim/detector_settings.h"

#include <cstdint>
#include <functional>
#include <string>

namespace fsg::sim {

// The owning box per pixel (-1: none). `margin` grows every box (metres) so
// that depth noise on a surface does not fall out of a thin box.
Image<std::int32_t> project_instances(const Annotations& a, const DepthImage& depth, const CameraIntrinsics& k,
                                      const Eigen::Matrix4d& camera_to_world, double margin);

struct ProjectOptions {
  DetectorSettings detector;
  std::uint64_t seed{1};
  int every{1};                // use every k-th frame
  double margin{0.008};
  std::string overlay_frame;   // frame id whose overlay is written ...
  std::string overlay_path;    // ... to this PNG
  // Called after each frame written: frames done, frames to do, detections so far.
  std::function<void(std::size_t, std::size_t, std::size_t)> progress;
};

struct ProjectReport {
  std::size_t frames{0};
  std::size_t boxes{0};
  std::size_t detections{0};
  int colour_jpeg_quality{0};  // the colour was written as JPEG at this quality (0: PNG)
};

// Reads `sequence` (any layout SequenceReader opens), writes an fsg-sequence
// (colour in the depth image's frame, as JPEG at the source's quality when the
// source colour is JPEG (7-Scenes *.color.jpg), else PNG; poses and up as the
// input has them)
// with detections, and gt.json (the annotations in the gravity-aligned scene
// frame ingest stores the sequence in, with that rotation recorded) to `out`.
ProjectReport project_annotations(const std::string& sequence, const std::string& annotations_path,
                                  const std::string& out, const ProjectOptions& o);

// Colour image with each detection's mask tinted and its box outlined.
RgbImage detection_overlay(const Frame& frame);

}  // namespace fsg::sim
