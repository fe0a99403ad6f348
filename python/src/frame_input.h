// Python frame data -> engine/frame.h, validated with the sequence readers'
// rules and messages: images as numpy arrays, a 4 x 4 pose, detections as
// dicts in the keys of the fsg-detections file format (docs/sequence-format.md),
// which are parsed by the same parser as the files (parse_detections_json).
#pragma once

#include "engine/frame.h"

#include <pybind11/pybind11.h>

#include <string>

namespace fsg::py {

struct FrameGeometry {
  CameraIntrinsics intrinsics;
  double depth_scale{1000.0};  // raw uint16 depth units per metre
};

// H x W x 3 uint8 (RGB); None gives an empty image.
RgbImage rgb_from_array(const pybind11::object& rgb, const FrameGeometry& g, const std::string& where);
// H x W uint16 (raw units, depth_scale per metre, 0 = no reading) or float32 metres (0, negative or
// non-finite = no reading).
DepthImage depth_from_array(const pybind11::object& depth, const FrameGeometry& g, const std::string& where);
// 4 x 4 camera-to-world, OpenCV camera axes; must be rigid (the readers' tolerance).
Eigen::Matrix4d pose_from_array(const pybind11::object& pose, const std::string& where);
// Detections (list of dicts) and edge scores (list of {"parent", "child", "score"} or None).
// A detection's mask is a boolean H x W array or COCO RLE ({"size", "counts"}); a detection
// without "id" gets its list index as id.
void detections_from_python(const pybind11::object& detections, const pybind11::object& edge_scores,
                            const FrameGeometry& g, const std::string& frame_name, Frame& frame);

// Intrinsics from a dict {"width", "height", "fx", "fy", "cx", "cy"} (a manifest's
// "intrinsics") or an fsg.Intrinsics.
CameraIntrinsics intrinsics_from_python(const pybind11::object& o);

}  // namespace fsg::py
