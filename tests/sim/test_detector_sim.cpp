// The detector simulator: clean output is exact; each noise knob acts at its rate.
#include "ingest/sim/detector_sim.h"
#include "ingest/sim/raycast.h"
#include "ingest/sim/scenes.h"
#include "ingest/sim/trajectory.h"
#include "ingest/sim/vocabulary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

namespace fsg::sim {
namespace {

struct View {
  RenderBuffers rb;
  Eigen::Matrix4d pose;
};

struct Fixture {
  SimScene scene;
  std::vector<InstanceInfo> infos;
  std::vector<View> views;
};

const Fixture& kitchen_views() {
  static const Fixture f = [] {
    Fixture x;
    x.scene = make_kitchen(5);
    x.infos = instance_infos(x.scene);
    const Bvh bvh(x.scene.primitives);
    const CameraIntrinsics k{200, 150, 164, 164, 99.5, 74.5};
    for (const auto& pose : trajectory(x.scene.keyframes, 8)) x.views.push_back({render(x.scene, bvh, k, pose, 1, 2), pose});
    return x;
  }();
  return f;
}

SimulatedDetections detect(const View& v, const DetectorSettings& s, std::uint64_t seed) {
  const auto& f = kitchen_views();
  return simulate_detections({&v.rb.instance, &v.rb.depth, &f.infos, v.pose}, s, seed);
}

TEST(DetectorSim, CleanGivesExactMasksAndBoxes) {
  const auto& f = kitchen_views();
  const auto clean = DetectorSettings::clean();
  for (const View& v : f.views) {
    const SimulatedDetections d = detect(v, clean, 3);
    ASSERT_EQ(d.detections.size(), d.visible.size());  // nothing missed, merged or invented
    for (std::size_t k = 0; k < d.detections.size(); ++k) {
      const Detection& det = d.detections[k];
      const int inst = d.source[k];
      ASSERT_GE(inst, 0);
      const auto subtree = f.scene.part_subtree(inst);
      const std::set<int> members(subtree.begin(), subtree.end());
      int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
      std::size_t area = 0;
      for (int y = 0; y < v.rb.instance.height; ++y)
        for (int x = 0; x < v.rb.instance.width; ++x) {
          const bool in = members.count(v.rb.instance.at(x, y)) > 0;
          ASSERT_EQ(det.mask.contains(x, y), in) << det.label << " at " << x << "," << y;
          if (in) {
            ++area;
            x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
          }
        }
      EXPECT_EQ(det.mask.area(), area);
      EXPECT_EQ(det.box, Eigen::Vector4d(x0, y0, x1 + 1, y1 + 1));
      EXPECT_EQ(det.label, f.infos[static_cast<std::size_t>(inst)].label);
      EXPECT_EQ(det.role, f.infos[static_cast<std::size_t>(inst)].role);
      EXPECT_EQ(det.score, 1.0);
    }
    // Clean edge scores: 0.95 for true pairs, 0.5 for grandparents, 0.05 otherwise.
    std::map<std::string, int> source;
    for (std::size_t k = 0; k < d.detections.size(); ++k) source[d.detections[k].id] = d.source[k];
    for (const EdgeScore& e : d.edge_scores) {
      const int c = source[e.child_id], p = source[e.parent_id];
      const int gp = f.infos[static_cast<std::size_t>(c)].parent;
      const double expect = gp == p ? 0.95 : (gp >= 0 && f.infos[static_cast<std::size_t>(gp)].parent == p) ? 0.5 : 0.05;
      EXPECT_EQ(e.score, expect) << e.parent_id << " <- " << e.child_id;
    }
  }
}

// Runs the simulator over all views with many seeds and returns the detections.
std::vector<SimulatedDetections> many(const DetectorSettings& s, int seeds) {
  std::vector<SimulatedDetections> out;
  const auto& views = kitchen_views().views;
  for (int seed = 0; seed < seeds; ++seed)
    for (std::size_t v = 0; v < views.size(); ++v)  // one seed per frame, as fsg synth does
      out.push_back(detect(views[v], s, 1000 + 100 * static_cast<std::uint64_t>(seed) + v));
  return out;
}

// |observed - p| within 4 binomial standard deviations.
void expect_rate(double hits, double trials, double p, const char* what) {
  ASSERT_GT(trials, 200) << what;
  const double sd = std::sqrt(p * (1 - p) / trials);
  EXPECT_NEAR(hits / trials, p, 4 * sd + 1e-9) << what << " (" << hits << " / " << trials << ")";
}

TEST(DetectorSim, MissRateMatchesTheSetting) {
  DetectorSettings s = DetectorSettings::clean();
  s.miss_base = 0.3;
  double visible = 0, detected = 0;
  for (const auto& d : many(s, 6)) {
    visible += static_cast<double>(d.visible.size());
    detected += static_cast<double>(d.detections.size());
  }
  expect_rate(visible - detected, visible, 0.3, "miss rate");
}

TEST(DetectorSim, SmallInstancesAreMissedMore) {
  DetectorSettings s = DetectorSettings::clean();
  s.miss_small = 0.8;
  s.small_area = 0.002;
  const auto& f = kitchen_views();
  double small_seen = 0, small_hit = 0, large_seen = 0, large_hit = 0;
  for (int seed = 0; seed < 6; ++seed)
    for (const View& v : f.views) {
      const auto d = detect(v, s, static_cast<std::uint64_t>(seed));
      std::set<int> hit(d.source.begin(), d.source.end());
      std::map<int, int> area;
      for (int p : v.rb.instance.pixels)
        for (int g = p; g >= 0; g = f.infos[static_cast<std::size_t>(g)].kind == EdgeKind::Part ? f.infos[static_cast<std::size_t>(g)].parent : -1)
          ++area[g];
      for (int i : d.visible) {
        const bool small = area[i] < 0.001 * v.rb.instance.width * v.rb.instance.height;
        if (small) {
          small_seen += 1;
          small_hit += static_cast<double>(hit.count(i));
        } else {
          large_seen += 1;
          large_hit += static_cast<double>(hit.count(i));
        }
      }
    }
  ASSERT_GT(small_seen, 50);
  ASSERT_GT(large_seen, 50);
  EXPECT_LT(small_hit / small_seen, 0.75);  // p_miss >= 0.8 * exp(-0.5)
  EXPECT_GT(large_hit / large_seen, 0.85);
}

TEST(DetectorSim, RoleSynonymAndFalsePositiveRatesMatchTheSettings) {
  DetectorSettings s = DetectorSettings::clean();
  s.role_wrong = 0.2;
  s.synonym_prob = 0.4;
  s.fp_per_frame = 1.5;
  double dets = 0, wrong = 0, with_synonyms = 0, synonyms = 0, frames = 0, fps = 0;
  const auto& f = kitchen_views();
  for (const auto& d : many(s, 6)) {
    frames += 1;
    for (std::size_t k = 0; k < d.detections.size(); ++k) {
      if (d.source[k] < 0) {
        fps += 1;
        continue;
      }
      const InstanceInfo& info = f.infos[static_cast<std::size_t>(d.source[k])];
      dets += 1;
      wrong += d.detections[k].role != info.role;
      if (label_info(info.label).synonyms.size() > 1) {
        with_synonyms += 1;
        synonyms += d.detections[k].label != info.label;
      }
    }
  }
  expect_rate(wrong, dets, 0.2, "wrong roles");
  expect_rate(synonyms, with_synonyms, 0.4, "synonyms");
  // Poisson mean 1.5 per frame (a few fall under min_pixels and are dropped).
  EXPECT_NEAR(fps / frames, 1.5, 4 * std::sqrt(1.5 / frames) + 0.1);
}

TEST(DetectorSim, MergesJoinAdjacentSameLabelSiblings) {
  DetectorSettings s = DetectorSettings::clean();
  s.merge_prob = 1.0;
  const auto& f = kitchen_views();
  int merges = 0;
  for (const View& v : f.views) {
    const auto d = detect(v, s, 1);
    for (std::size_t k = 0; k < d.detections.size(); ++k) {
      if (d.merged_with[k] < 0) continue;
      ++merges;
      const InstanceInfo& a = f.infos[static_cast<std::size_t>(d.source[k])];
      const InstanceInfo& b = f.infos[static_cast<std::size_t>(d.merged_with[k])];
      EXPECT_EQ(a.label, b.label);
      EXPECT_EQ(a.parent, b.parent);
      // The merged mask covers both instances' pixels.
      for (int y = 0; y < v.rb.instance.height; ++y)
        for (int x = 0; x < v.rb.instance.width; ++x)
          if (v.rb.instance.at(x, y) == d.merged_with[k]) {
            ASSERT_TRUE(d.detections[k].mask.contains(x, y));
          }
    }
  }
  EXPECT_GT(merges, 3);  // drawers of a stack, bottles side by side
}

TEST(DetectorSim, NoisyOutputIsValidAndSeeded) {
  const DetectorSettings s;  // the defaults
  const View& v = kitchen_views().views[2];
  const auto a = detect(v, s, 77), b = detect(v, s, 77), c = detect(v, s, 78);
  ASSERT_EQ(a.detections.size(), b.detections.size());
  for (std::size_t k = 0; k < a.detections.size(); ++k) {
    EXPECT_EQ(a.detections[k].mask, b.detections[k].mask);
    EXPECT_EQ(a.detections[k].box, b.detections[k].box);
  }
  bool differs = a.detections.size() != c.detections.size();
  for (std::size_t k = 0; !differs && k < a.detections.size(); ++k) differs = !(a.detections[k].mask == c.detections[k].mask);
  EXPECT_TRUE(differs);
  double true_sum = 0, true_n = 0, false_sum = 0, false_n = 0;
  for (const auto& d : many(s, 2)) {
    std::map<std::string, std::size_t> index;
    for (std::size_t k = 0; k < d.detections.size(); ++k) {
      const Detection& det = d.detections[k];
      index[det.id] = k;
      EXPECT_GT(det.score, 0.0);
      EXPECT_LE(det.score, 1.0);
      EXPECT_GT(det.mask.area(), 0u);
      for (int y = det.mask.y0; y < det.mask.y0 + det.mask.height; ++y)
        for (int x = det.mask.x0; x < det.mask.x0 + det.mask.width; ++x)
          if (det.mask.contains(x, y)) {
            ASSERT_TRUE(x >= std::floor(det.box[0]) && x < std::ceil(det.box[2]));
          }
    }
    for (const EdgeScore& e : d.edge_scores) {
      EXPECT_GT(e.score, 0.0);
      EXPECT_LT(e.score, 1.0);
      const int c = d.source[index[e.child_id]], p = d.source[index[e.parent_id]];
      const bool truth = c >= 0 && p >= 0 && kitchen_views().infos[static_cast<std::size_t>(c)].parent == p;
      if (truth) {
        true_sum += e.score;
        true_n += 1;
      } else {
        false_sum += e.score;
        false_n += 1;
      }
    }
  }
  ASSERT_GT(true_n, 20);
  ASSERT_GT(false_n, 20);
  EXPECT_GT(true_sum / true_n, 0.7);   // edge_true_mean 0.85, less the junction flips
  EXPECT_LT(false_sum / false_n, 0.45);
}

TEST(DetectorSim, SettingsByName) {
  DetectorSettings s;
  s.set("miss_base", 0.5);
  EXPECT_EQ(s.miss_base, 0.5);
  EXPECT_THROW(s.set("miss_rate", 0.1), std::invalid_argument);
  EXPECT_THROW(s.set("box_jitter", -1), std::invalid_argument);
  EXPECT_NE(s.to_json().find("\"miss_base\":0.5"), std::string::npos);
}

}  // namespace
}  // namespace fsg::sim
