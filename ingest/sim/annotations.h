// 3D box annotations of a real scene ("fsg-annotations", version 1; how to
// write one: docs/simulator.md): labelled, role-tagged oriented boxes with
// parent links, from which `fsg synth project` makes per-frame detections.
#pragma once

#include "engine/graph.h"

#include <string>
#include <vector>

namespace fsg::sim {

struct AnnotatedBox {
  std::string id;
  std::string label;
  Role role{Role::Object};
  std::string parent;   // id of the parent box, "" for none
  std::string relation;
  EdgeKind kind{EdgeKind::Part};
  OrientedBox box;      // world frame of the sequence
  // Is the world point inside the box grown by `margin` metres?
  bool contains(const Eigen::Vector3d& p, double margin) const;
  Box3 aabb() const;
};

struct Annotations {
  std::string scene;  // a name for the ground-truth scene
  std::vector<AnnotatedBox> boxes;
  int index_of(const std::string& id) const;  // -1 when absent
};

// Throws std::runtime_error naming the file and the JSON field.
Annotations read_annotations(const std::string& path);

// The ground-truth graph of the annotations (nodes 1..n in file order; box =
// the oriented box's axis-aligned bounds; points on its surface).
SceneGraph annotations_ground_truth(const Annotations& a, const Eigen::Vector3d& up);

}  // namespace fsg::sim
