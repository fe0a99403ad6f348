#include "ingest/sequence/detections_json.h"

#include "ingest/sequence/image_io.h"
#include "ingest/sequence/mask_rle.h"
#include "ingest/sequence/safe_path.h"
#include "ingest/sequence/sequence_reader.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace fsg {

using nlohmann::json;

PixelWindow box_window(const Eigen::Vector4d& box) {
  PixelWindow w;
  w.x0 = static_cast<int>(std::floor(box[0]));
  w.y0 = static_cast<int>(std::floor(box[1]));
  w.width = static_cast<int>(std::ceil(box[2])) - w.x0;
  w.height = static_cast<int>(std::ceil(box[3])) - w.y0;
  return w;
}

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

class Parser {
 public:
  explicit Parser(const DetectionsContext& w) : w_(w) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw SequenceError(w_.file + ": frame " + w_.frame + ": " + field + ": " + what);
  }

  double number(const json& j, const std::string& field) const {
    if (!j.is_number()) fail(field, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(field, "is not finite");
    return v;
  }

  std::string text(const json& j, const std::string& field) const {
    if (!j.is_string()) fail(field, "expected a string");
    return j.get<std::string>();
  }

  FrameDetections parse(const std::string& text_in) const {
    json doc;
    try {
      doc = json::parse(text_in);
    } catch (const json::parse_error& e) {
      fail("(document)", std::string("not valid JSON: ") + e.what());
    }
    if (!doc.is_object()) fail("(document)", "expected a JSON object");
    if (doc.contains("format") && doc["format"] != kDetectionsFormatName)
      fail("format", "expected \"" + std::string(kDetectionsFormatName) + "\"");
    if (doc.contains("version")) {
      if (!doc["version"].is_number_integer()) fail("version", "expected an integer");
      const int v = doc["version"].get<int>();
      if (v < 1 || v > kDetectionsFormatVersion)
        fail("version", std::to_string(v) + " is not supported (this reader reads version " +
                            std::to_string(kDetectionsFormatVersion) + ")");
    }
    FrameDetections out;
    std::set<std::string> ids;
    if (doc.contains("detections")) {
      const json& list = doc["detections"];
      if (!list.is_array()) fail("detections", "expected an array");
      for (std::size_t i = 0; i < list.size(); ++i) {
        Detection d = detection(list[i], "detections[" + std::to_string(i) + "]");
        if (!ids.insert(d.id).second) fail("detections[" + std::to_string(i) + "].id", "duplicate id \"" + d.id + "\"");
        out.detections.push_back(std::move(d));
      }
    }
    if (doc.contains("edge_scores")) {
      const json& list = doc["edge_scores"];
      if (!list.is_array()) fail("edge_scores", "expected an array");
      std::set<std::pair<std::string, std::string>> pairs;
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string f = "edge_scores[" + std::to_string(i) + "]";
        const json& e = list[i];
        if (!e.is_object()) fail(f, "expected an object");
        EdgeScore s;
        for (const char* key : {"parent", "child", "score"})
          if (!e.contains(key)) fail(f, std::string("missing \"") + key + "\"");
        s.parent_id = id_text(e["parent"], f + ".parent");
        s.child_id = id_text(e["child"], f + ".child");
        s.score = number(e["score"], f + ".score");
        if (!ids.count(s.parent_id)) fail(f + ".parent", "\"" + s.parent_id + "\" is not a detection of this frame");
        if (!ids.count(s.child_id)) fail(f + ".child", "\"" + s.child_id + "\" is not a detection of this frame");
        if (s.parent_id == s.child_id) fail(f, "parent and child are the same detection");
        // Open interval: the engine takes log-odds of s_2D.
        if (!(s.score > 0.0 && s.score < 1.0)) fail(f + ".score", fmt(s.score) + " is outside (0, 1)");
        if (!pairs.insert({s.parent_id, s.child_id}).second)
          fail(f, "duplicate pair (" + s.parent_id + ", " + s.child_id + ")");
        out.edge_scores.push_back(s);
      }
    }
    return out;
  }

 private:
  std::string id_text(const json& j, const std::string& field) const {
    if (j.is_number_integer()) return std::to_string(j.get<long long>());
    const std::string s = text(j, field);
    if (s.empty()) fail(field, "is empty");
    return s;
  }

  Detection detection(const json& j, const std::string& f) const {
    if (!j.is_object()) fail(f, "expected an object");
    for (const char* key : {"id", "label", "score", "box", "mask"})
      if (!j.contains(key)) fail(f, std::string("missing \"") + key + "\"");
    Detection d;
    d.id = id_text(j["id"], f + ".id");
    d.label = text(j["label"], f + ".label");
    if (d.label.empty()) fail(f + ".label", "is empty");
    if (j.contains("role") && !j["role"].is_null()) {
      const std::string r = text(j["role"], f + ".role");
      d.role = parse_role(r);
      if (!d.role) fail(f + ".role", "unknown role \"" + r + "\" (expected object, carrier or unit)");
    }
    d.score = number(j["score"], f + ".score");
    if (!(d.score > 0.0 && d.score <= 1.0)) fail(f + ".score", fmt(d.score) + " is outside (0, 1]");
    const json& b = j["box"];
    if (!b.is_array() || b.size() != 4) fail(f + ".box", "expected [x0, y0, x1, y1]");
    for (int k = 0; k < 4; ++k) d.box[k] = number(b[k], f + ".box[" + std::to_string(k) + "]");
    if (!(d.box[0] >= 0 && d.box[1] >= 0 && d.box[2] <= w_.image_width && d.box[3] <= w_.image_height &&
          d.box[0] < d.box[2] && d.box[1] < d.box[3]))
      fail(f + ".box", "[" + fmt(d.box[0]) + ", " + fmt(d.box[1]) + ", " + fmt(d.box[2]) + ", " + fmt(d.box[3]) +
                           "] is outside the " + std::to_string(w_.image_width) + "x" +
                           std::to_string(w_.image_height) + " image or empty");
    d.mask = mask(j["mask"], f + ".mask", box_window(d.box));
    if (j.contains("embedding") && !j["embedding"].is_null()) {
      const json& e = j["embedding"];
      if (!e.is_array()) fail(f + ".embedding", "expected an array of numbers");
      for (std::size_t k = 0; k < e.size(); ++k)
        d.embedding.push_back(static_cast<float>(number(e[k], f + ".embedding[" + std::to_string(k) + "]")));
    }
    return d;
  }

  Mask mask(const json& j, const std::string& f, const PixelWindow& win) const {
    if (!j.is_object()) fail(f, "expected {\"size\": [h, w], \"counts\": ...} or {\"png\": PATH}");
    CocoRle rle;
    if (j.contains("png")) {
      const std::string rel = text(j["png"], f + ".png");
      if (const std::string why = unsafe_path_reason(rel); !why.empty()) fail(f + ".png", "path \"" + rel + "\" " + why);
      Image<std::uint8_t> img;
      try {
        img = read_u8_file(join_path(w_.sequence_folder, rel));
      } catch (const std::runtime_error& e) {
        fail(f + ".png", "\"" + rel + "\" " + e.what());
      }
      if (img.width != w_.image_width || img.height != w_.image_height)
        fail(f + ".png", "\"" + rel + "\" is " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                             ", expected the image size " + std::to_string(w_.image_width) + "x" +
                             std::to_string(w_.image_height));
      Mask full{0, 0, img.width, img.height, {}};
      full.bits.reserve(img.pixels.size());
      for (auto v : img.pixels) full.bits.push_back(v != 0);
      rle = encode_rle(full, img.width, img.height);
    } else {
      if (!j.contains("size") || !j.contains("counts")) fail(f, "missing \"size\" or \"counts\"");
      const json& size = j["size"];
      if (!size.is_array() || size.size() != 2 || !size[0].is_number_integer() || !size[1].is_number_integer())
        fail(f + ".size", "expected [height, width]");
      rle.height = size[0].get<int>();
      rle.width = size[1].get<int>();
      if (rle.height != w_.image_height || rle.width != w_.image_width)
        fail(f + ".size", "[" + std::to_string(rle.height) + ", " + std::to_string(rle.width) +
                              "] does not match the image (height " + std::to_string(w_.image_height) + ", width " +
                              std::to_string(w_.image_width) + ")");
      const json& counts = j["counts"];
      if (counts.is_string()) {
        try {
          rle.counts = decompress_counts(counts.get<std::string>());
        } catch (const std::invalid_argument& e) {
          fail(f + ".counts", e.what());
        }
      } else if (counts.is_array()) {
        for (std::size_t k = 0; k < counts.size(); ++k) {
          if (!counts[k].is_number_unsigned()) fail(f + ".counts[" + std::to_string(k) + "]", "expected a count >= 0");
          rle.counts.push_back(counts[k].get<std::uint32_t>());
        }
      } else {
        fail(f + ".counts", "expected a list of run lengths or a compressed COCO string");
      }
    }
    Mask m;
    try {
      const std::size_t outside = rle_pixels_outside(rle, win.x0, win.y0, win.width, win.height);
      if (outside > 0) fail(f, std::to_string(outside) + " mask pixels lie outside the box");
      m = decode_rle(rle, win.x0, win.y0, win.width, win.height);
    } catch (const std::invalid_argument& e) {
      fail(f + ".counts", e.what());
    }
    if (m.area() == 0) fail(f, "is empty");
    return m;
  }

  const DetectionsContext& w_;
};

}  // namespace

FrameDetections parse_detections_json(const std::string& text, const DetectionsContext& where) {
  return Parser(where).parse(text);
}

FrameDetections read_detections_file(const DetectionsContext& where) {
  std::ifstream in(where.file, std::ios::binary);
  if (!in) throw SequenceError(where.file + ": frame " + where.frame + ": detections: file is missing or unreadable");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_detections_json(ss.str(), where);
}

std::string write_detections_json(const std::string& frame_id, const FrameDetections& d, int image_width,
                                  int image_height) {
  json dets = json::array();
  for (const Detection& det : d.detections) {
    const CocoRle rle = encode_rle(det.mask, image_width, image_height);
    json j = {{"id", det.id},
              {"label", det.label},
              {"role", det.role ? json(to_string(*det.role)) : json(nullptr)},
              {"score", det.score},
              {"box", {det.box[0], det.box[1], det.box[2], det.box[3]}},
              {"mask", {{"size", {rle.height, rle.width}}, {"counts", rle.counts}}}};
    if (!det.embedding.empty()) j["embedding"] = det.embedding;
    dets.push_back(std::move(j));
  }
  json edges = json::array();
  for (const EdgeScore& e : d.edge_scores) edges.push_back({{"parent", e.parent_id}, {"child", e.child_id}, {"score", e.score}});
  json doc = {{"format", kDetectionsFormatName},
              {"version", kDetectionsFormatVersion},
              {"frame", frame_id},
              {"detections", dets},
              {"edge_scores", edges}};
  return doc.dump() + "\n";
}

}  // namespace fsg
