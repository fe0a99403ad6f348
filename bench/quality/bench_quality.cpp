// bench_quality: the full method and its three ablations on a noisy suite,
// printed as the paper's ablation tables (node recall O/C/U/table-top/overall,
// triplet recall hierarchical/table-top/overall) plus ingest speed. The
// baseline of the ratio column is the full method in the same process.
//
// The suite is bench/quality/noisy_suite.h (rendered box kitchens with the
// front-end failure modes the paper targets); label similarity J is the
// engine's token similarity, label matching in the evaluation is exact.
#include "bench/quality/evaluate.h"
#include "engine/mapper.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>

using namespace fsg;
using namespace fsg::quality;

int main(int argc, char** argv) {
  const int scenes = argc > 1 ? std::max(1, std::atoi(argv[1])) : 6;
  const int frames = argc > 2 ? std::max(2, std::atoi(argv[2])) : 30;
  const int seeds = argc > 3 ? std::max(1, std::atoi(argv[3])) : 2;
  NoiseModel noise;
  noise.clean = std::getenv("FSG_QUALITY_CLEAN") != nullptr;
  std::printf("bench_quality: %d scenes x %d seeds, %d frames each at 320x240, %s detections\n", scenes, seeds, frames,
              noise.clean ? "clean" : "noisy");
  std::vector<SuiteScene> suite;
  for (int s = 0; s < seeds; ++s)
    for (int i = 0; i < scenes; ++i) suite.push_back(make_scene(i, static_cast<std::uint32_t>(s + 1), frames, noise));

  struct Variant {
    const char* name;
    Ablation ablation;
    VisibleCentroid centroid;
  };
  // The last row is the full method with the project's optional association
  // variant (distance to the node's visible points, docs/method.md).
  const Variant variants[] = {{"full", Ablation::None, VisibleCentroid::Never},
                              {"Assoc-OpenFG", Ablation::AssocOpenFG, VisibleCentroid::Never},
                              {"No-GO-Count", Ablation::NoGoCount, VisibleCentroid::Never},
                              {"2D-Hierarchy", Ablation::Hierarchy2D, VisibleCentroid::Never},
                              {"full+visible", Ablation::None, VisibleCentroid::Always}};
  std::printf("\n%-13s | %6s %6s %6s %9s %8s | %6s %9s %8s | %7s\n", "method", "O", "C", "U", "table-top", "overall",
              "hier.", "table-top", "overall", "frames/s");
  std::printf("--------------+--------------------------------------------+----------------------------+---------\n");
  double full_fps = 0;
  for (const Variant& v : variants) {
    const char* name = v.name;
    const Ablation ablation = v.ablation;
    const bool baseline = ablation == Ablation::None && v.centroid == VisibleCentroid::Never;
    EngineConfig c;
    c.ablation = ablation;
    c.association.visible_centroid = v.centroid;
    Recall total;
    std::size_t frames_done = 0;
    double seconds = 0;
    for (const SuiteScene& sc : suite) {
      Mapper m(c, InteractabilityMap::default_map(), suite_camera());
      const auto t0 = std::chrono::steady_clock::now();
      for (const Frame& f : sc.frames) m.process(f);
      const SceneGraph g = m.graph(false, true);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      frames_done += sc.frames.size();
      total += evaluate(sc, g.nodes, g.edges, m.interactability());
      if (std::getenv("FSG_QUALITY_VERBOSE") && baseline)
        for (const Node& n : g.nodes)
          if (n.role == Role::Carrier)
            std::fprintf(stderr, "%s node %lld %s obs %lld frames %lld-%lld box x %.2f..%.2f z %.2f..%.2f\n",
                         sc.name.c_str(), static_cast<long long>(n.id), n.label.c_str(),
                         static_cast<long long>(n.observation_count), static_cast<long long>(n.first_frame),
                         static_cast<long long>(n.last_frame), n.box.min.x(), n.box.max.x(), n.box.min.z(),
                         n.box.max.z());
    }
    const double fps = double(frames_done) / seconds;
    if (baseline) full_fps = fps;
    std::printf("%-13s | %6.1f %6.1f %6.1f %9.1f %8.1f | %6.1f %9.1f %8.1f | %7.0f (%.2fx)\n", name,
                total.objects.pct(), total.carriers.pct(), total.units.pct(), total.tabletop_nodes.pct(),
                total.nodes.pct(), total.hierarchical.pct(), total.tabletop_triplets.pct(), total.triplets.pct(), fps,
                fps / full_fps);
    if (baseline)
      std::printf("%-13s | GT: %d nodes, %d triplets (%d hierarchical, %d table-top)\n", "", total.nodes.total,
                  total.triplets.total, total.hierarchical.total, total.tabletop_triplets.total);
  }
  return 0;
}
