// Reader of the project's own layout (docs/sequence-format.md).
#include "ingest/sequence/detections_json.h"
#include "ingest/sequence/image_io.h"
#include "ingest/sequence/layouts.h"
#include "ingest/sequence/pose_check.h"
#include "ingest/sequence/safe_path.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace fsg {
namespace {

using nlohmann::json;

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
  FsgSequenceReader(const std::string& folder, const ReadOptions& options) : SequenceReader(folder, options) {
    manifest_ = join_path(folder_, kManifestFile);
    std::ifstream in(manifest_, std::ios::binary);
    if (!in) fail("(file)", "cannot be read");
    std::ostringstream ss;
    ss << in.rdbuf();
    json doc;
    try {
      doc = json::parse(ss.str());
    } catch (const json::parse_error& e) {
      fail("(document)", std::string("not valid JSON: ") + e.what());
    }
    if (!doc.is_object()) fail("(document)", "expected a JSON object");
    if (doc.value("format", std::string()) != kSequenceFormatName)
      fail("format", std::string("expected \"") + kSequenceFormatName + "\"");
    if (!doc.contains("version") || !doc["version"].is_number_integer()) fail("version", "expected an integer");
    info_.format = kSequenceFormatName;
    info_.format_version = doc["version"].get<int>();
    if (info_.format_version < 1 || info_.format_version > kSequenceFormatVersion)
      fail("version", std::to_string(info_.format_version) + " is not supported (this reader reads version " +
                          std::to_string(kSequenceFormatVersion) + ")");
    info_.name = doc.contains("name") ? text(doc["name"], "name")
                                      : std::filesystem::path(folder_).lexically_normal().filename().string();
    if (info_.name.empty()) info_.name = std::filesystem::path(folder_).lexically_normal().parent_path().filename().string();
    read_intrinsics(member(doc, "intrinsics", ""));
    info_.depth_scale = number(member(doc, "depth_scale", ""), "depth_scale");
    if (info_.depth_scale <= 0) fail("depth_scale", "must be positive");
    if (doc.contains("up")) {
      info_.up = vec3(doc["up"], "up");
    } else if (doc.contains("gravity")) {
      info_.up = -vec3(doc["gravity"], "gravity");
    } else {
      fail("up", "missing (give \"up\" or \"gravity\")");
    }
    if (info_.up.norm() < 1e-9) fail("up", "is the zero vector");
    info_.up.normalize();
    if (doc.contains("ground_truth")) ground_truth_path_ = companion(doc["ground_truth"], "ground_truth");
    if (doc.contains("interactability")) interactability_path_ = companion(doc["interactability"], "interactability");
    const json& frames = member(doc, "frames", "");
    if (!frames.is_array()) fail("frames", "expected an array");
    std::set<std::string> ids;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      Entry e = entry(frames[i], i);
      if (e.problem.empty() && !ids.insert(e.id).second)
        e.problem = manifest_ + ": frame " + e.id + ": frames[" + std::to_string(i) + "].id: duplicate frame id";
      entries_.push_back(std::move(e));
    }
    info_.frame_count = entries_.size();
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
    const int w = info_.intrinsics.width, h = info_.intrinsics.height;
    auto frame_fail = [&](const std::string& field, const std::string& what) -> void {
      throw SequenceError(manifest_ + ": frame " + e.id + ": " + field + ": " + what);
    };
    auto size_text = [](int a, int b) { return std::to_string(a) + "x" + std::to_string(b); };
    // Depth: 16-bit single channel of the intrinsics' size.
    Image<std::uint16_t> raw;
    try {
      raw = read_u16_file(join_path(folder_, e.depth));
    } catch (const std::runtime_error& ex) {
      frame_fail("depth", "\"" + e.depth + "\" " + ex.what());
    }
    if (raw.width != w || raw.height != h)
      frame_fail("depth", "\"" + e.depth + "\" is " + size_text(raw.width, raw.height) + ", expected " + size_text(w, h));
    f.depth = depth_from_raw(raw, info_.depth_scale, 0);
    const std::string rgb_path = join_path(folder_, e.rgb);
    if (options_.read_rgb) {
      try {
        f.rgb = read_rgb_file(rgb_path);
      } catch (const std::runtime_error& ex) {
        frame_fail("rgb", "\"" + e.rgb + "\" " + ex.what());
      }
      if (f.rgb.width != w || f.rgb.height != h)
        frame_fail("rgb", "\"" + e.rgb + "\" is " + size_text(f.rgb.width, f.rgb.height) + ", expected " + size_text(w, h));
    } else if (!std::filesystem::is_regular_file(rgb_path)) {
      frame_fail("rgb", "\"" + e.rgb + "\" is missing");
    }
    if (!e.detections.empty()) {
      DetectionsContext where{join_path(folder_, e.detections), e.id, w, h, folder_};
      FrameDetections d = read_detections_file(where);
      f.detections = std::move(d.detections);
      f.edge_scores = std::move(d.edge_scores);
    }
    return f;
  }

 private:
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw SequenceError(manifest_ + ": " + field + ": " + what);
  }
  const json& member(const json& j, const char* key, const std::string& prefix) const {
    if (!j.is_object() || !j.contains(key)) fail(prefix + key, "missing");
    return j[key];
  }
  double number(const json& j, const std::string& field) const {
    if (!j.is_number() || !std::isfinite(j.get<double>())) fail(field, "expected a finite number");
    return j.get<double>();
  }
  std::string text(const json& j, const std::string& field) const {
    if (!j.is_string()) fail(field, "expected a string");
    return j.get<std::string>();
  }
  Eigen::Vector3d vec3(const json& j, const std::string& field) const {
    if (!j.is_array() || j.size() != 3) fail(field, "expected [x, y, z]");
    return {number(j[0], field + "[0]"), number(j[1], field + "[1]"), number(j[2], field + "[2]")};
  }
  std::string companion(const json& j, const std::string& field) const {
    const std::string rel = text(j, field);
    if (const std::string why = unsafe_path_reason(rel); !why.empty()) fail(field, "path \"" + rel + "\" " + why);
    const std::string full = join_path(folder_, rel);
    if (!std::filesystem::is_regular_file(full)) fail(field, "\"" + rel + "\" is missing");
    return full;
  }
  void read_intrinsics(const json& j) {
    CameraIntrinsics& k = info_.intrinsics;
    const json& wj = member(j, "width", "intrinsics.");
    const json& hj = member(j, "height", "intrinsics.");
    if (!wj.is_number_integer() || wj.get<long long>() <= 0 || wj.get<long long>() > 100000)
      fail("intrinsics.width", "expected a positive integer");
    if (!hj.is_number_integer() || hj.get<long long>() <= 0 || hj.get<long long>() > 100000)
      fail("intrinsics.height", "expected a positive integer");
    k.width = wj.get<int>();
    k.height = hj.get<int>();
    k.fx = number(member(j, "fx", "intrinsics."), "intrinsics.fx");
    k.fy = number(member(j, "fy", "intrinsics."), "intrinsics.fy");
    k.cx = number(member(j, "cx", "intrinsics."), "intrinsics.cx");
    k.cy = number(member(j, "cy", "intrinsics."), "intrinsics.cy");
    if (k.fx <= 0) fail("intrinsics.fx", "must be positive");
    if (k.fy <= 0) fail("intrinsics.fy", "must be positive");
  }

  // Parses one frame entry; problems are kept in the entry, not thrown.
  Entry entry(const json& j, std::size_t i) const {
    Entry e;
    const std::string at = "frames[" + std::to_string(i) + "]";
    e.id = "#" + std::to_string(i);
    auto problem = [&](const std::string& field, const std::string& what) {
      if (e.problem.empty()) e.problem = manifest_ + ": frame " + e.id + ": " + at + field + ": " + what;
    };
    if (!j.is_object()) {
      problem("", "expected an object");
      return e;
    }
    if (!j.contains("id") || !j["id"].is_string() || j["id"].get<std::string>().empty()) {
      problem(".id", "expected a non-empty string");
      return e;
    }
    e.id = j["id"].get<std::string>();
    auto path = [&](const char* key, bool required) -> std::string {
      if (!j.contains(key) || j[key].is_null()) {
        if (required) problem(std::string(".") + key, "missing");
        return {};
      }
      if (!j[key].is_string()) {
        problem(std::string(".") + key, "expected a path");
        return {};
      }
      const std::string rel = j[key].get<std::string>();
      if (const std::string why = unsafe_path_reason(rel); !why.empty())
        problem(std::string(".") + key, "path \"" + rel + "\" " + why);
      return rel;
    };
    e.rgb = path("rgb", true);
    e.depth = path("depth", true);
    e.detections = path("detections", false);
    if (!j.contains("timestamp") || !j["timestamp"].is_number() || !std::isfinite(j["timestamp"].get<double>()))
      problem(".timestamp", "expected a finite number (seconds)");
    else
      e.timestamp = j["timestamp"].get<double>();
    const json* pose = j.contains("camera_to_world") ? &j["camera_to_world"] : nullptr;
    bool shape_ok = pose && pose->is_array() && pose->size() == 4;
    for (std::size_t r = 0; shape_ok && r < 4; ++r) shape_ok = (*pose)[r].is_array() && (*pose)[r].size() == 4;
    if (!shape_ok) {
      problem(".camera_to_world", "expected 4 rows of 4 numbers");
      return e;
    }
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        const json& v = (*pose)[r][c];
        // JSON has no NaN/inf literal; null (nlohmann writes non-finite as null) counts as non-finite.
        e.pose(r, c) = v.is_number() ? v.get<double>() : std::nan("");
      }
    if (const std::string why = pose_problem(e.pose); !why.empty()) problem(".camera_to_world", why);
    return e;
  }

  std::string manifest_;
  std::vector<Entry> entries_;
};

}  // namespace

std::unique_ptr<SequenceReader> open_fsg_sequence(const std::string& folder, const ReadOptions& options) {
  return std::make_unique<FsgSequenceReader>(folder, options);
}

}  // namespace fsg
