// Resampling a Kinect v1 colour image into the depth camera's image, so that
// colour pixel (x, y) shows what depth pixel (x, y) measured.
//
// 7-Scenes gives only the depth camera's intrinsics; its JPGs come from the
// separate colour camera. The colour model below was fitted on the RedKitchen
// frames (/work/shared/data/README.md): f = 526.1, centre (320.8, 238.7), and
// the colour camera offset from the depth camera by kColourBaseline along x.
#pragma once

#include "engine/frame.h"

namespace fsg {

struct KinectColourModel {
  double f{526.1};
  double cx{320.8};
  double cy{238.7};
  Eigen::Vector3d offset{0.024, 0.0, 0.0};  // depth-camera coordinates of the colour centre (m)
};

// Each depth pixel with a reading is back-projected, moved into the colour
// camera and projected; pixels without depth use the frame's median depth.
RgbImage register_kinect_colour(const RgbImage& colour, const DepthImage& depth, const CameraIntrinsics& depth_k,
                                const KinectColourModel& model = {});

}  // namespace fsg
