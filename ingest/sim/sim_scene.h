// A procedural scene: axis-aligned primitives (boxes, cylinders) grouped into
// instances that carry the ground-truth hierarchy (O <- C <- U, O <- U, remote).
#pragma once

#include "engine/frame.h"
#include "engine/graph.h"

#include <string>
#include <vector>

namespace fsg::sim {

struct Primitive {
  enum class Shape { Box, Cylinder };
  Shape shape{Shape::Box};
  Eigen::Vector3d center{Eigen::Vector3d::Zero()};
  // Box: half extents. Cylinder: radius in the two cross axes, half length along `axis`.
  Eigen::Vector3d half{Eigen::Vector3d::Zero()};
  int axis{2};           // cylinder axis (0 x, 1 y, 2 z)
  Rgb colour{128, 128, 128};
  int instance{-1};      // index into SimScene::instances, -1: background (walls, floor, counter top)
  Box3 bounds() const { return Box3::from_min_max(center - half, center + half); }
};

struct SimInstance {
  std::string external_id;          // "cabinet-2/drawer-1/handle"
  std::string label;                // canonical label ("handle")
  std::string truth_label;          // the ground-truth label when not derived from `label` (real layouts)
  Role role{Role::Object};
  int parent{-1};                   // instance index, -1: none
  EdgeKind kind{EdgeKind::Part};    // of the edge to the parent
  std::string relation;             // of the edge to the parent
  std::vector<int> primitives;
};

struct SimScene {
  std::string kind;  // kitchen, bedroom, tabletop
  std::uint64_t seed{0};
  std::vector<Primitive> primitives;
  std::vector<SimInstance> instances;
  // Camera keyframes (position, look-at target) the trajectory interpolates.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> keyframes;

  // Part-edge children of each instance (remote edges are not parts).
  std::vector<std::vector<int>> part_children() const;
  // The instance and all its part descendants.
  std::vector<int> part_subtree(int instance) const;
  // Union of the primitives' boxes of the part subtree.
  Box3 subtree_box(int instance) const;
};

// Builds scenes; helpers place primitives and keep instance bookkeeping.
class SceneBuilder {
 public:
  explicit SceneBuilder(SimScene& s) : s_(s) {}
  int instance(const std::string& external_id, const std::string& label, Role role, int parent = -1,
               const std::string& relation = "", EdgeKind kind = EdgeKind::Part);
  void box(int instance, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Rgb colour);
  void cylinder(int instance, const Eigen::Vector3d& center, double radius, double half_length, int axis, Rgb colour);
  // An empty room [0, size] with floor, ceiling and walls (background).
  void room(const Eigen::Vector3d& size, Rgb wall, Rgb floor);

 private:
  SimScene& s_;
};

// The ground-truth graph of a scene: one node per instance (ids 1..n in
// instance order), box = subtree box, points sampled on the subtree's surfaces
// every `spacing` metres (at most `max_points` per node), edges child -> parent.
SceneGraph ground_truth(const SimScene& scene, const std::string& name, double spacing = 0.02,
                        std::size_t max_points = 1500);

}  // namespace fsg::sim
