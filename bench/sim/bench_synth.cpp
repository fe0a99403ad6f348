// Simulator speed. Baseline: brute-force ray casting (every primitive per
// pixel) of the same views in the same process; then the BVH renderer with 1
// and 2 threads, and the full `fsg synth` pipeline (render, depth noise,
// detector simulator, PNG and JSON writing) in frames per second.
#include "ingest/sim/detector_sim.h"
#include "ingest/sim/raycast.h"
#include "ingest/sim/scenes.h"
#include "ingest/sim/synth.h"
#include "ingest/sim/trajectory.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

using namespace fsg;
using namespace fsg::sim;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Depth of the nearest hit, testing every primitive.
std::size_t brute_force(const SimScene& s, const CameraIntrinsics& k, const Eigen::Matrix4d& pose) {
  std::size_t hits = 0;
  const Eigen::Matrix3d r = pose.topLeftCorner<3, 3>();
  const Eigen::Vector3d o = pose.topRightCorner<3, 1>();
  for (int y = 0; y < k.height; ++y)
    for (int x = 0; x < k.width; ++x) {
      const Eigen::Vector3d d = r * Eigen::Vector3d((x - k.cx) / k.fx, (y - k.cy) / k.fy, 1.0);
      double best = 1e3;
      bool any = false;
      for (const Primitive& p : s.primitives) {
        Hit h;
        if (intersect_primitive(p, o, d, 1e-6, best, h)) best = h.t, any = true;
      }
      hits += any;
    }
  return hits;
}

// Frames per second of `method` over `views`; counts the views it rendered.
template <class F>
double fps(const std::vector<Eigen::Matrix4d>& views, std::size_t& rendered, std::size_t& sink, F&& method) {
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& p : views) sink += method(p), ++rendered;
  return static_cast<double>(views.size()) / seconds_since(t0);
}

}  // namespace

// bench_synth [--quick]   (--quick: 160x120, one view, no full pipeline; for the smoke test)
int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  // The same views for every method (brute force is slow: a few views only).
  const int frames = quick ? 1 : 3;
  const CameraIntrinsics k = quick ? CameraIntrinsics{160, 120, 131.25, 131.25, 79.5, 59.5}
                                   : CameraIntrinsics{640, 480, 525, 525, 319.5, 239.5};
  std::printf("fsg synth benchmark: %d views per scene at %dx%d\n\n", frames, k.width, k.height);
  std::printf("%-9s %6s %12s %12s %12s %12s\n", "scene", "prims", "brute fps", "bvh fps", "bvh x2 fps", "bvh/brute");
  std::size_t views_brute = 0, views_bvh = 0, views_bvh2 = 0;
  for (const std::string& kind : scene_kinds()) {
    const SimScene scene = make_scene(kind, 1);
    const Bvh bvh(scene.primitives);
    const auto poses = trajectory(scene.keyframes, frames);
    std::size_t sink = 0;
    const double brute = fps(poses, views_brute, sink, [&](const Eigen::Matrix4d& p) { return brute_force(scene, k, p); });
    const double one =
        fps(poses, views_bvh, sink, [&](const Eigen::Matrix4d& p) { return render(scene, bvh, k, p, 1, 1).depth.pixels.size(); });
    const double two =
        fps(poses, views_bvh2, sink, [&](const Eigen::Matrix4d& p) { return render(scene, bvh, k, p, 1, 2).depth.pixels.size(); });
    std::printf("%-9s %6zu %12.2f %12.2f %12.2f %11.1fx   (%zu)\n", kind.c_str(), scene.primitives.size(), brute, one, two,
                one / brute, sink % 10);
  }
  std::printf("views rendered: brute %zu, bvh %zu, bvh x2 %zu\n", views_brute, views_bvh, views_bvh2);
  if (views_brute != views_bvh || views_bvh != views_bvh2) return 1;  // an unfair comparison measures nothing
  if (quick) return 0;
  std::printf("\nfull pipeline (fsg synth: render + depth noise + detector + files), 1 thread:\n");
  const auto dir = std::filesystem::temp_directory_path() / "fsg-bench-synth";
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{320, 240}}) {
    for (const std::string& kind : scene_kinds()) {
      SynthOptions o;
      o.kind = kind;
      o.seed = 1;
      o.frames = 10;
      o.width = w;
      o.height = h;
      const SynthReport r = synthesize(dir.string(), o);
      std::printf("  %-9s %dx%d: %6.2f frames/s (render only %6.2f frames/s, %zu detections)\n", kind.c_str(), w, h,
                  r.frames / r.total_seconds, r.frames / r.render_seconds, r.detections);
    }
  }
  std::filesystem::remove_all(dir);
  return 0;
}
