#include "engine/edge_candidates.h"
#include "tests/engine/masks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace fsg {
namespace {

using fsg::test::block;

TEST(Camc, SmallMaskWithFiveByFiveDilation) {
  const Mask object = block(10, 10, 3, 3);  // x, y in 10..12
  Mask fine;
  fine.x0 = 11;
  fine.y0 = 11;
  fine.width = 5;
  fine.height = 1;
  fine.bits = {1, 0, 0, 1, 1};  // x = 11 (inside), 14 (2 px away: inside the dilation), 15 (3 px: outside)
  EXPECT_DOUBLE_EQ(camc(fine, object, 5), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(camc(fine, object, 1), 1.0 / 3.0);  // no dilation
  EXPECT_DOUBLE_EQ(camc(fine, object, 7), 1.0);
  // Diagonal neighbours count (a square element): (14, 14) is 2 px off in x and y.
  Mask corner;
  corner.x0 = 14;
  corner.y0 = 14;
  corner.width = corner.height = 1;
  corner.bits = {1};
  EXPECT_DOUBLE_EQ(camc(corner, object, 5), 1.0);
  EXPECT_DOUBLE_EQ(camc(block(40, 40, 2, 2), object, 5), 0.0);
  EXPECT_DOUBLE_EQ(camc(Mask{}, object, 5), 0.0);
}

// The definition, pixel by pixel: a fine pixel counts when an object pixel
// lies within r = dilation / 2 of it in x and in y.
double camc_by_definition(const Mask& fine, const Mask& object, int dilation) {
  const int r = std::max(0, dilation / 2);
  std::size_t n = 0, inside = 0;
  for (int y = fine.y0; y < fine.y0 + fine.height; ++y)
    for (int x = fine.x0; x < fine.x0 + fine.width; ++x) {
      if (!fine.contains(x, y)) continue;
      ++n;
      bool hit = false;
      for (int dy = -r; dy <= r && !hit; ++dy)
        for (int dx = -r; dx <= r && !hit; ++dx) hit = object.contains(x + dx, y + dy);
      inside += hit;
    }
  return n ? double(inside) / double(n) : 0.0;
}

Mask random_mask(std::uint32_t& seed, int max_side) {
  const auto next = [&seed](int m) {
    seed = seed * 1664525u + 1013904223u;
    return static_cast<int>((seed >> 8) % static_cast<std::uint32_t>(m));
  };
  Mask m;
  m.x0 = next(30);
  m.y0 = next(30);
  m.width = 1 + next(max_side);
  m.height = 1 + next(max_side);
  m.bits.resize(static_cast<std::size_t>(m.width) * m.height);
  const int density = 1 + next(9);  // 10% to 90% of the pixels set
  for (auto& b : m.bits) b = next(10) < density ? 1 : 0;
  return m;
}

TEST(Camc, EqualsTheDefinitionOnRandomMasks) {
  std::uint32_t seed = 7;
  int partial = 0;
  for (int t = 0; t < 3000; ++t) {
    const Mask fine = random_mask(seed, 25), object = random_mask(seed, 40);
    for (int dilation : {1, 3, 5, 8}) {
      const double g = camc(fine, object, dilation);
      ASSERT_EQ(g, camc_by_definition(fine, object, dilation)) << "trial " << t << ", dilation " << dilation;
      partial += g > 0 && g < 1;
    }
  }
  EXPECT_GT(partial, 1000);  // the trials exercise partial containment, not only 0 and 1
}

// A w x h block with the rectangle (hx, hy, hw, hh), in the block's own
// coordinates, cleared.
Mask block_with_hole(int x0, int y0, int w, int h, int hx, int hy, int hw, int hh) {
  Mask m = block(x0, y0, w, h);
  for (int y = hy; y < hy + hh; ++y)
    for (int x = hx; x < hx + hw; ++x) m.bits[static_cast<std::size_t>(y) * w + x] = 0;
  return m;
}

TEST(Camc, AContainersHolesCountAsInsideItsSilhouette) {
  // A segmenter that returns the part and the whole separately leaves a
  // hole in the cabinet's mask where its handle is: the 5x5 dilation
  // reaches 2 px into a 10 x 10 hole, 64 of its 100 pixels.
  const Mask cabinet = block_with_hole(0, 0, 30, 30, 10, 10, 10, 10);
  const Mask handle = block(10, 10, 10, 10);
  EXPECT_DOUBLE_EQ(camc(handle, cabinet, 5), 0.64);
  const Mask s = silhouette(cabinet, 5);
  EXPECT_EQ(s.x0, -2);
  EXPECT_EQ(s.y0, -2);
  EXPECT_EQ(s.width, 34);
  EXPECT_EQ(s.height, 34);
  EXPECT_EQ(s.area(), 34u * 34u);  // the dilated square (a square element), its hole filled
  EXPECT_DOUBLE_EQ(camc(handle, s, 1), 1.0);
  // A notch open to the outside is no hole: a handle poking out of the
  // cabinet's side keeps the paper's number.
  const Mask notched = block_with_hole(0, 0, 30, 30, 20, 10, 10, 10);
  const Mask edge_handle = block(20, 10, 14, 10);
  EXPECT_DOUBLE_EQ(camc(edge_handle, silhouette(notched, 5), 1), camc(edge_handle, notched, 5));
  EXPECT_LT(camc(edge_handle, silhouette(notched, 5), 1), 0.5);
  // ... but a channel narrower than the dilation closes: the hole is filled
  // (the unit's mask bled 2 px across the cabinet's outline).
  Mask channel = cabinet;
  for (int x = 20; x < 30; ++x)
    for (int y = 14; y < 16; ++y) channel.bits[static_cast<std::size_t>(y) * 30 + x] = 0;
  EXPECT_DOUBLE_EQ(camc(handle, silhouette(channel, 5), 1), 1.0);
  // Empty masks stay empty.
  EXPECT_EQ(silhouette(Mask{}, 5).area(), 0u);
}

// The silhouette by its definition, pixel by pixel: the window grown by r,
// a pixel set when a container pixel lies within r of it in x and in y, then
// every pixel that the window's border cannot reach through unset pixels
// (4-connected, a breadth-first fill) set too.
Mask dilate_by_definition(const Mask& container, int dilation) {
  const int r = std::max(0, dilation / 2);
  Mask out;
  if (container.width <= 0 || container.height <= 0) return out;
  out.x0 = container.x0 - r;
  out.y0 = container.y0 - r;
  out.width = container.width + 2 * r;
  out.height = container.height + 2 * r;
  const int W = out.width, H = out.height;
  out.bits.assign(static_cast<std::size_t>(W) * H, 0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      bool hit = false;
      for (int dy = -r; dy <= r && !hit; ++dy)
        for (int dx = -r; dx <= r && !hit; ++dx) hit = container.contains(out.x0 + x + dx, out.y0 + y + dy);
      out.bits[static_cast<std::size_t>(y) * W + x] = hit;
    }
  return out;
}

Mask silhouette_by_definition(const Mask& container, int dilation) {
  Mask out = dilate_by_definition(container, dilation);
  const int W = out.width, H = out.height;
  std::vector<char> reached(out.bits.size(), 0);
  std::vector<std::pair<int, int>> queue;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if ((x == 0 || y == 0 || x == W - 1 || y == H - 1) && !out.bits[static_cast<std::size_t>(y) * W + x]) {
        reached[static_cast<std::size_t>(y) * W + x] = 1;
        queue.emplace_back(x, y);
      }
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const auto [x, y] = queue[q];
    const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
    for (int k = 0; k < 4; ++k) {
      if (nx[k] < 0 || ny[k] < 0 || nx[k] >= W || ny[k] >= H) continue;
      const std::size_t i = static_cast<std::size_t>(ny[k]) * W + nx[k];
      if (out.bits[i] || reached[i]) continue;
      reached[i] = 1;
      queue.emplace_back(nx[k], ny[k]);
    }
  }
  for (std::size_t i = 0; i < out.bits.size(); ++i) out.bits[i] = reached[i] ? 0 : 1;
  return out;
}

// Rings, frames and nested blocks: random rectangles set and cleared in
// turn, so that the masks have holes, holes with islands, and channels.
Mask random_rings(std::uint32_t& seed, int max_side) {
  const auto next = [&seed](int m) {
    seed = seed * 1664525u + 1013904223u;
    return static_cast<int>((seed >> 8) % static_cast<std::uint32_t>(m));
  };
  Mask m;
  m.x0 = next(30) - 10;
  m.y0 = next(30) - 10;
  m.width = 1 + next(max_side);
  m.height = 1 + next(max_side);
  m.bits.assign(static_cast<std::size_t>(m.width) * m.height, 0);
  const int n = 1 + next(6);
  for (int k = 0; k < n; ++k) {
    const int x0 = next(m.width), y0 = next(m.height);
    const int x1 = x0 + 1 + next(m.width - x0), y1 = y0 + 1 + next(m.height - y0);
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) m.bits[static_cast<std::size_t>(y) * m.width + x] = k % 2 == 0;
  }
  return m;
}

TEST(Camc, SilhouetteEqualsTheDefinitionOnRandomMasks) {
  std::uint32_t seed = 11;
  int filled = 0;  // trials where filling holes set pixels the dilation left unset
  for (int t = 0; t < 250; ++t) {
    const Mask noise = random_mask(seed, 40), rings = random_rings(seed, 60);
    for (const Mask* m : {&noise, &rings})
      for (int dilation : {1, 2, 3, 5, 8}) {
        const Mask s = silhouette(*m, dilation), d = silhouette_by_definition(*m, dilation);
        ASSERT_TRUE(s == d) << "trial " << t << ", dilation " << dilation;
        filled += s.area() > dilate_by_definition(*m, dilation).area();
      }
  }
  EXPECT_GT(filled, 200);  // the trials exercise hole filling, not only the dilation
}

// Containment skips making a silhouette the fine mask's window misses; the
// answer is the same as against the silhouette made anyway.
TEST(Camc, ContainmentEqualsCamcAgainstTheSilhouette) {
  std::uint32_t seed = 5;
  Frame frame;
  for (int k = 0; k < 60; ++k) {
    Detection d;
    d.mask = k % 2 ? random_rings(seed, 50) : random_mask(seed, 30);
    d.mask.x0 += (k % 5) * 25;
    frame.detections.push_back(d);
  }
  frame.detections.emplace_back();  // an empty mask
  EdgeCandidateConfig config;
  config.dilation = 5;
  config.fill_holes = true;
  Containment inside(frame, config);
  int apart = 0, partial = 0;
  for (std::size_t f = 0; f < frame.detections.size(); ++f)
    for (std::size_t c = 0; c < frame.detections.size(); ++c) {
      const double want = camc(frame.detections[f].mask, silhouette(frame.detections[c].mask, 5), 1);
      ASSERT_EQ(inside(f, c), want) << f << " in " << c;
      apart += want == 0.0;
      partial += want > 0.0 && want < 1.0;
    }
  EXPECT_GT(apart, 100);
  EXPECT_GT(partial, 100);
}

Detection det(const std::string& id, const std::string& label, double score, const Mask& m) {
  Detection d;
  d.id = id;
  d.label = label;
  d.score = score;
  d.mask = m;
  d.box = Eigen::Vector4d(m.x0, m.y0, m.x0 + m.width, m.y0 + m.height);
  return d;
}

TEST(PartsInsideObjects, AnObjectRoleDoorInsideACabinetIsTheCabinetsDoor) {
  // "door" may be an object (a room door) or a carrier (a cabinet's): the
  // objects seen in the frame decide. The map lists doors as carriers of
  // cabinets, not of bottles; tables list no parts.
  Frame f;
  f.detections = {det("cab", "cabinet", 0.9, block(0, 0, 20, 20)),
                  det("d1", "door", 0.8, block(2, 2, 8, 16)),        // inside the cabinet
                  det("d2", "cupboard door", 0.8, block(12, 2, 6, 16)),  // inside too (the map's suffix rule)
                  det("d3", "door", 0.8, block(40, 0, 10, 30)),      // a room door beside it
                  det("d4", "door", 0.2, block(3, 3, 4, 4)),         // inside, but S_det 0.2 <= 0.25
                  det("bot", "bottle", 0.9, block(60, 0, 20, 20)),
                  det("d5", "door", 0.9, block(62, 2, 4, 4)),        // inside a bottle: no part of it
                  det("d6", "door", 0.9, block(16, 16, 8, 8)),       // 36 of 64 pixels within the dilated cabinet: G = 0.56
                  det("h", "handle", 0.9, block(4, 8, 2, 2))};
  const std::vector<Role> given = {Role::Object, Role::Object, Role::Object, Role::Object, Role::Object,
                                   Role::Object, Role::Object, Role::Object, Role::Unit};
  const EdgeCandidateConfig c;
  const auto roles = parts_inside_objects(f, given, InteractabilityMap::default_map(), c);
  EXPECT_EQ(roles, (std::vector<Role>{Role::Object, Role::Carrier, Role::Carrier, Role::Object, Role::Object,
                                      Role::Object, Role::Object, Role::Object, Role::Unit}));
  // Only object-role detections are containers: a cabinet the front end
  // called a carrier makes no door a part.
  std::vector<Role> carrier_cabinet = given;
  carrier_cabinet[0] = Role::Carrier;
  EXPECT_EQ(parts_inside_objects(f, carrier_cabinet, InteractabilityMap::default_map(), c)[1], Role::Object);
  // The stage-1 edge then exists: cabinet <- door.
  const auto edges = edge_candidates(f, roles, InteractabilityMap::default_map(), c);
  EXPECT_TRUE(std::any_of(edges.begin(), edges.end(), [](const EdgeCandidate2D& e) { return e.object == 0 && e.fine == 1; }));
}

TEST(PartsInsideObjects, APartWordInsideAnObjectIsThePartItNames) {
  // A front end names a cabinet's door "panel" and its handle "hardware"
  // (generic words, the map's part_words): inside a cabinet's detection they
  // are its carrier and its unit, so neither starts an object node inside
  // the cabinet (RedKitchen, realistic profile, seed 4: a "panel" object
  // grew into a second cabinet node). Inside a bottle (no door, no handle)
  // a "panel" stays an object; "compartment" names a drawer only.
  const InteractabilityMap& m = InteractabilityMap::default_map();
  EXPECT_EQ(m.parts_named("panel"), (std::set<std::string>{"control panel", "door"}));
  EXPECT_EQ(m.parts_named("Panels"), (std::set<std::string>{"control panel", "door"}));
  EXPECT_TRUE(m.parts_named("control panel").empty());  // a carrier of its own
  EXPECT_TRUE(m.parts_named("door").empty());
  EXPECT_TRUE(m.carrier_feasible("cabinet", "panel"));
  EXPECT_FALSE(m.carrier_feasible("bottle", "panel"));
  EXPECT_TRUE(m.unit_feasible("cabinet", "hardware"));
  EXPECT_FALSE(m.carrier_feasible("cabinet", "hardware"));
  EXPECT_TRUE(m.allows("cabinet", "panel", Role::Carrier));
  Frame f;
  f.detections = {det("cab", "cabinet", 0.9, block(0, 0, 20, 20)),
                  det("p", "panel", 0.8, block(2, 2, 8, 16)),
                  det("hw", "hardware", 0.8, block(12, 4, 2, 2)),
                  det("bot", "bottle", 0.9, block(60, 0, 20, 20)),
                  det("p2", "panel", 0.9, block(62, 2, 4, 4)),
                  det("c", "compartment", 0.9, block(64, 10, 4, 4)),  // inside the bottle: no drawer of it
                  det("pic", "picture", 0.9, block(14, 12, 4, 4))};   // inside the cabinet, but no part word
  const std::vector<Role> given(f.detections.size(), Role::Object);
  const EdgeCandidateConfig c;
  const auto roles = parts_inside_objects(f, given, m, c);
  EXPECT_EQ(roles, (std::vector<Role>{Role::Object, Role::Carrier, Role::Unit, Role::Object, Role::Object,
                                      Role::Object, Role::Object}));
  const auto edges = edge_candidates(f, roles, m, c);
  EXPECT_TRUE(std::any_of(edges.begin(), edges.end(), [](const EdgeCandidate2D& e) { return e.object == 0 && e.fine == 1; }));
  // A sequence's map may add part words; they survive the JSON round trip.
  InteractabilityMap x = m;
  x.extend(InteractabilityMap::from_json(R"({"part_words": {"front": {"names": ["door", "drawer"]}}})", "seq/map.json"));
  const InteractabilityMap back = InteractabilityMap::from_json(x.to_json(), "round trip");
  EXPECT_TRUE(back.carrier_feasible("dresser", "front"));
  EXPECT_TRUE(back.carrier_feasible("cabinet", "panel"));
  try {
    InteractabilityMap::from_json(R"({"part_words": {"bit": {"names": []}}})", "seq/map.json");
    FAIL() << "accepted a part word naming nothing";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "seq/map.json: part_words.bit.names: must name at least one part type");
  }
}

TEST(EdgeCandidates, GatesOnMapScoreAndContainment) {
  Frame f;
  f.detections = {det("cab", "cabinet", 0.9, block(0, 0, 20, 20)), det("h1", "handle", 0.3, block(5, 5, 3, 3)),
                  det("h2", "handle", 0.25, block(10, 10, 3, 3)),  // S_det = 0.25 is not > 0.25
                  det("h3", "handle", 0.8, block(18, 5, 6, 2)),    // partly outside: G = 8/12 after dilation
                  det("cap", "cap", 0.9, block(2, 2, 2, 2)),       // the map gives cabinets no caps
                  det("bot", "bottle", 0.9, block(30, 30, 5, 10))};
  f.edge_scores = {{"cab", "h1", 1.0}};  // clipped to 0.99
  const std::vector<Role> roles = {Role::Object, Role::Unit, Role::Unit, Role::Unit, Role::Unit, Role::Object};
  EdgeCandidateConfig c;
  auto out = edge_candidates(f, roles, InteractabilityMap::default_map(), c);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].object, 0u);
  EXPECT_EQ(out[0].fine, 1u);
  EXPECT_DOUBLE_EQ(out[0].s_det, 0.3);
  EXPECT_DOUBLE_EQ(out[0].g_camc, 1.0);
  EXPECT_DOUBLE_EQ(out[0].s2d, 0.99);
  EXPECT_FALSE(out[0].fallback);
}

TEST(EdgeCandidates, RemotePairsNeedTheMapAndAScoreButNoContainment) {
  Frame f;
  f.detections = {det("light", "ceiling light", 0.9, block(0, 0, 20, 5)),
                  det("sw", "light switch", 0.8, block(40, 30, 2, 3)),     // far from the light's mask
                  det("tv", "television", 0.9, block(60, 0, 30, 20)),
                  det("rc", "tv remote", 0.7, block(10, 40, 4, 2)),
                  det("h", "handle", 0.9, block(45, 30, 2, 2)),            // not a remote
                  det("sw2", "light switch", 0.2, block(50, 30, 2, 3))};  // S_det 0.2
  f.edge_scores = {{"light", "sw", 0.9}, {"tv", "rc", 0.8}, {"light", "h", 0.9}, {"light", "sw2", 0.9}};
  const std::vector<Role> roles = {Role::Object, Role::Unit, Role::Object, Role::Unit, Role::Unit, Role::Unit};
  EdgeCandidateConfig c;
  const auto out = edge_candidates(f, roles, InteractabilityMap::default_map(), c);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].kind, EdgeKind::Remote);
  EXPECT_EQ(out[0].object, 0u);
  EXPECT_EQ(out[0].fine, 1u);
  EXPECT_DOUBLE_EQ(out[0].g_camc, 0.0);
  EXPECT_DOUBLE_EQ(out[0].s2d, 0.9);
  EXPECT_EQ(out[1].kind, EdgeKind::Remote);
  EXPECT_EQ(out[1].object, 2u);
  EXPECT_EQ(out[1].fine, 3u);
  // Without the front end's score there is no remote pair (no fallback for them).
  f.edge_scores.clear();
  EXPECT_TRUE(edge_candidates(f, roles, InteractabilityMap::default_map(), c).empty());
}

TEST(EdgeCandidates, FallbackScoreWhenTheFrontEndGaveNone) {
  Frame f;
  f.detections = {det("cab", "cabinet", 0.9, block(0, 0, 20, 20)), det("h", "handle", 0.8, block(5, 5, 3, 3)),
                  det("thing", "zorble", 0.9, block(30, 0, 20, 20)), det("k", "knob", 0.8, block(35, 5, 2, 2))};
  const std::vector<Role> roles = {Role::Object, Role::Unit, Role::Object, Role::Unit};
  EdgeCandidateConfig c;
  auto out = edge_candidates(f, roles, InteractabilityMap::default_map(), c);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(out[0].fallback);
  EXPECT_DOUBLE_EQ(out[0].s2d, 0.99);  // G = 1 times map prior 1, clipped
  EXPECT_TRUE(out[1].fallback);
  EXPECT_DOUBLE_EQ(out[1].s2d, 0.5);   // unknown object: prior 0.5
  c.fallback_score = false;
  EXPECT_TRUE(edge_candidates(f, roles, InteractabilityMap::default_map(), c).empty());
  c.fallback_score = true;
  c.allow_unknown_objects = false;
  EXPECT_EQ(edge_candidates(f, roles, InteractabilityMap::default_map(), c).size(), 1u);
}

TEST(Interactability, RolesAndLookups) {
  const auto& m = InteractabilityMap::default_map();
  EXPECT_EQ(m.role_of("Drawer Handle"), Role::Unit);
  EXPECT_EQ(m.role_of("drawers"), Role::Carrier);
  EXPECT_EQ(m.role_of("kitchen cabinet"), Role::Object);
  EXPECT_EQ(m.role_of("door"), Role::Carrier);  // a carrier before an object (ref order)
  EXPECT_EQ(m.role_of("zorble"), Role::Object);
  EXPECT_EQ(m.role_of("oven control panel"), Role::Carrier);  // by its suffix "control panel"
  EXPECT_EQ(m.lookup("big oven control panels", {"control panel"}), "control panel");
  // Roles the map rules out; labels it does not describe take any role.
  EXPECT_FALSE(m.may_take("drawer", Role::Object));
  EXPECT_TRUE(m.may_take("drawer", Role::Carrier));
  EXPECT_TRUE(m.may_take("door", Role::Object));  // a door may be either
  EXPECT_TRUE(m.may_take("door", Role::Carrier));
  EXPECT_FALSE(m.may_take("handle", Role::Object));
  EXPECT_TRUE(m.may_take("zorble", Role::Unit));
  EXPECT_TRUE(m.carrier_feasible("cabinet", "drawer"));
  EXPECT_FALSE(m.carrier_feasible("bottle", "drawer"));
  EXPECT_TRUE(m.unit_feasible("Bottle", "cap"));
  EXPECT_DOUBLE_EQ(m.carrier_unit_prior("drawer", "handle"), 1.0);
  EXPECT_DOUBLE_EQ(m.carrier_unit_prior("drawer", "cap"), 0.0);
  EXPECT_DOUBLE_EQ(m.carrier_unit_prior("hatch", "handle"), 0.5);  // carrier type not described
  // A part word is the carrier types it names: "cover" names a lid (and a
  // cap, a unit), and a lid lists knobs, not dials.
  EXPECT_DOUBLE_EQ(m.carrier_unit_prior("cover", "round knob"), 1.0);
  EXPECT_DOUBLE_EQ(m.carrier_unit_prior("cover", "dial"), 0.0);
  EXPECT_DOUBLE_EQ(m.carrier_unit_prior("panel", "dial"), 1.0);  // a control panel's
  EXPECT_EQ(m.relation("handle", Role::Carrier), "pull to open or close");
}

TEST(Interactability, RemoteSection) {
  const auto& m = InteractabilityMap::default_map();
  EXPECT_TRUE(m.remote_allows("ceiling light", "light switch"));
  EXPECT_TRUE(m.remote_allows("Ceiling Lamp", "wall switch"));
  EXPECT_TRUE(m.remote_allows("television", "tv remote"));  // by the suffix "remote"
  EXPECT_FALSE(m.remote_allows("cabinet", "light switch"));
  EXPECT_FALSE(m.remote_allows("ceiling light", "handle"));
  EXPECT_EQ(m.remote_relation("light switch"), "turn on or turn off");
  EXPECT_EQ(m.role_of("light switch"), Role::Unit);
  EXPECT_EQ(m.role_of("ceiling light"), Role::Object);
  EXPECT_FALSE(m.allows("ceiling light", "light switch", Role::Unit));  // not a part of it
  // A sequence's map adds remotes; the JSON round trip keeps them.
  InteractabilityMap x = m;
  x.extend(InteractabilityMap::from_json(R"({"remotes": {"doorbell button": {"targets": ["chime"], "relation": "ring"}}})",
                                         "seq/map.json"));
  const InteractabilityMap back = InteractabilityMap::from_json(x.to_json(), "round trip");
  EXPECT_TRUE(back.remote_allows("chime", "doorbell button"));
  EXPECT_EQ(back.remote_relation("doorbell button"), "ring");
  EXPECT_TRUE(back.remote_allows("ceiling light", "light switch"));
  try {
    InteractabilityMap::from_json(R"({"remotes": {"clicker": {"relation": "x"}}})", "seq/map.json");
    FAIL() << "accepted a remote without targets";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "seq/map.json: remotes.clicker: missing \"targets\"");
  }
}

TEST(Interactability, SequenceMapExtendsTheDefault) {
  InteractabilityMap m = InteractabilityMap::default_map();
  m.extend(InteractabilityMap::from_json(R"({"objects": {"zorble": {"units": ["knob"]}}})", "seq/map.json"));
  EXPECT_TRUE(m.unit_feasible("zorble", "knob"));
  EXPECT_TRUE(m.unit_feasible("cabinet", "handle"));
  try {
    InteractabilityMap::from_json(R"({"objects": {"zorble": {"units": "knob"}}})", "seq/map.json");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "seq/map.json: objects.zorble.units: must be an array of labels");
  }
}

TEST(EdgeCandidates, AUnitInItsObjectsMaskHoleIsAPairWithFillHoles) {
  // Hard suite, layout 421013, frame 20: the nightstand's mask leaves out
  // its handle's pixels (G = 0.45 under the paper's dilation) and the front
  // end scored the pair 0.75. A door in such a hole is the cabinet's door
  // (parts_inside_objects uses the same test).
  Frame f;
  f.detections = {det("ns", "nightstand", 0.8, block_with_hole(0, 0, 30, 30, 10, 10, 10, 10)),
                  det("h", "handle", 0.9, block(10, 10, 10, 10)),
                  det("cab", "cabinet", 0.8, block_with_hole(40, 0, 30, 30, 10, 10, 10, 10)),
                  det("d", "door", 0.9, block(50, 10, 10, 10))};
  f.edge_scores = {{"ns", "h", 0.75}};
  const std::vector<Role> given = {Role::Object, Role::Unit, Role::Object, Role::Object};
  const InteractabilityMap& m = InteractabilityMap::default_map();
  EdgeCandidateConfig c;
  ASSERT_TRUE(c.fill_holes);  // the default
  const auto roles = parts_inside_objects(f, given, m, c);
  EXPECT_EQ(roles[3], Role::Carrier);
  const auto out = edge_candidates(f, roles, m, c);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].object, 0u);
  EXPECT_EQ(out[0].fine, 1u);
  EXPECT_DOUBLE_EQ(out[0].g_camc, 1.0);
  EXPECT_DOUBLE_EQ(out[0].s2d, 0.75);
  EXPECT_EQ(out[1].object, 2u);
  EXPECT_EQ(out[1].fine, 3u);
  EXPECT_TRUE(out[1].fallback);
  // The paper's test: neither pair, and the door stays an object.
  c.fill_holes = false;
  EXPECT_EQ(parts_inside_objects(f, given, m, c)[3], Role::Object);
  EXPECT_TRUE(edge_candidates(f, given, m, c).empty());
  // The setting round-trips through the config JSON.
  EngineConfig e;
  e.candidates.fill_holes = false;
  EXPECT_FALSE(EngineConfig::from_json(e.to_json()).candidates.fill_holes);
  EXPECT_TRUE(EngineConfig::from_json("{}").candidates.fill_holes);
}

}  // namespace
}  // namespace fsg
