// Reader of the project's own layout (docs/sequence-format.md).
#include "engine/pose_check.h"
#include "ingest/sequence/detections_json.h"
#include "ingest/sequence/image_decode.h"
#include "ingest/sequence/image_io.h"
#include "ingest/sequence/layouts.h"
#include "ingest/sequence/safe_path.h"
#include "io/file.h"
#include "io/json_reader.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>

namespace fsg {
namespace {

using io::Value;

// One manifest frame entry. A broken entry keeps its problem, so that only
// that frame fails (and can be skipped), not the whole sequence.
struct Entry {
  std::string id;
  std::string rgb, depth, detections;  // relative paths ("" detections: none)
  Eigen::Matrix4d pose{Eigen::Matrix4d::Identity()};
  double timestamp{0.0};
  std::string problem;  // full message, "" when fine
};

class FsgSequenceReader final : public SequenceReader {
 public:
  // `text`: the manifest's content when given, else read from the folder.
  FsgSequenceReader(const std::string& folder, const ReadOptions& options, const std::string* text)
      : SequenceReader(folder, options) {
    manifest_ = join_path(folder_, kManifestFile);
    try {
      read_manifest(text);
    } catch (const io::InputError& e) {
      throw SequenceError(e.what());
    }
  }

  const std::string& frame_id(std::size_t i) const override { return entries_.at(i).id; }

  Frame read_frame(std::size_t i) const override {
    if (i >= entries_.size())
      throw SequenceError(manifest_ + ": frame index " + std::to_string(i) + " is out of range (" +
                          std::to_string(entries_.size()) + " frames)");
    const Entry& e = entries_[i];
    if (!e.problem.empty()) throw SequenceError(e.problem);
    Frame f;
    f.index = static_cast<FrameIndex>(i);
    f.frame_id = e.id;
    f.timestamp = e.timestamp;
    f.camera_to_world = e.pose;
    const ImageSize size{info_.intrinsics.width, info_.intrinsics.height};
    auto frame_fail = [&](const std::string& field, const std::string& what) -> void {
      throw SequenceError(manifest_ + ": frame " + e.id + ": " + field + ": " + what);
    };
    // Depth: 16-bit single channel of the intrinsics' size.
    Image<std::uint16_t> raw;
    try {
      raw = read_u16_file(inside_folder(folder_, e.depth), size);
    } catch (const std::runtime_error& ex) {
      frame_fail("depth", "\"" + e.depth + "\" " + ex.what());
    }
    f.depth = depth_from_raw(raw, info_.depth_scale, 0);
    try {
      const std::string rgb_path = inside_folder(folder_, e.rgb);
      if (options_.read_rgb) f.rgb = read_rgb_file(rgb_path, size);
      else if (const std::string why = not_a_file_reason(rgb_path); !why.empty()) throw std::runtime_error(why);
    } catch (const std::runtime_error& ex) {
      frame_fail("rgb", "\"" + e.rgb + "\" " + ex.what());
    }
    if (!e.detections.empty()) {
      std::string path;
      try {
        path = inside_folder(folder_, e.detections);
      } catch (const std::runtime_error& ex) {
        frame_fail("detections", "\"" + e.detections + "\" " + ex.what());
      }
      DetectionsContext where{path, e.id, size.width, size.height, folder_};
      FrameDetections d = read_detections_file(where);
      f.detections = std::move(d.detections);
      f.edge_scores = std::move(d.edge_scores);
    }
    return f;
  }

 private:
  void read_manifest(const std::string* given) {
    std::string text;
    if (given) {
      text = *given;
    } else {
      try {
        text = io::read_file(inside_folder(folder_, kManifestFile));
      } catch (const std::runtime_error& e) {
        throw SequenceError(manifest_ + ": (file): cannot be read: " + e.what());
      }
    }
    const io::Document doc = io::Document::parse(text, manifest_);
    const Value root = doc.root();
    if (!root.is_object()) root.fail("expected a JSON object");
    if (!root.has("format") || !root.at("format").is_string() || root.at("format").text() != kSequenceFormatName)
      (root.has("format") ? root.at("format") : root).fail(std::string("expected \"") + kSequenceFormatName + "\"");
    info_.format = kSequenceFormatName;
    const Value version = root.at("version");
    info_.format_version = static_cast<int>(version.integer(std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
    if (info_.format_version < 1 || info_.format_version > kSequenceFormatVersion)
      version.fail(std::to_string(info_.format_version) + " is not supported (this reader reads version " +
                   std::to_string(kSequenceFormatVersion) + ")");
    // An empty name is refused here, as ingest refuses it: validate must not say OK.
    info_.name = root.get("name") ? root.at("name").nonempty_text() : sequence_folder_name(folder_);
    read_intrinsics(root.at("intrinsics"));
    const Value scale = root.at("depth_scale");
    info_.depth_scale = scale.number();
    if (const std::string why = depth_scale_problem(info_.depth_scale); !why.empty()) scale.fail(why);
    if (auto up = root.get("up")) {
      info_.up = up->vec3();
      if (info_.up.norm() < 1e-9) up->fail("is the zero vector");
    } else if (auto g = root.get("gravity")) {
      info_.up = -g->vec3();
      if (info_.up.norm() < 1e-9) g->fail("is the zero vector");
    } else {
      throw SequenceError(manifest_ + ": up: missing (give \"up\" or \"gravity\")");
    }
    info_.up.normalize();
    if (auto v = root.get("ground_truth")) ground_truth_path_ = companion(*v);
    if (auto v = root.get("interactability")) {
      // Read now, as ingest will: validate reports a broken map, and ingest
      // fails on it before anything is written.
      interactability_ = read_interactability_file(companion(*v));
    }
    const Value frames = root.at("frames");
    frames.array();
    std::set<std::string> ids;
    std::optional<Entry> previous;  // the last good entry: timestamps never go back
    for (std::size_t i = 0; i < frames.size(); ++i) {
      Entry e = entry(frames[i].raw(), i);
      if (e.problem.empty() && !ids.insert(e.id).second)
        e.problem = manifest_ + ": frame " + e.id + ": frames[" + std::to_string(i) + "].id: duplicate frame id";
      if (e.problem.empty() && previous && e.timestamp < previous->timestamp)
        e.problem = manifest_ + ": frame " + e.id + ": frames[" + std::to_string(i) + "].timestamp: " +
                    io::format_number(e.timestamp) + " s is before frame " + previous->id + "'s " +
                    io::format_number(previous->timestamp) + " s (frames are in temporal order)";
      entries_.push_back(std::move(e));
      if (entries_.back().problem.empty()) previous = entries_.back();
    }
    info_.frame_count = entries_.size();
  }

  std::string companion(const Value& v) const {
    const std::string rel = v.text();
    if (const std::string why = unsafe_path_reason(rel); !why.empty()) v.fail("path \"" + rel + "\" " + why);
    std::string full;
    try {
      full = inside_folder(folder_, rel);
    } catch (const std::runtime_error& e) {
      v.fail("\"" + rel + "\" " + e.what());
    }
    if (const std::string why = not_a_file_reason(full); !why.empty()) v.fail("\"" + rel + "\" " + why);
    return full;
  }

  void read_intrinsics(const Value& j) {
    CameraIntrinsics& k = info_.intrinsics;
    k.width = static_cast<int>(j.at("width").integer(1, 100000));
    k.height = static_cast<int>(j.at("height").integer(1, 100000));
    if (std::int64_t(k.width) * k.height > kMaxImagePixels)
      j.fail(std::to_string(k.width) + "x" + std::to_string(k.height) + " is more than the " +
             std::to_string(kMaxImagePixels) + " pixels fsg reads");
    k.fx = j.at("fx").number();
    k.fy = j.at("fy").number();
    k.cx = j.at("cx").number();
    k.cy = j.at("cy").number();
    if (const auto why = intrinsics_problem(k)) j.at(why->key.c_str()).fail(why->what);
  }

  // Parses one frame entry; problems are kept in the entry, not thrown.
  Entry entry(const nlohmann::json& raw, std::size_t i) const {
    Entry e;
    const std::string at = "frames[" + std::to_string(i) + "]";
    e.id = "#" + std::to_string(i);
    const std::string unnamed = manifest_ + ": frame " + e.id;
    try {
      const Value first(raw, unnamed, at);
      first.object();
      e.id = first.at("id").nonempty_text();
    } catch (const io::InputError& ex) {
      e.problem = ex.what();
      return e;
    }
    const std::string source = manifest_ + ": frame " + e.id;
    const Value j(raw, source, at);
    try {
      auto path = [&](const char* key, bool required) -> std::string {
        auto v = j.get(key);
        if (!v) {
          if (required) (void)j.at(key);  // "missing"
          return {};
        }
        if (!v->is_string()) v->fail("expected a path");
        const std::string rel = v->text();
        if (const std::string why = unsafe_path_reason(rel); !why.empty()) v->fail("path \"" + rel + "\" " + why);
        return rel;
      };
      e.rgb = path("rgb", true);
      e.depth = path("depth", true);
      e.detections = path("detections", false);
      const Value ts = j.at("timestamp");
      if (!ts.is_number()) ts.fail("expected a finite number (seconds)");
      e.timestamp = ts.number();
      const Value pose = j.at("camera_to_world");
      bool shape_ok = pose.is_array() && pose.size() == 4;
      for (std::size_t r = 0; shape_ok && r < 4; ++r) shape_ok = pose[r].is_array() && pose[r].size() == 4;
      if (!shape_ok) pose.fail("expected 4 rows of 4 numbers");
      for (std::size_t r = 0; r < 4; ++r)
        for (std::size_t c = 0; c < 4; ++c) {
          const nlohmann::json& v = pose[r][c].raw();
          // JSON has no NaN/inf literal; null (nlohmann writes non-finite as null) counts as non-finite.
          e.pose(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = v.is_number() ? v.get<double>() : std::nan("");
        }
      if (const std::string why = pose_problem(e.pose); !why.empty()) pose.fail(why);
    } catch (const io::InputError& ex) {
      e.problem = ex.what();
    }
    return e;
  }

  std::string manifest_;
  std::vector<Entry> entries_;
};

}  // namespace

std::unique_ptr<SequenceReader> open_fsg_sequence(const std::string& folder, const ReadOptions& options) {
  return std::make_unique<FsgSequenceReader>(folder, options, nullptr);
}

std::unique_ptr<SequenceReader> open_fsg_sequence_text(const std::string& folder, const std::string& manifest,
                                                        const ReadOptions& options) {
  return std::make_unique<FsgSequenceReader>(folder, options, &manifest);
}

}  // namespace fsg
