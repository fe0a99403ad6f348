#include "ingest/sim/synth.h"

#include "ingest/sequence/sequence_reader.h"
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

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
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

// One frame of a synthetic sequence: rendered, its depth noised and its
// detections simulated with seeds that depend only on the sequence seed and
// the frame index (so a frame added later is the frame synthesize would write).
struct FrameRenderer {
  const SimScene& scene;
  const Bvh& bvh;
  const SequenceInfo& info;
  const std::vector<InstanceInfo>& infos;
  const SynthOptions& o;

  Frame render(int f, const Eigen::Matrix4d& pose, SynthReport& report) const {
    using clock = std::chrono::steady_clock;
    const std::uint64_t frame_seed = mix64(o.seed, static_cast<std::uint64_t>(f) + 1);
    const auto r0 = clock::now();
    RenderBuffers rb = fsg::sim::render(scene, bvh, info.intrinsics, pose, mix64(frame_seed, 1), o.threads);
    report.render_seconds += std::chrono::duration<double>(clock::now() - r0).count();
    DetectorInput in{&rb.instance, &rb.depth, &infos, pose, &info.intrinsics, o.seed, f};
    SimulatedDetections sim = simulate_detections(in, o.detector, mix64(frame_seed, 2));
    Frame frame;
    frame.index = f;
    char id[16];
    std::snprintf(id, sizeof id, "%06d", f);
    frame.frame_id = id;
    frame.timestamp = f / 30.0;
    frame.camera_to_world = pose;
    frame.rgb = std::move(rb.rgb);
    frame.depth = apply_depth_noise(rb.depth, rb.incidence, o.depth, mix64(frame_seed, 3));
    frame.detections = std::move(sim.detections);
    frame.edge_scores = std::move(sim.edge_scores);
    report.detections += frame.detections.size();
    ++report.frames;
    return frame;
  }
};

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
  const FrameRenderer renderer{scene, bvh, info, infos, o};
  for (int f = 0; f < o.frames; ++f) {
    const Frame frame = renderer.render(f, poses[static_cast<std::size_t>(f)], report);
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
    nlohmann::json j = {{"kind", o.from_graph.empty() ? o.kind : "graph"},
                        {"profile", o.profile},
                        {"seed", o.seed},
                        {"frames", o.frames},
                        {"detector", nlohmann::json::parse(o.detector.to_json())},
                        {"depth_noise", o.depth.enabled},
                        {"focal_per_width", o.focal_per_width}};
    // The layout's path, so `fsg synth view` can render the same scene again.
    if (!o.from_graph.empty()) j["from_graph"] = std::filesystem::absolute(o.from_graph).string();
    s << j.dump() << "\n";
  }
  writer.set_ground_truth("gt.json");
  writer.finish();
  report.total_seconds = std::chrono::duration<double>(clock::now() - t0).count();
  return report;
}

namespace {

// sim.json's settings as SynthOptions (the frame count stays the original's).
SynthOptions options_of(const std::string& seq) {
  const std::string path = seq + "/sim.json";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read (is " + seq + " a folder `fsg synth` wrote?)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
    SynthOptions o;
    o.kind = j.at("kind").get<std::string>();
    if (o.kind == "graph") o.from_graph = j.at("from_graph").get<std::string>();
    o.seed = j.at("seed").get<std::uint64_t>();
    o.profile = j.value("profile", "v1");
    o.depth.enabled = j.at("depth_noise").get<bool>();
    o.focal_per_width = j.value("focal_per_width", o.focal_per_width);
    for (const auto& [name, value] : j.at("detector").items()) o.detector.set(name, value.get<double>());
    return o;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not the settings `fsg synth` writes (" + e.what() + ")");
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace

SynthReport render_views(const std::string& seq, const std::vector<CameraView>& views, int threads) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  if (views.empty()) throw std::runtime_error("no view to render");
  SynthOptions o = options_of(seq);
  o.threads = threads;
  ReadOptions read;
  read.read_rgb = false;
  const std::unique_ptr<SequenceReader> reader = SequenceReader::open(seq, read);
  SequenceInfo info = reader->info();
  const std::size_t existing = info.frame_count;
  // The manifest's frames stay as they are, listed first.
  nlohmann::json manifest;
  {
    std::ifstream m(seq + "/manifest.json", std::ios::binary);
    manifest = nlohmann::json::parse(m, nullptr, false);
  }
  if (manifest.is_discarded() || !manifest.contains("frames") || manifest["frames"].size() != existing)
    throw std::runtime_error(seq + "/manifest.json: cannot list its frames");
  const SimScene scene = o.from_graph.empty() ? make_scene(o.kind, o.seed) : scene_from_graph(read_layout(o.from_graph), o.seed);
  const Bvh bvh(scene.primitives);
  const std::vector<InstanceInfo> infos = instance_infos(scene);
  SequenceWriter writer(seq, info);
  for (const nlohmann::json& f : manifest["frames"]) {
    Eigen::Matrix4d pose;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) pose(r, c) = f.at("camera_to_world").at(r).at(c).get<double>();
    writer.keep_frame(f.at("id").get<std::string>(), f.at("rgb").get<std::string>(), f.at("timestamp").get<double>(), pose);
  }
  if (manifest.contains("ground_truth")) writer.set_ground_truth(manifest["ground_truth"].get<std::string>());
  const FrameRenderer renderer{scene, bvh, info, infos, o};
  SynthReport report;
  report.instances = scene.instances.size();
  for (std::size_t i = 0; i < views.size(); ++i) {
    const CameraView& v = views[i];
    if (!v.position.allFinite() || !v.look_at.allFinite() || (v.position - v.look_at).norm() < 1e-6)
      throw std::runtime_error("view " + std::to_string(i + 1) + ": needs a position apart from its look-at point");
    writer.write_frame(renderer.render(static_cast<int>(existing + i), look_at(v.position, v.look_at), report));
  }
  writer.finish();
  report.total_seconds = std::chrono::duration<double>(clock::now() - t0).count();
  return report;
}

std::vector<CameraView> sweep(const CameraView& view, int frames, double degrees) {
  if (frames <= 1) return {view};
  std::vector<CameraView> out;
  const Eigen::Vector3d offset = view.position - view.look_at;
  for (int i = 0; i < frames; ++i) {
    const double a = (-0.5 + static_cast<double>(i) / (frames - 1)) * degrees * 3.14159265358979323846 / 180.0;
    const Eigen::Vector3d turned(std::cos(a) * offset.x() - std::sin(a) * offset.y(),
                                 std::sin(a) * offset.x() + std::cos(a) * offset.y(), offset.z());
    out.push_back({view.look_at + turned, view.look_at});
  }
  return out;
}

}  // namespace fsg::sim
