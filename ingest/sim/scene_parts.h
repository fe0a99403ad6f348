// Building blocks shared by the scene kinds: furniture built in a local frame
// facing one of the four wall directions, and small objects with their parts.
#pragma once

#include "ingest/sim/rng.h"
#include "ingest/sim/sim_scene.h"

#include <string>

namespace fsg::sim {

// A small random change of a colour (instances of one kind look alike but not identical).
Rgb jitter(Rgb c, Rng& rng, int amount);

// Local furniture coordinates: u along the front (left to right as seen from
// the front), v outwards from the front plane (negative: inside), z up.
class Facing {
 public:
  enum class Dir { MinusY, PlusX, MinusX };
  Facing(SceneBuilder& b, Eigen::Vector3d front_origin, Dir dir) : b_(b), o_(std::move(front_origin)), dir_(dir) {}
  void box(int inst, double u0, double u1, double v0, double v1, double z0, double z1, Rgb c) const;
  // A cylinder along the outward axis (a knob), from v0 to v1.
  void knob(int inst, double u, double z, double v0, double v1, double radius, Rgb c) const;
  Eigen::Vector3d point(double u, double v, double z) const;

 private:
  SceneBuilder& b_;
  Eigen::Vector3d o_;
  Dir dir_;
};

enum class PullStyle { Bar, Knob };

// A unit that opens a carrier: a bar (centred at u, z) or a knob, standing
// on the carrier's front surface at v.
void add_pull(SceneBuilder& b, const Facing& f, int carrier, const std::string& id, PullStyle style, double u, double z,
              double v, const std::string& relation, Rng& rng, bool vertical = false);

// A chest of drawers: `columns` columns of `rows` drawers; returns the object instance.
int add_drawer_chest(SceneBuilder& b, const Facing& f, const std::string& id, const std::string& label, double u0,
                     double width, double depth, double z0, double height, int columns, int rows, PullStyle style,
                     Rgb body, Rgb front, Rng& rng);

// Counter / table objects standing on z = `base` at (x, y).
int add_bottle(SceneBuilder& b, const std::string& id, double x, double y, double base, Rgb glass, Rng& rng);
int add_jar(SceneBuilder& b, const std::string& id, double x, double y, double base, Rgb glass, Rng& rng);
int add_cup(SceneBuilder& b, const std::string& id, double x, double y, double base, Rgb colour, Rng& rng);
int add_kettle(SceneBuilder& b, const std::string& id, double x, double y, double base, double scale, Rgb colour,
               Rng& rng);
int add_pot(SceneBuilder& b, const std::string& id, double x, double y, double base, Rng& rng);

}  // namespace fsg::sim
