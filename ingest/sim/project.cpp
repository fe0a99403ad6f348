#include "ingest/sim/project.h"

#include "ingest/sequence/image_decode.h"
#include "ingest/sequence/image_io.h"
#include "ingest/sequence/sequence_reader.h"
#include "ingest/sequence/sequence_writer.h"
#include "ingest/sim/detector_sim.h"
#include "ingest/sim/rng.h"
#include "storage/interchange/graph_json.h"
#include "storage/scene_frame.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fsg::sim {

Image<std::int32_t> project_instances(const Annotations& a, const DepthImage& depth, const CameraIntrinsics& k,
                                      const Eigen::Matrix4d& pose, double margin) {
  Image<std::int32_t> ids(depth.width, depth.height, -1);
  std::vector<double> volume;
  std::vector<Box3> bounds;
  for (const AnnotatedBox& b : a.boxes) {
    volume.push_back(b.box.half_extents.prod());
    Box3 bb = b.aabb();
    bb.min.array() -= margin;
    bb.max.array() += margin;
    bounds.push_back(bb);
  }
  const Eigen::Matrix3d r = pose.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = pose.topRightCorner<3, 1>();
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      const double z = depth.at(x, y);
      if (z <= 0) continue;
      const Eigen::Vector3d p = r * Eigen::Vector3d((x - k.cx) / k.fx * z, (y - k.cy) / k.fy * z, z) + t;
      int best = -1;
      for (std::size_t i = 0; i < a.boxes.size(); ++i) {
        if (!bounds[i].contains(p) || !a.boxes[i].contains(p, margin)) continue;
        if (best < 0 || volume[i] < volume[static_cast<std::size_t>(best)]) best = static_cast<int>(i);
      }
      ids.at(x, y) = best;
    }
  return ids;
}

namespace {

// The IJG quality of a 7-Scenes sequence's first JPEG colour file
// (frame-*.color.jpg, in the folder or its frames/), 0 when its colour is not
// JPEG: the colour `fsg synth project` writes is then JPEG at that quality,
// not a PNG several times larger holding the same JPEG artefacts.
int source_jpeg_quality(const std::string& sequence) {
  namespace fs = std::filesystem;
  std::string first;
  for (const fs::path& dir : {fs::path(sequence), fs::path(sequence) / "frames"}) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      const std::string suffix = ".color.jpg";
      if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0 &&
          (first.empty() || e.path().string() < first))
        first = e.path().string();
    }
    if (!first.empty()) break;
  }
  if (first.empty()) return 0;
  std::ifstream in(first, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return jpeg_quality(bytes.str());
}

}  // namespace

RgbImage detection_overlay(const Frame& f) {
  RgbImage out = f.rgb.empty() ? RgbImage(f.depth.width, f.depth.height, Rgb{0, 0, 0}) : f.rgb;
  static const Rgb palette[] = {{255, 60, 60}, {60, 220, 60}, {70, 110, 255}, {255, 220, 40}, {240, 70, 240},
                                {40, 230, 230}, {255, 150, 40}, {160, 90, 255}};
  // Larger masks first, so small units stay visible on top of their parents.
  std::vector<std::size_t> order(f.detections.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return f.detections[a].mask.area() > f.detections[b].mask.area(); });
  for (std::size_t i : order) {
    const Detection& d = f.detections[i];
    const Rgb c = palette[i % 8];
    for (int y = d.mask.y0; y < d.mask.y0 + d.mask.height; ++y)
      for (int x = d.mask.x0; x < d.mask.x0 + d.mask.width; ++x) {
        if (!d.mask.contains(x, y) || x < 0 || y < 0 || x >= out.width || y >= out.height) continue;
        Rgb& p = out.at(x, y);
        for (int ch = 0; ch < 3; ++ch)
          p[static_cast<std::size_t>(ch)] = static_cast<std::uint8_t>((p[static_cast<std::size_t>(ch)] + c[static_cast<std::size_t>(ch)]) / 2);
      }
    const int x0 = static_cast<int>(d.box[0]), y0 = static_cast<int>(d.box[1]);
    const int x1 = std::min(out.width - 1, static_cast<int>(d.box[2]) - 1), y1 = std::min(out.height - 1, static_cast<int>(d.box[3]) - 1);
    for (int x = x0; x <= x1; ++x) out.at(x, y0) = out.at(x, y1) = c;
    for (int y = y0; y <= y1; ++y) out.at(x0, y) = out.at(x1, y) = c;
  }
  return out;
}

ProjectReport project_annotations(const std::string& sequence, const std::string& annotations_path,
                                  const std::string& out, const ProjectOptions& o) {
  const Annotations ann = read_annotations(annotations_path);
  const auto reader = SequenceReader::open(sequence);
  const SequenceInfo& in_info = reader->info();
  std::vector<InstanceInfo> infos;
  for (const AnnotatedBox& b : ann.boxes)
    infos.push_back({b.label, b.role, b.parent.empty() ? -1 : ann.index_of(b.parent), b.kind});
  SequenceInfo info = in_info;
  info.name = ann.scene;
  SequenceWriter writer(out, info);
  ProjectReport report;
  report.colour_jpeg_quality = source_jpeg_quality(sequence);
  if (report.colour_jpeg_quality) writer.set_colour_jpeg(report.colour_jpeg_quality);
  report.boxes = ann.boxes.size();
  bool overlay_written = false;
  const std::size_t step = static_cast<std::size_t>(std::max(1, o.every));
  const std::size_t total = (in_info.frame_count + step - 1) / step;
  for (std::size_t i = 0; i < in_info.frame_count; i += static_cast<std::size_t>(std::max(1, o.every))) {
    Frame f = reader->read_frame(i);
    const Image<std::int32_t> ids = project_instances(ann, f.depth, in_info.intrinsics, f.camera_to_world, o.margin);
    DetectorInput din{&ids, &f.depth, &infos, f.camera_to_world, &in_info.intrinsics, o.seed, static_cast<int>(i)};
    SimulatedDetections sim = simulate_detections(din, o.detector, mix64(o.seed, i + 1));
    f.detections = std::move(sim.detections);
    f.edge_scores = std::move(sim.edge_scores);
    report.detections += f.detections.size();
    if (!o.overlay_path.empty() && f.frame_id == o.overlay_frame) {
      write_rgb_png(o.overlay_path, detection_overlay(f));
      overlay_written = true;
    }
    writer.write_frame(f);
    ++report.frames;
    if (o.progress) o.progress(report.frames, total, report.detections);
  }
  if (!o.overlay_path.empty() && !overlay_written)
    throw std::runtime_error("--overlay-frame " + o.overlay_frame + ": no such frame in " + sequence);
  {
    std::ofstream g(out + "/gt.json", std::ios::binary);
    // In the gravity-aligned scene frame ingest will store the sequence in,
    // so a scene and its ground truth compare in one frame.
    SceneGraph truth = annotations_ground_truth(ann, in_info.up);
    align_to_gravity(truth);
    g << write_graph_json({truth}, true);
  }
  writer.set_ground_truth("gt.json");
  writer.finish();
  return report;
}

}  // namespace fsg::sim
