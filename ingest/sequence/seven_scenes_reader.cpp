// Reader of the 7-Scenes / 3DMatch layout (see docs/sequence-format.md).
#include "ingest/sequence/colour_registration.h"
#include "ingest/sequence/detections_json.h"
#include "ingest/sequence/image_io.h"
#include "ingest/sequence/layouts.h"
#include "engine/pose_check.h"
#include "ingest/sequence/safe_path.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace fsg {
namespace {

namespace fs = std::filesystem;

// Reads whitespace-separated numbers; `count` of them or throws.
std::vector<double> read_numbers(const std::string& path, std::size_t count, const std::string& where) {
  std::ifstream in(path);
  if (!in) throw SequenceError(path + ": " + where + ": file is missing or unreadable");
  std::vector<double> v;
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0')
      throw SequenceError(path + ": " + where + ": \"" + tok + "\" is not a number");
    v.push_back(x);
  }
  if (v.size() != count)
    throw SequenceError(path + ": " + where + ": expected " + std::to_string(count) + " numbers, found " +
                        std::to_string(v.size()));
  return v;
}

struct SevenScenesFrame {
  std::string id;     // "frame-000120"
  std::string stem;   // path without the ".pose.txt"-style suffix, relative to the folder
  long number{0};
};

class SevenScenesReader final : public SequenceReader {
 public:
  SevenScenesReader(const std::string& folder, const ReadOptions& options) : SequenceReader(folder, options) {
    info_.format = "7scenes";
    info_.format_version = 1;
    info_.name = sequence_folder_name(folder_);
    info_.depth_scale = 1000.0;  // millimetres
    const std::string kpath = join_path(folder_, "camera-intrinsics.txt");
    const auto k = read_numbers(resolved("camera-intrinsics.txt", "intrinsics"), 9, "intrinsics");
    info_.intrinsics.fx = k[0];
    info_.intrinsics.fy = k[4];
    info_.intrinsics.cx = k[2];
    info_.intrinsics.cy = k[5];
    const std::string gpath = join_path(folder_, "gravity-direction.txt");
    if (fs::exists(gpath)) {
      const auto g = read_numbers(resolved("gravity-direction.txt", "gravity"), 3, "gravity");
      const Eigen::Vector3d gv(g[0], g[1], g[2]);
      if (!gv.allFinite() || gv.norm() < 1e-9) throw SequenceError(gpath + ": gravity: not a direction");
      info_.up = -gv.normalized();
    } else {
      // No gravity: 7-Scenes' world is the first camera, whose y axis points down.
      info_.up = Eigen::Vector3d(0, -1, 0);
    }
    // Frames live in frames/ (as in the RedKitchen subset) or in the folder itself.
    const bool sub = fs::is_directory(fs::path(folder_) / "frames");
    const fs::path dir = sub ? fs::path(folder_) / "frames" : fs::path(folder_);
    static const std::regex pose_name(R"((frame-(\d+))\.pose\.txt)");
    for (const auto& entry : fs::directory_iterator(dir)) {
      std::smatch m;
      const std::string name = entry.path().filename().string();
      if (!std::regex_match(name, m, pose_name)) continue;
      frames_.push_back({m[1].str(), sub ? "frames/" + m[1].str() : m[1].str(), std::stol(m[2].str())});
    }
    std::sort(frames_.begin(), frames_.end(), [](const auto& a, const auto& b) { return a.number < b.number; });
    if (frames_.empty()) throw SequenceError(dir.string() + ": no frame-XXXXXX.pose.txt files (7-Scenes layout)");
    info_.frame_count = frames_.size();
    // Image size: from the first frame's depth image.
    const std::string first_depth = join_path(folder_, frames_.front().stem + ".depth.png");
    try {
      ImageFileInfo fi;
      (void)read_u16_file(inside_folder(folder_, frames_.front().stem + ".depth.png"), {}, &fi);
      info_.intrinsics.width = fi.width;
      info_.intrinsics.height = fi.height;
    } catch (const std::runtime_error& e) {
      throw SequenceError(first_depth + ": frame " + frames_.front().id + ": depth: " + e.what());
    }
    // Checked once the image size is known (the principal point must lie in it).
    if (const auto why = intrinsics_problem(info_.intrinsics))
      throw SequenceError(kpath + ": intrinsics: " + why->key + ": " + why->what);
  }

  const std::string& frame_id(std::size_t i) const override { return frames_.at(i).id; }

  Frame read_frame(std::size_t i) const override {
    if (i >= frames_.size())
      throw SequenceError(folder_ + ": frame index " + std::to_string(i) + " is out of range (" +
                          std::to_string(frames_.size()) + " frames)");
    const SevenScenesFrame& sf = frames_[i];
    Frame f;
    f.index = static_cast<FrameIndex>(i);
    f.frame_id = sf.id;
    f.timestamp = static_cast<double>(sf.number) / kFramesPerSecond;
    const std::string pose_path = join_path(folder_, sf.stem + ".pose.txt");
    const auto p = read_numbers(file(sf, ".pose.txt", "pose"), 16, "frame " + sf.id + ": pose");
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) f.camera_to_world(r, c) = p[static_cast<std::size_t>(r * 4 + c)];
    if (const std::string why = pose_problem(f.camera_to_world); !why.empty())
      throw SequenceError(pose_path + ": frame " + sf.id + ": pose: " + why);
    const int w = info_.intrinsics.width, h = info_.intrinsics.height;
    auto size_text = [](int a, int b) { return std::to_string(a) + "x" + std::to_string(b); };
    const std::string depth_path = join_path(folder_, sf.stem + ".depth.png");
    Image<std::uint16_t> raw;
    try {
      raw = read_u16_file(file(sf, ".depth.png", "depth"), {w, h});
    } catch (const std::runtime_error& e) {
      throw SequenceError(depth_path + ": frame " + sf.id + ": depth: " + e.what());
    }
    f.depth = depth_from_raw(raw, info_.depth_scale, 65535);  // 7-Scenes marks "no reading" as 65535 too
    std::string colour = ".color.png";
    if (!fs::exists(join_path(folder_, sf.stem + colour))) colour = ".color.jpg";
    const std::string colour_path = join_path(folder_, sf.stem + colour);
    if (options_.read_rgb) {
      RgbImage raw_rgb;
      try {
        raw_rgb = read_rgb_file(file(sf, colour, "rgb"));
      } catch (const std::runtime_error& e) {
        throw SequenceError(colour_path + ": frame " + sf.id + ": rgb: " + e.what());
      }
      f.rgb = options_.register_colour ? register_kinect_colour(raw_rgb, f.depth, info_.intrinsics) : std::move(raw_rgb);
      if (f.rgb.width != w || f.rgb.height != h)
        throw SequenceError(colour_path + ": frame " + sf.id + ": rgb: is " + size_text(f.rgb.width, f.rgb.height) +
                            ", expected " + size_text(w, h));
    } else if (!fs::exists(file(sf, colour, "rgb"))) {
      throw SequenceError(colour_path + ": frame " + sf.id + ": rgb: is missing");
    }
    if (!options_.detections_folder.empty()) {
      std::string dpath = join_path(options_.detections_folder, sf.id + ".json");
      if (fs::exists(dpath)) {
        try {
          dpath = inside_folder(options_.detections_folder, sf.id + ".json");
        } catch (const std::runtime_error& e) {
          throw SequenceError(dpath + ": frame " + sf.id + ": detections: " + e.what());
        }
        FrameDetections d = read_detections_file({dpath, sf.id, w, h, options_.detections_folder});
        f.detections = std::move(d.detections);
        f.edge_scores = std::move(d.edge_scores);
      }
    }
    return f;
  }

 private:
  // A file of the folder, with links resolved inside it.
  std::string resolved(const std::string& rel, const std::string& field) const {
    try {
      return inside_folder(folder_, rel);
    } catch (const std::runtime_error& e) {
      throw SequenceError(join_path(folder_, rel) + ": " + field + ": " + e.what());
    }
  }
  std::string file(const SevenScenesFrame& sf, const std::string& suffix, const char* field) const {
    return resolved(sf.stem + suffix, "frame " + sf.id + ": " + field);
  }

  static constexpr double kFramesPerSecond = 30.0;  // Kinect v1 frame rate of 7-Scenes
  std::vector<SevenScenesFrame> frames_;
};

}  // namespace

std::unique_ptr<SequenceReader> open_seven_scenes(const std::string& folder, const ReadOptions& options) {
  return std::make_unique<SevenScenesReader>(folder, options);
}

}  // namespace fsg
