#include "ingest/sequence/sequence_writer.h"

#include "ingest/sequence/detections_json.h"
#include "ingest/sequence/image_io.h"
#include "ingest/sequence/layouts.h"
#include "ingest/sequence/safe_path.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace fsg {

namespace fs = std::filesystem;

Image<std::uint16_t> depth_to_raw(const DepthImage& depth, double depth_scale) {
  Image<std::uint16_t> raw(depth.width, depth.height, 0);
  for (std::size_t k = 0; k < depth.pixels.size(); ++k) {
    const double v = std::round(static_cast<double>(depth.pixels[k]) * depth_scale);
    if (std::isfinite(v) && v >= 1.0 && v <= 65535.0) raw.pixels[k] = static_cast<std::uint16_t>(v);
  }
  return raw;
}

SequenceWriter::SequenceWriter(std::string folder, SequenceInfo info) : folder_(std::move(folder)), info_(std::move(info)) {
  for (const char* sub : {"rgb", "depth", "detections"}) fs::create_directories(fs::path(folder_) / sub);
}

void SequenceWriter::set_colour_jpeg(int quality) {
  if (quality < 1 || quality > 100) throw std::runtime_error("JPEG quality " + std::to_string(quality) + " is not 1-100");
  jpeg_quality_ = quality;
}

void SequenceWriter::write_frame(const Frame& f) {
  if (f.frame_id.empty() || f.frame_id.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") !=
                                std::string::npos || f.frame_id.front() == '.')
    throw std::runtime_error("frame id \"" + f.frame_id + "\" is not a plain file name");
  for (const Written& w : frames_)
    if (w.id == f.frame_id) throw std::runtime_error("frame id \"" + f.frame_id + "\" written twice");
  const int w = info_.intrinsics.width, h = info_.intrinsics.height;
  if (f.depth.width != w || f.depth.height != h || f.rgb.width != w || f.rgb.height != h)
    throw std::runtime_error("frame " + f.frame_id + ": images must be " + std::to_string(w) + "x" + std::to_string(h));
  const std::string rgb = "rgb/" + f.frame_id + (jpeg_quality_ ? ".jpg" : ".png");
  if (jpeg_quality_)
    write_rgb_jpeg(join_path(folder_, rgb), f.rgb, jpeg_quality_);
  else
    write_rgb_png(join_path(folder_, rgb), f.rgb);
  write_u16_png(join_path(folder_, "depth/" + f.frame_id + ".png"), depth_to_raw(f.depth, info_.depth_scale));
  std::ofstream out(join_path(folder_, "detections/" + f.frame_id + ".json"), std::ios::binary);
  out << write_detections_json(f.frame_id, {f.detections, f.edge_scores}, w, h);
  if (!out) throw std::runtime_error("cannot write the detections of frame " + f.frame_id);
  frames_.push_back({f.frame_id, rgb, f.timestamp, f.camera_to_world});
}

void SequenceWriter::keep_frame(const std::string& id, const std::string& rgb, double timestamp,
                                const Eigen::Matrix4d& camera_to_world) {
  for (const Written& w : frames_)
    if (w.id == id) throw std::runtime_error("frame id \"" + id + "\" listed twice");
  frames_.push_back({id, rgb, timestamp, camera_to_world});
}

void SequenceWriter::finish() {
  using nlohmann::json;
  const CameraIntrinsics& k = info_.intrinsics;
  json frames = json::array();
  for (const Written& w : frames_) {
    json pose = json::array();
    for (int r = 0; r < 4; ++r) pose.push_back({w.pose(r, 0), w.pose(r, 1), w.pose(r, 2), w.pose(r, 3)});
    frames.push_back({{"id", w.id},
                      {"rgb", w.rgb},
                      {"depth", "depth/" + w.id + ".png"},
                      {"detections", "detections/" + w.id + ".json"},
                      {"timestamp", w.timestamp},
                      {"camera_to_world", pose}});
  }
  json doc = {{"format", kSequenceFormatName},
              {"version", kSequenceFormatVersion},
              {"name", info_.name},
              {"intrinsics", {{"width", k.width}, {"height", k.height}, {"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy}}},
              {"depth_scale", info_.depth_scale},
              {"up", {info_.up.x(), info_.up.y(), info_.up.z()}},
              {"frames", frames}};
  if (!ground_truth_.empty()) doc["ground_truth"] = ground_truth_;
  if (!interactability_.empty()) doc["interactability"] = interactability_;
  std::ofstream out(join_path(folder_, kManifestFile), std::ios::binary);
  out << doc.dump(1) << "\n";
  if (!out) throw std::runtime_error("cannot write " + join_path(folder_, kManifestFile));
}

}  // namespace fsg
