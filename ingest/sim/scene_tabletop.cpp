// Tabletop: a dense table of small similar objects (bottles, jars, cups,
// kettles) with caps, lids and handles; the camera circles the table.
#include "ingest/sim/scene_parts.h"
#include "ingest/sim/scenes.h"

#include <cmath>

namespace fsg::sim {

SimScene make_tabletop(std::uint64_t seed) {
  SimScene s;
  s.kind = "tabletop";
  s.seed = seed;
  Rng rng(mix64(seed, 0x7461626cULL));
  SceneBuilder b(s);
  b.room({4.0, 4.0, 2.6}, jitter(Rgb{220, 215, 210}, rng, 15), jitter(Rgb{110, 110, 120}, rng, 15));
  const double top = 0.76;
  {
    const int table = b.instance("table", "table", Role::Object);
    const Rgb wood = jitter(Rgb{170, 130, 90}, rng, 20);
    b.box(table, {1.3, 1.5, top - 0.04}, {2.7, 2.5, top}, wood);
    for (double lx : {1.35, 2.6})
      for (double ly : {1.55, 2.4}) b.box(table, {lx, ly, 0.0}, {lx + 0.05, ly + 0.05, top - 0.04}, wood);
  }
  // A 4 x 3 grid of slots; each holds one object of a random kind.
  const Rgb glass = jitter(Rgb{60, 120, 150}, rng, 30), jar_glass = jitter(Rgb{190, 170, 120}, rng, 20);
  int counts[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) {
      const double x = 1.5 + 0.33 * i + rng.uniform(-0.03, 0.03), y = 1.7 + 0.3 * j + rng.uniform(-0.03, 0.03);
      const int kind = rng.integer(0, 9);  // bottles and jars are the common, similar ones
      if (kind <= 3) add_bottle(b, "bottle-" + std::to_string(++counts[0]), x, y, top, jitter(glass, rng, 10), rng);
      else if (kind <= 6) add_jar(b, "jar-" + std::to_string(++counts[1]), x, y, top, jitter(jar_glass, rng, 10), rng);
      else if (kind <= 8) add_cup(b, "cup-" + std::to_string(++counts[2]), x, y, top, jitter(Rgb{200, 200, 190}, rng, 40), rng);
      else add_kettle(b, "kettle-" + std::to_string(++counts[3]), x, y, top, 0.7, jitter(Rgb{180, 60, 50}, rng, 30), rng);
    }
  // Camera: half a circle around the table, 1.1-1.4 m away, looking down at it.
  for (int k = 0; k < 6; ++k) {
    const double a = -2.6 + 2.2 * k / 5.0 + rng.uniform(-0.05, 0.05);
    const double r = rng.uniform(1.1, 1.4);
    const Eigen::Vector3d pos(2.0 + r * std::cos(a), 2.0 + r * std::sin(a), rng.uniform(1.25, 1.5));
    s.keyframes.emplace_back(pos, Eigen::Vector3d(2.0 + rng.uniform(-0.2, 0.2), 2.0 + rng.uniform(-0.15, 0.15), top + 0.05));
  }
  return s;
}

}  // namespace fsg::sim
