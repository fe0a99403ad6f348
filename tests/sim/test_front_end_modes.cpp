// The realistic front-end profile (docs/simulator.md, "The realistic
// profile"): each failure mode acts at its setting, and the persistent ones
// hold over neighbouring frames (or viewing directions) instead of being
// drawn frame by frame.
#include "ingest/sim/detector_sim.h"
#include "ingest/sim/raycast.h"
#include "ingest/sim/rng.h"
#include "ingest/sim/scenes.h"
#include "ingest/sim/synth.h"
#include "ingest/sim/trajectory.h"
#include "ingest/sim/vocabulary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

namespace fsg::sim {
namespace {

const CameraIntrinsics kK{160, 120, 131, 131, 79.5, 59.5};

struct Views {
  SimScene scene;
  std::vector<InstanceInfo> infos;
  std::vector<RenderBuffers> rb;
  std::vector<Eigen::Matrix4d> poses;
};

// A kitchen seen along the realistic profile's closer trajectory.
const Views& kitchen(int frames = 40) {
  static std::map<int, Views> cache;
  auto it = cache.find(frames);
  if (it != cache.end()) return it->second;
  Views v;
  v.scene = make_kitchen(5);
  v.infos = instance_infos(v.scene);
  const Bvh bvh(v.scene.primitives);
  v.poses = trajectory(camera_keyframes(v.scene, DetectorSettings::profile("realistic")), frames);
  for (const auto& pose : v.poses) v.rb.push_back(render(v.scene, bvh, kK, pose, 1, 2));
  return cache.emplace(frames, std::move(v)).first->second;
}

SimulatedDetections detect(const Views& v, std::size_t view, const DetectorSettings& s, int frame, std::uint64_t seq = 7) {
  DetectorInput in{&v.rb[view].instance, &v.rb[view].depth, &v.infos, v.poses[view], &kK, seq, frame};
  return simulate_detections(in, s, mix64(seq, static_cast<std::uint64_t>(frame) + 1));
}

// |observed - p| within 4 standard deviations of `n_effective` Bernoulli trials
// (fewer than the observations when draws hold over blocks).
void expect_rate(double hits, double trials, double n_effective, double p, const std::string& what) {
  ASSERT_GT(n_effective, 100) << what;
  EXPECT_NEAR(hits / trials, p, 4 * std::sqrt(p * (1 - p) / n_effective) + 1e-9)
      << what << " (" << hits << " / " << trials << ")";
}

// The detection of instance `inst` (its own, not a phantom), or nullptr.
const Detection* of(const SimulatedDetections& d, int inst) {
  for (std::size_t k = 0; k < d.detections.size(); ++k)
    if (d.source[k] == inst) return &d.detections[k];
  return nullptr;
}

TEST(FrontEndModes, ProfilesAreV1AndRealistic) {
  const DetectorSettings v1 = DetectorSettings::profile("v1"), def;
  EXPECT_EQ(v1.to_json(), def.to_json());
  const DetectorSettings r = DetectorSettings::profile("realistic");
  EXPECT_EQ(r.camera_distance, 0.6);
  EXPECT_EQ(r.edge_ancestor_mean, 0.7);
  EXPECT_EQ(r.label_frames, 6);
  EXPECT_THROW(DetectorSettings::profile("v2"), std::invalid_argument);
  try {
    DetectorSettings::profile("v2");
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown front-end profile 'v2' (expected realistic or v1)");
  }
}

// Large objects seen piecewise: the camera at camera_distance of its v1
// distance to the target, so large furniture is cut by the image border;
// the mask is the visible part and the box is clipped by the border.
TEST(FrontEndModes, LargeObjectsAreSeenPiecewise) {
  const SimScene scene = make_kitchen(5);
  const auto keys = camera_keyframes(scene, DetectorSettings::profile("realistic"));
  ASSERT_EQ(keys.size(), scene.keyframes.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const double before = (scene.keyframes[k].first - scene.keyframes[k].second).norm();
    EXPECT_NEAR((keys[k].first - keys[k].second).norm(), 0.6 * before, 1e-9);
    EXPECT_EQ(keys[k].second, scene.keyframes[k].second);
  }
  EXPECT_EQ(camera_keyframes(scene, DetectorSettings::profile("v1")), scene.keyframes);
  // How often a large instance (a side >= 0.9 m) is cut by the image border.
  const Views& v = kitchen();
  const Bvh bvh(scene.primitives);
  const auto v1_poses = trajectory(scene.keyframes, 40);
  auto cut_rate = [&](const std::vector<RenderBuffers>& views) {
    double seen = 0, cut = 0;
    for (const RenderBuffers& rb : views) {
      std::map<int, std::array<int, 4>> box;  // instance -> x0 y0 x1 y1
      for (int y = 0; y < rb.instance.height; ++y)
        for (int x = 0; x < rb.instance.width; ++x)
          for (int g = rb.instance.at(x, y); g >= 0; g = v.infos[static_cast<std::size_t>(g)].kind == EdgeKind::Part ? v.infos[static_cast<std::size_t>(g)].parent : -1) {
            auto [b, fresh] = box.try_emplace(g, std::array<int, 4>{x, y, x, y});
            b->second = {std::min(b->second[0], x), std::min(b->second[1], y), std::max(b->second[2], x), std::max(b->second[3], y)};
          }
      for (const auto& [i, b] : box) {
        if ((scene.subtree_box(i).max - scene.subtree_box(i).min).maxCoeff() < 0.9) continue;
        seen += 1;
        cut += b[0] == 0 || b[1] == 0 || b[2] == rb.instance.width - 1 || b[3] == rb.instance.height - 1;
      }
    }
    return cut / seen;
  };
  std::vector<RenderBuffers> v1_views;
  for (const auto& pose : v1_poses) v1_views.push_back(render(scene, bvh, kK, pose, 1, 2));
  const double realistic = cut_rate(v.rb), old = cut_rate(v1_views);
  EXPECT_GT(realistic, 0.95) << "large objects are (almost) never fully in view";
  EXPECT_GT(realistic, old);
  // Clean detections of a cut object: mask = the visible pixels, box clipped.
  const DetectorSettings clean = DetectorSettings::clean();
  int clipped = 0;
  for (std::size_t f = 0; f < v.rb.size(); ++f) {
    const auto d = detect(v, f, clean, static_cast<int>(f));
    for (std::size_t k = 0; k < d.detections.size(); ++k) {
      const Eigen::Vector4d& b = d.detections[k].box;
      EXPECT_GE(b[0], 0);
      EXPECT_LE(b[2], kK.width);
      clipped += b[0] == 0 || b[2] == kK.width;
    }
  }
  EXPECT_GT(clipped, 40);
}

// Partial masks at occlusions: an instance split into pieces by an occluder
// keeps only its largest piece with probability partial_occluded.
TEST(FrontEndModes, PartialMasksAtOcclusionsMatchTheSettingAndPersist) {
  const Views& v = kitchen();
  DetectorSettings s = DetectorSettings::clean();
  s.partial_occluded = 0.4;
  auto pieces_of = [&](std::size_t view, int inst) {
    // 4-connected pieces of the instance's visible pixels, largest size.
    const auto& ids = v.rb[view].instance;
    std::vector<int> lab(static_cast<std::size_t>(ids.width * ids.height), -1);
    auto member = [&](int x, int y) {
      for (int g = ids.at(x, y); g >= 0; g = v.infos[static_cast<std::size_t>(g)].kind == EdgeKind::Part ? v.infos[static_cast<std::size_t>(g)].parent : -1)
        if (g == inst) return true;
      return false;
    };
    std::vector<std::size_t> sizes;
    for (int y = 0; y < ids.height; ++y)
      for (int x = 0; x < ids.width; ++x) {
        if (lab[static_cast<std::size_t>(y * ids.width + x)] >= 0 || !member(x, y)) continue;
        std::vector<std::pair<int, int>> q{{x, y}};
        lab[static_cast<std::size_t>(y * ids.width + x)] = static_cast<int>(sizes.size());
        for (std::size_t k = 0; k < q.size(); ++k)
          for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
            const int nx = q[k].first + dx, ny = q[k].second + dy;
            if (nx < 0 || ny < 0 || nx >= ids.width || ny >= ids.height) continue;
            if (lab[static_cast<std::size_t>(ny * ids.width + nx)] >= 0 || !member(nx, ny)) continue;
            lab[static_cast<std::size_t>(ny * ids.width + nx)] = static_cast<int>(sizes.size());
            q.emplace_back(nx, ny);
          }
        sizes.push_back(q.size());
      }
    return sizes;
  };
  double trials = 0, partial = 0;
  std::map<std::pair<std::size_t, int>, std::vector<std::size_t>> split;  // (view, instance) -> piece sizes
  for (std::size_t f = 0; f < v.rb.size(); ++f)
    for (int i = 0; i < static_cast<int>(v.infos.size()); ++i) {
      auto sz = pieces_of(f, i);
      if (sz.size() >= 2) split[{f, i}] = sz;
    }
  ASSERT_GT(split.size(), 10u);
  // i.i.d. per frame (mask_frames 0): frames = independent trials.
  for (int seed = 0; seed < 40; ++seed)
    for (const auto& [key, sizes] : split) {
      const auto d = detect(v, key.first, s, static_cast<int>(key.first) + 1000 * seed, 100 + static_cast<std::uint64_t>(seed));
      const Detection* det = of(d, key.second);
      ASSERT_TRUE(det);
      const std::size_t total = [&] { std::size_t t = 0; for (auto z : sizes) t += z; return t; }();
      trials += 1;
      partial += det->mask.area() == *std::max_element(sizes.begin(), sizes.end()) && det->mask.area() < total;
    }
  expect_rate(partial, trials, trials, 0.4, "partial masks");
  // Held over blocks of mask_frames frames: one view, frames 0..199.
  s.mask_frames = 5;
  const auto [key, sizes] = *split.begin();
  const std::size_t total = [&, &sz = sizes] { std::size_t t = 0; for (auto z : sz) t += z; return t; }();
  int on = 0, changes = 0;
  bool last = false;
  for (int f = 0; f < 1000; ++f) {
    const auto d = detect(v, key.first, s, f);
    const Detection* det = of(d, key.second);
    ASSERT_TRUE(det);
    const bool now = det->mask.area() < total;
    on += now;
    if (f > 0) changes += now != last;
    last = now;
  }
  expect_rate(on, 1000, 1000 / 5.0, 0.4, "partial masks held over 5 frames");
  // Expected changes per frame: 1/5 block boundaries x 2 p (1 - p) = 0.096;
  // drawn i.i.d. it would be 0.48.
  EXPECT_NEAR(changes / 999.0, 0.096, 0.04);
}

// Carriers (and objects) whose masks leave out their units.
TEST(FrontEndModes, UnitHolesMatchTheSetting) {
  const Views& v = kitchen();
  DetectorSettings s = DetectorSettings::clean();
  s.unit_holes = 0.3;
  double trials = 0, holes = 0;
  for (int seed = 0; seed < 6; ++seed)
    for (std::size_t f = 0; f < v.rb.size(); ++f) {
      const auto d = detect(v, f, s, static_cast<int>(f), 300 + static_cast<std::uint64_t>(seed));
      const auto& ids = v.rb[f].instance;
      for (std::size_t k = 0; k < d.detections.size(); ++k) {
        const int i = d.source[k];
        if (i < 0 || v.infos[static_cast<std::size_t>(i)].role == Role::Unit) continue;
        int unit_pixels = 0, covered = 0;  // pixels of units below i
        for (int y = 0; y < ids.height; ++y)
          for (int x = 0; x < ids.width; ++x) {
            bool unit = false, below = false;
            for (int g = ids.at(x, y); g >= 0; g = v.infos[static_cast<std::size_t>(g)].kind == EdgeKind::Part ? v.infos[static_cast<std::size_t>(g)].parent : -1) {
              if (g == i) { below = true; break; }
              unit |= v.infos[static_cast<std::size_t>(g)].role == Role::Unit;
            }
            if (!below || !unit) continue;
            ++unit_pixels;
            covered += d.detections[k].mask.contains(x, y);
          }
        if (unit_pixels == 0) continue;
        trials += 1;
        holes += covered == 0;
        EXPECT_TRUE(covered == 0 || covered == unit_pixels);
      }
    }
  expect_rate(holes, trials, trials, 0.3, "unit holes");
}

// Segmenter rates grow at grazing views: a hand-made board (an object with a
// unit in it) whose depth is a plane tilted by 0 or 60 degrees.
TEST(FrontEndModes, SegmenterRatesGrowAtGrazingViewsAndForSmallMasks) {
  const int W = 80, H = 60;
  const std::vector<InstanceInfo> infos{{"cabinet", Role::Object, -1, EdgeKind::Part},
                                        {"knob", Role::Unit, 0, EdgeKind::Part}};
  auto rate = [&](double tilt_degrees, double grazing_gain, double small_gain) {
    Image<std::int32_t> ids(W, H, -1);
    DepthImage depth(W, H, 0.0f);
    const CameraIntrinsics k{W, H, 60, 60, 39.5, 29.5};
    const double t = std::tan(tilt_degrees * M_PI / 180.0);
    // A narrow board at the image centre: the rays to it are within 4 degrees
    // of the optical axis, so |cos| is the tilt's cosine within 0.05.
    for (int y = 10; y < 50; ++y)
      for (int x = 36; x < 44; ++x) {
        ids.at(x, y) = x >= 38 && x < 42 && y >= 28 && y < 32 ? 1 : 0;
        // z (1 - t (x - cx) / fx) = z0: a plane whose normal is tilted about the y axis.
        depth.at(x, y) = static_cast<float>(2.0 / (1.0 - t * (x - k.cx) / k.fx));
      }
    DetectorSettings s = DetectorSettings::clean();
    s.unit_holes = 0.2;
    s.mask_grazing_gain = grazing_gain;
    s.mask_small_gain = small_gain;
    s.small_area = 1.0 / 15;  // exp(-area / small_area) = exp(-1): the board covers 1/15 of the image
    double holes = 0;
    const int n = 3000;
    for (int seed = 0; seed < n; ++seed) {
      DetectorInput in{&ids, &depth, &infos, Eigen::Matrix4d::Identity(), &k, 1, seed};
      const auto d = simulate_detections(in, s, static_cast<std::uint64_t>(seed));
      const Detection* board = of(d, 0);
      holes += board && !board->mask.contains(40, 30);
    }
    return holes / n;
  };
  const double sd = std::sqrt(0.25 * 0.75 / 3000);
  EXPECT_NEAR(rate(0, 1.0, 0), 0.2, 4 * sd);                       // frontal: |cos| = 1
  EXPECT_NEAR(rate(60, 1.0, 0), 0.2 * (1 + (1 - 0.5)), 4 * sd + 0.01);  // |cos| = 0.5 +- 0.05 at 60 degrees
  EXPECT_NEAR(rate(0, 0, 1.0), 0.2 * (1 + std::exp(-1.0)), 4 * sd);      // area / small_area = 1
}

// Labels: one of the instance's labels held over blocks of label_frames
// frames, at the set rates, and per-frame flicker on top.
TEST(FrontEndModes, LabelRatesMatchTheSettingsAndPersist) {
  const Views& v = kitchen();
  DetectorSettings s = DetectorSettings::clean();
  s.label_frames = 6;
  s.label_confusion = 0.1;
  s.label_hypernym = 0.2;
  s.synonym_prob = 0.3;
  double n = 0, conf = 0, hyper = 0, syn = 0, changes = 0, pairs = 0;
  std::map<int, std::string> last;
  const int frames = 600;
  for (int f = 0; f < frames; ++f) {
    const auto d = detect(v, 5, s, f);
    std::map<int, std::string> now;
    for (std::size_t k = 0; k < d.detections.size(); ++k) {
      const int i = d.source[k];
      const LabelInfo& li = label_info(v.infos[static_cast<std::size_t>(i)].label);
      if (li.confusions.empty() || hypernym_of(li.canonical).empty() || li.synonyms.size() < 2) continue;
      const std::string& l = d.detections[k].label;
      now[i] = l;
      n += 1;
      conf += std::find(li.confusions.begin(), li.confusions.end(), l) != li.confusions.end();
      hyper += l == hypernym_of(li.canonical);
      syn += l != li.canonical && std::find(li.synonyms.begin(), li.synonyms.end(), l) != li.synonyms.end();
      if (last.count(i)) {
        pairs += 1;
        changes += last[i] != l;
      }
    }
    last = now;
  }
  const double blocks = n / 6;
  expect_rate(conf, n, blocks, 0.1, "confusions");
  expect_rate(hyper, n, blocks, 0.2, "hypernyms");
  expect_rate(syn, n, blocks, 0.3, "synonyms");
  // Drawn anew at 1 in 6 frames; two draws differ with probability
  // 1 - (0.4^2 + 0.2^2 + ...) >= 0.6, so about 0.1-0.13 change per frame
  // (drawn i.i.d. per frame: > 0.6).
  EXPECT_GT(changes / pairs, 0.05);
  EXPECT_LT(changes / pairs, 0.17);
  // Flicker: per frame, another label of the set.
  s = DetectorSettings::clean();
  s.label_frames = 100000;  // one block: the canonical label, but for flicker
  s.label_flicker = 0.15;
  double m = 0, flick = 0;
  for (int f = 0; f < 100; ++f) {
    const auto d = detect(v, 5, s, f);
    for (std::size_t k = 0; k < d.detections.size(); ++k) {
      const auto& info = v.infos[static_cast<std::size_t>(d.source[k])];
      if (label_info(info.label).synonyms.size() < 2) continue;
      m += 1;
      flick += d.detections[k].label != info.label;
    }
  }
  expect_rate(flick, m, m, 0.15, "label flicker");
}

// A part reported as an object from some viewing directions: held over bins
// of view_degrees, not drawn per frame; and the junction flips likewise.
TEST(FrontEndModes, PartObjectConfusionIsViewDependentAndPersists) {
  const Views& v = kitchen(120);
  DetectorSettings s = DetectorSettings::clean();
  s.part_object_confusion = 0.3;
  s.view_degrees = 20;
  double n = 0, as_object = 0, pairs = 0, changes = 0;
  std::set<int> switched;
  for (int seq = 0; seq < 12; ++seq) {
    std::map<int, bool> last;
    for (std::size_t f = 0; f < v.rb.size(); ++f) {
      const auto d = detect(v, f, s, static_cast<int>(f), 500 + static_cast<std::uint64_t>(seq));
      std::map<int, bool> now;
      for (std::size_t k = 0; k < d.detections.size(); ++k) {
        const int i = d.source[k];
        if (i < 0) continue;
        const auto& info = v.infos[static_cast<std::size_t>(i)];
        if (info.role != Role::Carrier) continue;
        const bool obj = d.detections[k].role == Role::Object;
        now[i] = obj;
        n += 1;
        as_object += obj;
        if (last.count(i)) {
          pairs += 1;
          changes += last[i] != obj;
          if (last[i] != obj) switched.insert(i);
        }
      }
      last = now;
    }
  }
  // The azimuth to a part changes by a few degrees a frame: few bins per sequence.
  expect_rate(as_object, n, 150, 0.3, "parts seen as objects");
  EXPECT_LT(changes / pairs, 0.1) << "i.i.d. per frame would be 0.42";
  EXPECT_FALSE(switched.empty()) << "the state depends on the view";
}

// Object <- unit-of-a-carrier (grandparent) scores carry information.
TEST(FrontEndModes, GrandparentScoresAreInformative) {
  const Views& v = kitchen();
  const DetectorSettings s = DetectorSettings::profile("realistic");
  double gp = 0, gp_n = 0, other = 0, other_n = 0;
  for (std::size_t f = 0; f < v.rb.size(); ++f) {
    const auto d = detect(v, f, s, static_cast<int>(f));
    std::map<std::string, std::size_t> index;
    for (std::size_t k = 0; k < d.detections.size(); ++k) index[d.detections[k].id] = k;
    for (const EdgeScore& e : d.edge_scores) {
      const std::size_t c = index[e.child_id], p = index[e.parent_id];
      const int ci = d.source[c], pi = d.source[p];
      if (ci < 0 || pi < 0 || d.merged_with[c] >= 0 || d.merged_with[p] >= 0) continue;
      const int parent = v.infos[static_cast<std::size_t>(ci)].parent;
      if (parent == pi) continue;
      if (parent >= 0 && v.infos[static_cast<std::size_t>(parent)].parent == pi && v.infos[static_cast<std::size_t>(ci)].role == Role::Unit) {
        gp += e.score;
        gp_n += 1;
      } else {
        other += e.score;
        other_n += 1;
      }
    }
  }
  ASSERT_GT(gp_n, 100);
  // Junction flips swap true and false scores only; N(0.7, 0.1) clamped to [0.02, 0.98].
  EXPECT_NEAR(gp / gp_n, 0.7, 0.03);
  EXPECT_LT(other / other_n, 0.35);
}

// Persistent false positives: a phantom with one label over a block of
// fp_frames frames, sitting on the same piece of its instance from view to view.
TEST(FrontEndModes, PersistentFalsePositivesMatchTheSettingAndPersist) {
  const Views& v = kitchen();
  DetectorSettings s = DetectorSettings::clean();
  s.fp_persistent = 0.05;
  s.fp_frames = 8;
  double visible = 0, phantoms = 0, kept = 0, on = 0;
  std::map<int, std::string> last;
  for (int f = 0; f < 800; ++f) {
    const std::size_t view = static_cast<std::size_t>(f / 20) % v.rb.size();  // the view changes every 20 frames
    const auto d = detect(v, view, s, f);
    visible += static_cast<double>(d.visible.size());
    std::map<int, std::string> now;
    for (std::size_t k = 0; k < d.detections.size(); ++k) {
      if (d.phantom_of[k] < 0) continue;
      EXPECT_EQ(d.source[k], -1);
      EXPECT_NE(d.detections[k].label, v.infos[static_cast<std::size_t>(d.phantom_of[k])].label);
      now[d.phantom_of[k]] = d.detections[k].label;
      phantoms += 1;
    }
    for (const auto& [i, label] : last) {
      if (!std::count(d.visible.begin(), d.visible.end(), i)) continue;
      on += 1;
      kept += now.count(i) && now[i] == label;
    }
    last = now;
  }
  // Some phantoms are dropped for too few pixels; the rest is the setting.
  expect_rate(phantoms, visible, visible / 8, 0.05, "persistent false positives");
  // A phantom on at frame f is there at f + 1 with its label unless a block
  // ends (1 in 8) and the next block draws none: >= 7/8.
  ASSERT_GT(on, 100);
  EXPECT_GT(kept / on, 0.8);
}

}  // namespace
}  // namespace fsg::sim
