#include "ingest/sim/scene_parts.h"

#include "ingest/sim/vocabulary.h"

#include <algorithm>

namespace fsg::sim {

Rgb jitter(Rgb c, Rng& rng, int amount) {
  for (auto& ch : c) ch = static_cast<std::uint8_t>(std::clamp(static_cast<int>(ch) + rng.integer(-amount, amount), 0, 255));
  return c;
}

Eigen::Vector3d Facing::point(double u, double v, double z) const {
  switch (dir_) {
    case Dir::MinusY: return {o_.x() + u, o_.y() - v, o_.z() + z};
    case Dir::PlusX: return {o_.x() + v, o_.y() - u, o_.z() + z};
    case Dir::MinusX: return {o_.x() - v, o_.y() + u, o_.z() + z};
  }
  return o_;
}

void Facing::box(int inst, double u0, double u1, double v0, double v1, double z0, double z1, Rgb c) const {
  const Eigen::Vector3d a = point(u0, v0, z0), b = point(u1, v1, z1);
  b_.box(inst, a.cwiseMin(b), a.cwiseMax(b), c);
}

void Facing::knob(int inst, double u, double z, double v0, double v1, double radius, Rgb c) const {
  const int axis = dir_ == Dir::MinusY ? 1 : 0;
  b_.cylinder(inst, point(u, 0.5 * (v0 + v1), z), radius, 0.5 * std::abs(v1 - v0), axis, c);
}

void add_pull(SceneBuilder& b, const Facing& f, int carrier, const std::string& id, PullStyle style, double u, double z,
              double v, const std::string& relation, Rng& rng, bool vertical) {
  const Rgb metal = jitter(Rgb{170, 170, 175}, rng, 12);
  if (style == PullStyle::Knob) {
    const int k = b.instance(id + "/knob", "knob", Role::Unit, carrier, relation);
    f.knob(k, u, z, v, v + 0.026, 0.016, metal);
    return;
  }
  const int h = b.instance(id + "/handle", "handle", Role::Unit, carrier, relation);
  const double len = rng.uniform(0.12, 0.2), th = 0.014;
  if (vertical) {
    f.box(h, u - th / 2, u + th / 2, v + 0.022, v + 0.036, z - len / 2, z + len / 2, metal);
    f.box(h, u - th / 2, u + th / 2, v, v + 0.022, z - len / 2 + 0.01, z - len / 2 + 0.024, metal);
    f.box(h, u - th / 2, u + th / 2, v, v + 0.022, z + len / 2 - 0.024, z + len / 2 - 0.01, metal);
  } else {
    f.box(h, u - len / 2, u + len / 2, v + 0.022, v + 0.036, z - th / 2, z + th / 2, metal);
    f.box(h, u - len / 2 + 0.01, u - len / 2 + 0.024, v, v + 0.022, z - th / 2, z + th / 2, metal);
    f.box(h, u + len / 2 - 0.024, u + len / 2 - 0.01, v, v + 0.022, z - th / 2, z + th / 2, metal);
  }
}

int add_drawer_chest(SceneBuilder& b, const Facing& f, const std::string& id, const std::string& label, double u0,
                     double width, double depth, double z0, double height, int columns, int rows, PullStyle style,
                     Rgb body, Rgb front, Rng& rng) {
  const int chest = b.instance(id, label, Role::Object);
  f.box(chest, u0, u0 + width, -depth, 0.0, z0, z0 + height, body);
  const double gap = 0.006, cw = width / columns, rh = height / rows;
  for (int c = 0; c < columns; ++c)
    for (int r = 0; r < rows; ++r) {
      const std::string did = id + "/drawer-" + std::to_string(c * rows + r + 1);
      const int d = b.instance(did, "drawer", Role::Carrier, chest, relation::kDrawer);
      const double du0 = u0 + c * cw + gap, du1 = u0 + (c + 1) * cw - gap;
      const double dz1 = z0 + height - r * rh - gap, dz0 = z0 + height - (r + 1) * rh + gap;  // top row first
      f.box(d, du0, du1, 0.0, 0.02, dz0, dz1, jitter(front, rng, 6));
      // The pull stands on the drawer front (v from 0.02 outwards).
      const double zc = style == PullStyle::Bar ? dz1 - std::min(0.06, 0.3 * (dz1 - dz0)) : 0.5 * (dz0 + dz1);
      add_pull(b, f, d, did, style, 0.5 * (du0 + du1), zc, 0.02, relation::kDrawer, rng);
    }
  return chest;
}

namespace {

int add_cap_unit(SceneBuilder& b, int parent, const std::string& id, double x, double y, double z0, double r, double h,
                 const std::string& label, const std::string& relation, Rgb c) {
  const int u = b.instance(id, label, Role::Unit, parent, relation);
  b.cylinder(u, {x, y, z0 + h / 2}, r, h / 2, 2, c);
  return u;
}

// A handle on the +x side of a vertical body of radius r: bar plus two arms.
void add_side_handle(SceneBuilder& b, int inst, double x, double y, double r, double z0, double z1, Rgb c) {
  const double out = r + 0.035, t = 0.012;
  b.box(inst, {x + out - t, y - t, z0}, {x + out + t, y + t, z1}, c);
  b.box(inst, {x + r - 0.005, y - t, z1 - 0.02}, {x + out, y + t, z1}, c);
  b.box(inst, {x + r - 0.005, y - t, z0}, {x + out, y + t, z0 + 0.02}, c);
}

}  // namespace

int add_bottle(SceneBuilder& b, const std::string& id, double x, double y, double base, Rgb glass, Rng& rng) {
  const int o = b.instance(id, "bottle", Role::Object);
  const double h = rng.uniform(0.2, 0.26), r = rng.uniform(0.03, 0.037);
  b.cylinder(o, {x, y, base + h / 2}, r, h / 2, 2, glass);
  b.cylinder(o, {x, y, base + h + 0.03}, 0.013, 0.03, 2, glass);
  add_cap_unit(b, o, id + "/cap", x, y, base + h + 0.06, 0.016, 0.02, "cap", relation::kRotateOpen,
               jitter(Rgb{200, 40, 40}, rng, 40));
  return o;
}

int add_jar(SceneBuilder& b, const std::string& id, double x, double y, double base, Rgb glass, Rng& rng) {
  const int o = b.instance(id, "jar", Role::Object);
  const double h = rng.uniform(0.1, 0.15), r = rng.uniform(0.04, 0.05);
  b.cylinder(o, {x, y, base + h / 2}, r, h / 2, 2, glass);
  add_cap_unit(b, o, id + "/lid", x, y, base + h, r + 0.003, 0.018, "lid", relation::kRotateOpen,
               jitter(Rgb{180, 150, 60}, rng, 30));
  return o;
}

int add_cup(SceneBuilder& b, const std::string& id, double x, double y, double base, Rgb colour, Rng& rng) {
  const int o = b.instance(id, "cup", Role::Object);
  const double h = rng.uniform(0.08, 0.1), r = 0.04;
  b.cylinder(o, {x, y, base + h / 2}, r, h / 2, 2, colour);
  const int hd = b.instance(id + "/handle", "handle", Role::Unit, o, relation::kLift);
  add_side_handle(b, hd, x, y, r, base + 0.015, base + h - 0.015, colour);
  return o;
}

int add_kettle(SceneBuilder& b, const std::string& id, double x, double y, double base, double scale, Rgb colour,
               Rng& rng) {
  const int o = b.instance(id, "kettle", Role::Object);
  const double r = 0.08 * scale, h = 0.2 * scale;
  b.cylinder(o, {x, y, base + h / 2}, r, h / 2, 2, colour);
  const int lid = b.instance(id + "/lid", "lid", Role::Carrier, o, relation::kDoor);
  b.cylinder(lid, {x, y, base + h + 0.008}, 0.6 * r, 0.008, 2, jitter(colour, rng, 20));
  add_cap_unit(b, lid, id + "/lid/knob", x, y, base + h + 0.016, 0.012, 0.02, "knob", relation::kDoor,
               Rgb{30, 30, 30});
  const int hd = b.instance(id + "/handle", "handle", Role::Unit, o, relation::kLift);
  add_side_handle(b, hd, x, y, r, base + 0.04 * scale, base + h - 0.02 * scale, Rgb{35, 35, 35});
  return o;
}

int add_pot(SceneBuilder& b, const std::string& id, double x, double y, double base, Rng& rng) {
  const int o = b.instance(id, "pot", Role::Object);
  const Rgb steel = jitter(Rgb{150, 150, 155}, rng, 10);
  b.cylinder(o, {x, y, base + 0.06}, 0.12, 0.06, 2, steel);
  const int lid = b.instance(id + "/lid", "lid", Role::Carrier, o, relation::kDoor);
  b.cylinder(lid, {x, y, base + 0.126}, 0.125, 0.006, 2, jitter(steel, rng, 10));
  add_cap_unit(b, lid, id + "/lid/knob", x, y, base + 0.132, 0.016, 0.024, "knob", relation::kDoor, Rgb{25, 25, 25});
  return o;
}

}  // namespace fsg::sim
