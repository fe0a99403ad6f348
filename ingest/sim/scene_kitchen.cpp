// Kitchen: a run of base cabinets (drawer stacks with handles or knobs, doors
// with handles), an oven with a knob panel and a door, a sink with a faucet,
// a fridge, and on the counter a kettle, 3-6 similar bottles and a pot.
#include "ingest/sim/scene_parts.h"
#include "ingest/sim/scenes.h"
#include "ingest/sim/vocabulary.h"

namespace fsg::sim {

SimScene make_kitchen(std::uint64_t seed) {
  SimScene s;
  s.kind = "kitchen";
  s.seed = seed;
  Rng rng(mix64(seed, 0x6b697463ULL));
  SceneBuilder b(s);
  b.room({5.0, 4.0, 2.6}, jitter(Rgb{225, 220, 205}, rng, 15), jitter(Rgb{120, 100, 80}, rng, 15));
  const double yf = 3.4, depth = 0.6, zb = 0.1, zt = 0.85, counter = 0.89;
  const Facing f(b, {0, yf, 0}, Facing::Dir::MinusY);
  const Rgb palettes[] = {{150, 30, 35}, {235, 235, 230}, {160, 120, 80}, {70, 90, 120}};
  const Rgb body = jitter(palettes[rng.integer(0, 3)], rng, 10);
  const Rgb front = jitter(body, rng, 8);
  const Rgb plinth{40, 40, 40};
  double x = 0.3;
  int cab = 0;
  auto next_id = [&](const char* what) { return std::string(what) + "-" + std::to_string(++cab); };

  auto drawer_stack = [&](double w, PullStyle style) {
    const int rows = rng.integer(3, 4);
    add_drawer_chest(b, f, next_id("cabinet"), "cabinet", x, w, depth, zb, zt - zb, 1, rows, style, body, front, rng);
    f.box(-1, x, x + w, -depth, -0.05, 0.0, zb, plinth);
    x += w;
  };
  auto door_cabinet = [&](double w, int doors) {
    const std::string id = next_id("cabinet");
    const int c = b.instance(id, "cabinet", Role::Object);
    f.box(c, x, x + w, -depth, 0.0, zb, zt, body);
    f.box(-1, x, x + w, -depth, -0.05, 0.0, zb, plinth);
    const double dw = w / doors;
    for (int k = 0; k < doors; ++k) {
      const std::string did = id + "/door-" + std::to_string(k + 1);
      const int d = b.instance(did, "door", Role::Carrier, c, relation::kDoor);
      const double u0 = x + k * dw + 0.005, u1 = x + (k + 1) * dw - 0.005;
      f.box(d, u0, u1, 0.0, 0.02, zb + 0.005, zt - 0.005, jitter(front, rng, 6));
      // Handle near the opening edge, high on the door.
      const double hu = (k % 2 == 0 && doors > 1) ? u1 - 0.05 : (doors > 1 ? u0 + 0.05 : u1 - 0.05);
      add_pull(b, f, d, did, PullStyle::Bar, hu, zt - 0.16, 0.02, relation::kDoor, rng, true);
    }
    x += w;
  };

  // Column layout: drawers, door, oven, drawers (knobs), sink, then the fridge.
  const double w0 = rng.uniform(0.45, 0.6);
  drawer_stack(w0, rng.chance(0.5) ? PullStyle::Bar : PullStyle::Knob);
  const double kettle_x = 0.3 + 0.5 * w0;
  const double bottles_x0 = x + 0.06;
  door_cabinet(rng.uniform(0.45, 0.6), 1);
  // Oven.
  const double ow = 0.6, ox = x;
  {
    const int oven = b.instance("oven", "oven", Role::Object);
    f.box(oven, x, x + ow, -depth, 0.0, zb, zt, Rgb{60, 60, 65});
    f.box(-1, x, x + ow, -depth, -0.05, 0.0, zb, plinth);
    const int panel = b.instance("oven/control panel", "control panel", Role::Carrier, oven, relation::kControl);
    f.box(panel, x + 0.01, x + ow - 0.01, 0.0, 0.02, zt - 0.12, zt - 0.01, Rgb{200, 200, 205});
    const int knobs = rng.integer(4, 6);
    for (int k = 0; k < knobs; ++k) {
      const int kn = b.instance("oven/control panel/knob-" + std::to_string(k + 1), "knob", Role::Unit, panel,
                                relation::kSetting);
      const double u = x + 0.06 + (ow - 0.12) * (k + 0.5) / knobs;
      f.knob(kn, u, zt - 0.065, 0.02, 0.045, 0.019, Rgb{30, 30, 30});
    }
    const int door = b.instance("oven/door", "door", Role::Carrier, oven, relation::kDoor);
    f.box(door, x + 0.01, x + ow - 0.01, 0.0, 0.02, zb + 0.03, zt - 0.14, Rgb{70, 70, 75});
    f.box(door, x + 0.08, x + ow - 0.08, 0.02, 0.022, zb + 0.12, zt - 0.26, Rgb{20, 20, 25});  // window
    const int h = b.instance("oven/door/handle", "handle", Role::Unit, door, relation::kDoor);
    const Rgb metal{185, 185, 190};
    f.box(h, x + 0.07, x + ow - 0.07, 0.045, 0.06, zt - 0.19, zt - 0.17, metal);
    f.box(h, x + 0.08, x + 0.1, 0.02, 0.045, zt - 0.19, zt - 0.17, metal);
    f.box(h, x + ow - 0.1, x + ow - 0.08, 0.02, 0.045, zt - 0.19, zt - 0.17, metal);
    x += ow;
  }
  drawer_stack(rng.uniform(0.45, 0.6), PullStyle::Knob);
  // Sink cabinet with two doors; the sink and its faucet on the counter.
  const double sw = 0.8, sx = x;
  door_cabinet(sw, 2);
  f.box(-1, 0.3, x, -depth, 0.03, zt, counter, jitter(Rgb{50, 50, 55}, rng, 10));  // counter top
  {
    const int sink = b.instance("sink", "sink", Role::Object);
    b.box(sink, {sx + 0.12, 3.5, counter}, {sx + sw - 0.12, 3.88, counter + 0.006}, Rgb{190, 195, 200});
    const int faucet = b.instance("sink/faucet", "faucet", Role::Unit, sink, relation::kWater);
    const double fx = sx + sw / 2;
    b.cylinder(faucet, {fx, 3.93, counter + 0.13}, 0.014, 0.13, 2, Rgb{200, 200, 210});
    b.box(faucet, {fx - 0.012, 3.72, counter + 0.24}, {fx + 0.012, 3.93, counter + 0.262}, Rgb{200, 200, 210});
  }
  // Fridge with two doors and vertical handles.
  {
    const double fw = 0.7;
    const int fridge = b.instance("fridge", "fridge", Role::Object);
    f.box(fridge, x + 0.02, x + fw, -0.65, 0.03, 0.0, 1.85, Rgb{238, 238, 240});
    const double zsplit = 1.15;
    for (int k = 0; k < 2; ++k) {
      const std::string did = "fridge/door-" + std::to_string(k + 1);
      const int d = b.instance(did, "door", Role::Carrier, fridge, relation::kDoor);
      const double z0 = k == 0 ? zsplit + 0.01 : 0.03, z1 = k == 0 ? 1.84 : zsplit - 0.01;
      f.box(d, x + 0.03, x + fw - 0.01, 0.03, 0.05, z0, z1, jitter(Rgb{242, 242, 244}, rng, 4));
      add_pull(b, f, d, did, PullStyle::Bar, x + fw - 0.08, k == 0 ? zsplit + 0.2 : zsplit - 0.25, 0.05,
               relation::kDoor, rng, true);
    }
    x += fw;
  }
  // Counter objects.
  add_kettle(b, "kettle", kettle_x, 3.65, counter, 1.0, jitter(Rgb{210, 210, 215}, rng, 30), rng);
  const int bottles = rng.integer(3, 6);
  const Rgb glass = jitter(Rgb{40, 110, 60}, rng, 25);
  for (int k = 0; k < bottles; ++k)
    add_bottle(b, "bottle-" + std::to_string(k + 1), bottles_x0 + 0.085 * k, 3.7, counter, jitter(glass, rng, 12), rng);
  add_pot(b, "pot", ox + ow / 2, 3.68, counter, rng);

  // Camera: walk along the run at 1.5-2.2 m, looking at the cabinets and counter.
  const double run_end = x;
  for (int k = 0; k < 6; ++k) {
    const double t = k / 5.0;
    const double cx = 0.7 + t * (run_end - 1.2) + rng.uniform(-0.1, 0.1);
    const double cy = 1.5 + 0.5 * (k % 2) + rng.uniform(-0.1, 0.1);
    const double cz = rng.uniform(1.35, 1.6);
    const Eigen::Vector3d target(cx + rng.uniform(-0.2, 0.4), 3.5, rng.uniform(0.55, 0.95));
    s.keyframes.emplace_back(Eigen::Vector3d(cx, cy, cz), target);
  }
  return s;
}

}  // namespace fsg::sim
