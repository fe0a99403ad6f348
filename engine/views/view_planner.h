// Where to look next (docs/method.md, "Looking next"): given the nodes an
// answer is unsure about, a camera pose in the scene frame (+z up) from which
// they would be seen well: in the field of view, not occluded by stored
// geometry, facing their front, from a direction the stored observations have
// not covered, close enough that the detector resolves them. Pure: boxes and
// directions in, poses out.
#pragma once

#include "engine/graph.h"

#include <optional>
#include <string>
#include <vector>

namespace fsg {

struct ViewPlannerSettings {
  // The camera that will take the view. Default: 640 x 480 with fx = fy = 525 px
  // (Kinect-class RGB-D, the bundled 7-Scenes data); `fsg look --camera` sets it
  // (planning/look_camera.h checks it; fsg synth renders 320 x 240 at 262.5).
  double image_width{640}, image_height{480}, focal_px{525};
  // Depth sensor range: structured light returns nothing nearer than ~0.4 m.
  double min_distance{0.4}, max_distance{3.0};
  // The targets' largest side must span this many pixels (judgement: the
  // simulator's detector misses masks under 12 px area; 20 px across leaves margin).
  double min_target_pixels{20};
  // The targets must fill at most this share of the smaller field of view.
  double max_fov_share{0.8};
  // The camera stays this far from every stored box (a robot's head or arm).
  double clearance{0.15};
  // Camera heights allowed, above the lowest stored geometry (a mobile base's mast / arm).
  double min_height{0.3}, max_height{2.0};
  // Sampling of candidate directions around the targets.
  int azimuth_steps{36};
  // Camera above (+) or below the targets; 60 degrees is an arm's camera
  // looking down at a table's objects over their neighbours.
  std::vector<double> elevations_deg{-20, 0, 20, 40, 60};
  int distance_steps{5};
  // A view must see at least this share of the targets' sample points unoccluded.
  double min_visible_fraction{0.75};
  // A stored box with at least this share of its volume inside a target is a
  // fragment or duplicate of it: it neither blocks the camera nor occludes.
  double fragment_share{0.5};
  // Score weights (docs/method.md): facing the front, new direction, unoccluded share.
  double weight_front{0.45}, weight_novelty{0.35}, weight_visible{0.2};
};

struct ViewTarget {
  NodeId id{kNoNode};
  Box3 box;
  // The horizontal direction the target's front faces (zero: unknown, then
  // no side is preferred).
  Eigen::Vector3d front{Eigen::Vector3d::Zero()};
  // The target's own size (m) for the resolution bound, where something
  // better than its fused box knows it (look: its detections' 2D boxes
  // back-projected at their range, the lower quartile over its
  // observations); the bound takes the smaller of this and the box's largest
  // side. 0: the box's.
  double size{0};
};

struct ViewObstacle {
  NodeId id{kNoNode};
  Box3 box;
};

struct ViewPlannerInput {
  std::vector<ViewTarget> targets;
  // What must stay in the image with the targets, nearest first: the chain's
  // carrier (the drawer around a knob), then its object (the cabinet). A
  // part's edge to its carrier is scored where both are detected in one
  // frame, so a view that crops the carrier adds nothing to the edge in doubt.
  // Kept as many as a distance allows that also resolves the targets
  // (docs/planning.md, "Where to look").
  std::vector<std::vector<ViewObstacle>> context;
  // Stored geometry the camera may not enter and that may hide the targets.
  // The targets themselves and boxes containing a target's centre (its
  // carrier, its object) block the camera but do not occlude.
  std::vector<ViewObstacle> obstacles;
  // Directions (unit, camera -> target) the targets were already seen from.
  std::vector<Eigen::Vector3d> seen_from;
  // Where a camera may stand, horizontally: the extent of what the map knows
  // (look: its stored boxes and the cameras that made them). Walls are not
  // stored, so beyond it a pose may be behind one. Empty: no bound.
  Box3 mapped_extent;
};

struct ProposedView {
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};
  Eigen::Vector3d look_at{Eigen::Vector3d::Zero()};
  double distance{0};
  double score{0};
  double front_alignment{0};   // cos of the angle between the view and the targets' front (1: head on)
  double novelty{0};           // 1 - cos of the angle to the nearest direction already seen (0..2, clamped to 1)
  double visible_fraction{0};  // share of the targets' sample points not occluded
  std::vector<NodeId> in_view;  // the context nodes the view keeps in the image with the targets
};

// Why sampled poses were refused (each pose counted under its first failing test).
struct ViewRejections {
  std::size_t sampled{0}, height{0}, unmapped{0}, inside{0}, behind{0}, occluded{0};
};

struct ViewPlan {
  std::optional<ProposedView> best;
  std::vector<ProposedView> feasible;  // every feasible candidate, best first
  std::string reason;                  // why there is none, when best is empty
  ViewRejections rejected;
};

ViewPlan plan_views(const ViewPlannerInput& input, const ViewPlannerSettings& settings = {});

// The distances [near, far] at which the targets fit the field of view and
// are resolved; near > far when no distance does both.
std::pair<double, double> view_distance_range(const Box3& targets, const ViewPlannerSettings& settings);
// The same with `in_view` (the targets and their context) to fit the field
// of view around its centre and `targets` to be resolved.
std::pair<double, double> view_distance_range(const Box3& targets, const Box3& in_view, const ViewPlannerSettings& settings);
// The same with the size to resolve given: `resolved_size` (m) must span
// settings.min_target_pixels (plan_views passes the smallest target's size).
std::pair<double, double> view_distance_range(double resolved_size, const Box3& in_view, const ViewPlannerSettings& settings);

// The size the resolution bound uses for one target: the smaller of its
// `size` (when > 0) and its box's largest side.
double resolution_size(const ViewTarget& target);

// Whether the segment a -> b crosses the box (slab test, closed box).
bool segment_hits_box(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Box3& box);

// Whether `box` stands between the camera and a target's sample point. A box
// holding the point itself overlaps the target (a neighbouring drawer's box
// reaching over the knob's lower edge): boxes cannot tell which is in front,
// so it does not count.
bool box_hides_point(const Eigen::Vector3d& camera, const Eigen::Vector3d& point, const Box3& box);

}  // namespace fsg
