// The gravity-aligned scene frame (docs/storage.md, "Scene frame"): ingest
// stores a sequence's geometry rotated about the world origin by the smallest
// rotation that takes the sequence's up axis to +z, and records that rotation
// in Scene::world_to_scene, so boxes, the R*Tree, spatial predicates and
// ordinals all work on gravity-aligned boxes. These helpers compute that
// rotation and move whole graphs between the two frames.
#pragma once

#include "engine/graph.h"

namespace fsg {

// The smallest rotation taking `up` (any non-zero vector) to +z: about the
// axis up x z by the angle between them. Unique except when up is -z, where
// every half turn about a horizontal axis is as small; this returns the half
// turn about +x then. Exactly the identity when up is a positive multiple of +z.
Eigen::Quaterniond gravity_alignment(const Eigen::Vector3d& up);

// The 4x4 rigid transform of a rotation about the origin.
Eigen::Matrix4d rotation_transform(const Eigen::Quaterniond& q);

// Box3 holding the box `b` rotated by q about the origin (the box of its 8
// rotated corners: it contains the rotated box, larger unless q keeps the axes).
Box3 rotated_box_bounds(const Box3& b, const Eigen::Quaterniond& q);

// Rotates all geometry of `g` by q about the origin: up, the reference view,
// node centroids, oriented boxes, points, observations (camera positions and
// viewing directions). A node's axis-aligned box becomes the bounds of its
// rotated oriented box when it has one (exact), else of its rotated box; a
// node without an oriented box gets one (the rotated box itself), so no
// extent is lost. scene.world_to_scene becomes q * world_to_scene.
void rotate_scene_graph(SceneGraph& g, const Eigen::Quaterniond& q);

// Brings `g` into its gravity-aligned frame (rotate_scene_graph by
// gravity_alignment(up); up becomes exactly +z). Nothing changes when up is
// already +z. Evaluation applies it to both graphs it compares.
void align_to_gravity(SceneGraph& g);

// The geometry of `g` (in its scene frame) expressed in the world frame of the
// sequence it came from: rotate_scene_graph by world_to_scene's inverse, so
// world_to_scene becomes the identity.
void scene_to_world(SceneGraph& g);

}  // namespace fsg
