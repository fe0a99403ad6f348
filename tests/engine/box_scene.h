// A tiny ray-cast renderer of axis-aligned boxes for engine tests and
// benchmarks: depth, colour and per-node masks (a node's mask includes its
// descendants, as a segmenter's object mask covers the object's parts), plus
// the front end's detections and edge scores for the true parent pairs.
#pragma once

#include "engine/frame.h"

#include <string>
#include <vector>

namespace fsg::test {

struct SceneBox {
  std::string label;
  Role role{Role::Object};
  int parent{-1};  // index of the parent box, -1 for none
  Box3 box;
  Rgb color{128, 128, 128};
};

struct RenderOptions {
  double score{0.9};
  double edge_score{0.9};         // s_2D of every true (object, descendant fine part) pair
  int min_pixels{4};              // smaller visible masks are not detected
  bool give_roles{true};
};

// Camera looking along +y from `position` (world z up), OpenCV axes.
Eigen::Matrix4d camera_looking_along_y(const Eigen::Vector3d& position);

Frame render(const std::vector<SceneBox>& scene, const CameraIntrinsics& K, const Eigen::Matrix4d& camera_to_world,
             FrameIndex index, const RenderOptions& options = {});

// Keeps the part of a detection's mask between `from` and `to` (fractions of
// its box width, left to right): a partial view that the depth does not
// explain (the mask is cut, not the surface). The box shrinks to match.
void crop_columns(Detection& d, double from, double to);

// The object ancestor of box i (i itself for a root).
int root_of(const std::vector<SceneBox>& scene, int i);

Box3 box_from(double x0, double y0, double z0, double x1, double y1, double z1);
// A cabinet (front at y = 0) with two drawers and two handles, and a bottle with a cap.
std::vector<SceneBox> small_kitchen();
// A pinhole camera with a 72 degree horizontal field of view, centred.
CameraIntrinsics box_camera(int width, int height);

}  // namespace fsg::test
