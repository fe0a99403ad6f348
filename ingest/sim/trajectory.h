// Smooth camera trajectories: Catmull-Rom through (position, look-at) keyframes.
#pragma once

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace fsg::sim {

// Camera-to-world pose (OpenCV axes) at `position` looking at `target`, world z up.
Eigen::Matrix4d look_at(const Eigen::Vector3d& position, const Eigen::Vector3d& target);

// `frames` poses evenly spaced in the keyframe parameter (first and last
// keyframes included). Needs at least 2 keyframes.
std::vector<Eigen::Matrix4d> trajectory(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& keyframes,
                                        int frames);

}  // namespace fsg::sim
