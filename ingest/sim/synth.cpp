#include "ingest/sim/synth.h"

#include "ingest/sequence/sequence_writer.h"
#include "ingest/sequence/image_io.h"
#include "ingest/sim/detector_sim.h"
#include "ingest/sim/project.h"
#include "ingest/sim/raycast.h"
#include "ingest/sim/rng.h"
#include "ingest/sim/scenes.h"
#include "ingest/sim/trajectory.h"
#include "ingest/sim/scene_from_graph.h"
#include "storage/interchange/graph_json.h"
#include "storage/interchange/scenefun3d.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace fsg::sim {

std::vector<InstanceInfo> instance_infos(const SimScene& scene) {
  std::vector<InstanceInfo> v;
  for (const SimInstance& in : scene.instances) v.push_back({in.label, in.role, in.parent, in.kind});
  return v;
}

namespace {

// A real layout: an fsg-graph file (its one scene) or a SceneFun3D scene file.
SceneGraph read_layout(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("--from-graph " + path + ": cannot read");
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.find("\"fsg-graph\"") != std::string::npos) {
    std::vector<SceneGraph> graphs = read_graph_json_file(path);
    if (graphs.size() != 1) throw std::runtime_error("--from-graph " + path + ": expected one scene, found " + std::to_string(graphs.size()));
    return std::move(graphs.front());
  }
  return read_scenefun3d_file(path);
}

std::string scene_name_of(const std::string& path) {
  const SceneGraph g = read_layout(path);
  return g.scene.name.empty() ? "graph" : g.scene.name;
}

}  // namespace

std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> camera_keyframes(const SimScene& scene, const DetectorSettings& s) {
  auto keys = scene.keyframes;
  if (s.camera_distance > 0 && s.camera_distance != 1)
    for (auto& [position, target] : keys) position = target + s.camera_distance * (position - target);
  return keys;
}

SynthReport synthesize(const std::string& out, const SynthOptions& o) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  if (o.frames < 1 || o.frames > 100000) throw std::invalid_argument("--frames must be between 1 and 100000");
  if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
    throw std::invalid_argument("--width and --height must be between 16 and 8192");
  const SimScene scene = o.from_graph.empty() ? make_scene(o.kind, o.seed) : scene_from_graph(read_layout(o.from_graph), o.seed);
  const Bvh bvh(scene.primitives);
  const auto poses = trajectory(camera_keyframes(scene, o.detector), o.frames);
  const std::vector<InstanceInfo> infos = instance_infos(scene);

  SequenceInfo info;
  char name[64];
  std::snprintf(name, sizeof name, "-s%llu", static_cast<unsigned long long>(o.seed));
  info.name = (o.from_graph.empty() ? o.kind : scene_name_of(o.from_graph)) + name;
  info.format = "fsg-sequence";
  info.intrinsics = {o.width, o.height, o.width * o.focal_per_width, o.width * o.focal_per_width,
                     0.5 * (o.width - 1), 0.5 * (o.height - 1)};
  info.depth_scale = 1000.0;
  info.up = Eigen::Vector3d(0, 0, 1);
  SequenceWriter writer(out, info);
  SynthReport report;
  report.instances = scene.instances.size();
  for (int f = 0; f < o.frames; ++f) {
    const std::uint64_t frame_seed = mix64(o.seed, static_cast<std::uint64_t>(f) + 1);
    const auto r0 = clock::now();
    RenderBuffers rb = render(scene, bvh, info.intrinsics, poses[static_cast<std::size_t>(f)], mix64(frame_seed, 1), o.threads);
    report.render_seconds += std::chrono::duration<double>(clock::now() - r0).count();
    DetectorInput in{&rb.instance, &rb.depth, &infos, poses[static_cast<std::size_t>(f)], &info.intrinsics, o.seed, f};
    SimulatedDetections sim = simulate_detections(in, o.detector, mix64(frame_seed, 2));
    Frame frame;
    frame.index = f;
    char id[16];
    std::snprintf(id, sizeof id, "%06d", f);
    frame.frame_id = id;
    frame.timestamp = f / 30.0;
    frame.camera_to_world = poses[static_cast<std::size_t>(f)];
    frame.rgb = std::move(rb.rgb);
    frame.depth = apply_depth_noise(rb.depth, rb.incidence, o.depth, mix64(frame_seed, 3));
    frame.detections = std::move(sim.detections);
    frame.edge_scores = std::move(sim.edge_scores);
    report.detections += frame.detections.size();
    if (!o.overlay_path.empty() && frame.frame_id == o.overlay_frame) write_rgb_png(o.overlay_path, detection_overlay(frame));
    writer.write_frame(frame);
  }
  const SceneGraph gt = ground_truth(scene, info.name);
  {
    std::ofstream g(out + "/gt.json", std::ios::binary);
    g << write_graph_json({gt}, true);
    if (!g) throw std::runtime_error("cannot write " + out + "/gt.json");
  }
  {
    std::ofstream s(out + "/sim.json", std::ios::binary);
    s << "{\"kind\": \"" << (o.from_graph.empty() ? o.kind : "graph") << "\", \"profile\": \"" << o.profile << "\", \"seed\": " << o.seed << ", \"frames\": " << o.frames
      << ", \"detector\": " << o.detector.to_json() << ", \"depth_noise\": " << (o.depth.enabled ? "true" : "false")
      << "}\n";
  }
  writer.set_ground_truth("gt.json");
  writer.finish();
  report.frames = static_cast<std::size_t>(o.frames);
  report.total_seconds = std::chrono::duration<double>(clock::now() - t0).count();
  return report;
}

}  // namespace fsg::sim
