// What a frame shows of a map node: its sampled points projected into the
// frame and tested against the frame's depth. Association compares a
// detection with this visible part (stage 2) and node existence asks whether
// the frame should have shown the node (docs/method.md).
#pragma once

#include "engine/config.h"
#include "engine/frame.h"

#include <optional>
#include <vector>

namespace fsg {

struct NodeView {
  int sampled{0};     // node points looked at (evenly sampled, at most projection_max_points)
  int in_image{0};    // ... in front of the camera and inside the image
  int unoccluded{0};  // ... of those, not hidden by a nearer valid depth (no depth cannot hide)
  int confirmed{0};   // ... of those, with a valid depth within the tolerance of the point
  // Π_t(P_v): low/high percentile box of the unoccluded points; empty below
  // projection_min_points.
  std::optional<Eigen::Vector4d> box;
  Eigen::Vector3d visible_median{Eigen::Vector3d::Zero()};  // world, of the unoccluded points
  // Pixels the confirmed part covers: the smaller of its surface estimate
  // (each fused point stands for voxel^2 of surface, fx fy voxel^2 / z^2
  // pixels at depth z, times the sampling step) and the area of the
  // percentile box of the confirmed points' pixels.
  double confirmed_area{0.0};
  double confirmed_depth{0.0};  // m: median camera depth of the confirmed points
  double visible_fraction() const { return sampled > 0 ? double(confirmed) / double(sampled) : 0.0; }
};

// Cheap culling: false when the box cannot project into the image (all its
// corners behind the camera, or all beyond one image side).
bool box_may_be_in_view(const Box3& box, const Frame& frame, const CameraIntrinsics& K);
// The same with the frame's world -> camera transform (camera_to_world's
// inverse) already computed: the mapper tests every node of a frame.
bool box_may_be_in_view(const Box3& box, const Eigen::Matrix4d& world_to_camera, const CameraIntrinsics& K);

// `voxel`: the node's fusion voxel; each fused point stands for about
// voxel^2 of surface, which gives confirmed_area.
NodeView view_node(const std::vector<Eigen::Vector3f>& points, const Frame& frame, const CameraIntrinsics& K,
                   const AssociationConfig& c, double voxel = 0.005);
NodeView view_node(const std::vector<Eigen::Vector3f>& points, const Frame& frame,
                   const Eigen::Matrix4d& world_to_camera, const CameraIntrinsics& K, const AssociationConfig& c,
                   double voxel);

}  // namespace fsg
