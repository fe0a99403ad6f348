// Bedroom: two dressers (2 columns of 3-5 knobbed drawers), two nightstands,
// a bed, a wardrobe with handled doors, a switch -> ceiling light and a
// remote -> TV (remote edges).
#include "ingest/sim/scene_parts.h"
#include "ingest/sim/scenes.h"
#include "ingest/sim/vocabulary.h"

namespace fsg::sim {

SimScene make_bedroom(std::uint64_t seed) {
  SimScene s;
  s.kind = "bedroom";
  s.seed = seed;
  Rng rng(mix64(seed, 0x62656472ULL));
  SceneBuilder b(s);
  b.room({5.0, 4.0, 2.6}, jitter(Rgb{210, 215, 225}, rng, 15), jitter(Rgb{150, 120, 90}, rng, 15));
  const Rgb wood = jitter(Rgb{140, 95, 60}, rng, 20), wood_front = jitter(wood, rng, 10);
  const Facing back(b, {0, 3.5, 0}, Facing::Dir::MinusY);  // front plane 0.5 m off the back wall
  const Facing left(b, {0.5, 3.0, 0}, Facing::Dir::PlusX);  // u runs towards -y
  const Facing right(b, {4.4, 0.6, 0}, Facing::Dir::MinusX);  // u runs towards +y

  add_drawer_chest(b, back, "dresser-1", "dresser", 0.2, 1.0, 0.5, 0.05, rng.uniform(0.8, 1.0), 2, rng.integer(3, 5),
                   PullStyle::Knob, wood, wood_front, rng);
  const double h2 = rng.uniform(0.8, 1.0);
  add_drawer_chest(b, left, "dresser-2", "dresser", 0.3, 1.0, 0.5, 0.05, h2, 2, rng.integer(3, 5), PullStyle::Knob,
                   jitter(wood, rng, 15), wood_front, rng);
  // Nightstands either side of the bed (front 0.4 m off the wall).
  const Facing ns(b, {0, 3.6, 0}, Facing::Dir::MinusY);
  add_drawer_chest(b, ns, "nightstand-1", "nightstand", 1.3, 0.42, 0.4, 0.05, 0.5, 1, rng.integer(1, 2),
                   PullStyle::Knob, wood, wood_front, rng);
  add_drawer_chest(b, ns, "nightstand-2", "nightstand", 3.48, 0.42, 0.4, 0.05, 0.5, 1, rng.integer(1, 2),
                   PullStyle::Knob, wood, wood_front, rng);
  {
    const int bed = b.instance("bed", "bed", Role::Object);
    b.box(bed, {1.8, 2.0, 0.0}, {3.4, 4.0, 0.45}, jitter(Rgb{230, 225, 215}, rng, 10));
    b.box(bed, {1.8, 3.92, 0.45}, {3.4, 4.0, 1.0}, wood);
  }
  // Wardrobe on the right wall.
  {
    const int w = b.instance("wardrobe", "wardrobe", Role::Object);
    right.box(w, 0.2, 1.4, -0.6, 0.0, 0.0, 2.1, wood);
    for (int k = 0; k < 2; ++k) {
      const std::string did = "wardrobe/door-" + std::to_string(k + 1);
      const int d = b.instance(did, "door", Role::Carrier, w, relation::kDoor);
      const double u0 = 0.2 + 0.6 * k + 0.005, u1 = 0.2 + 0.6 * (k + 1) - 0.005;
      right.box(d, u0, u1, 0.0, 0.02, 0.05, 2.05, wood_front);
      add_pull(b, right, d, did, PullStyle::Bar, k == 0 ? u1 - 0.05 : u0 + 0.05, 1.05, 0.02, relation::kDoor, rng, true);
    }
  }
  // TV on the wall above dresser 2; its remote on nightstand 1.
  const int tv = b.instance("television", "television", Role::Object);
  b.box(tv, {0.0, 1.9, 1.25}, {0.06, 2.8, 1.8}, Rgb{15, 15, 18});
  const int remote = b.instance("remote control", "remote control", Role::Unit, tv, relation::kSwitch, EdgeKind::Remote);
  b.box(remote, {1.45, 3.7, 0.55}, {1.5, 3.85, 0.57}, Rgb{25, 25, 30});
  // Ceiling light and its wall switch by the door (front wall side of the right wall).
  const int light = b.instance("ceiling light", "ceiling light", Role::Object);
  b.cylinder(light, {2.5, 2.0, 2.56}, 0.22, 0.04, 2, Rgb{250, 248, 235});
  const int sw = b.instance("light switch", "light switch", Role::Unit, light, relation::kSwitch, EdgeKind::Remote);
  b.box(sw, {4.2, 3.985, 1.15}, {4.29, 4.0, 1.24}, Rgb{245, 245, 245});

  // Camera: from the front of the room, pan from the left wall across the back to the wardrobe.
  const Eigen::Vector3d targets[] = {{0.5, 2.2, 0.7}, {0.6, 3.3, 0.6}, {1.5, 3.5, 0.5}, {2.6, 3.5, 1.2},
                                     {3.8, 3.5, 0.6}, {4.3, 3.6, 1.2}, {4.4, 1.2, 1.0}};
  for (std::size_t k = 0; k < 7; ++k) {
    const Eigen::Vector3d pos(2.0 + 0.25 * static_cast<double>(k) + rng.uniform(-0.1, 0.1), 0.9 + rng.uniform(-0.15, 0.2),
                              rng.uniform(1.4, 1.65));
    s.keyframes.emplace_back(pos, targets[k] + Eigen::Vector3d(rng.uniform(-0.1, 0.1), 0, rng.uniform(-0.1, 0.1)));
  }
  return s;
}

}  // namespace fsg::sim
