#include "ingest/sequence/detections_json.h"

#include "ingest/sequence/image_io.h"
#include "ingest/sequence/mask_rle.h"
#include "ingest/sequence/safe_path.h"
#include "ingest/sequence/sequence_reader.h"

#include "io/json_reader.h"
#include "io/file.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>
#include <set>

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

using io::Value;

std::string fmt(double v) { return io::format_number(v); }

class Parser {
 public:
  explicit Parser(const DetectionsContext& w) : w_(w) {}

  FrameDetections parse(const std::string& text_in) const {
    const io::Document doc = io::Document::parse(text_in, w_.file + ": frame " + w_.frame);
    const Value root = doc.root();
    if (!root.is_object()) root.fail("expected a JSON object");
    if (auto f = root.get("format"); f && (!f->is_string() || f->text() != kDetectionsFormatName))
      f->fail("expected \"" + std::string(kDetectionsFormatName) + "\"");
    if (auto v = root.get("version")) {
      const std::int64_t version = v->integer();
      if (version < 1 || version > kDetectionsFormatVersion)
        v->fail(std::to_string(version) + " is not supported (this reader reads version " +
                std::to_string(kDetectionsFormatVersion) + ")");
    }
    // A file written for another frame (a manifest pointing at the wrong file)
    // would fuse that frame's masks with this frame's depth and pose.
    if (auto f = root.get("frame")) {
      const std::string named = id_text(*f);
      if (named != w_.frame) f->fail("\"" + named + "\" does not match the frame it is read for (\"" + w_.frame + "\")");
    }
    FrameDetections out;
    std::set<std::string> ids;
    if (auto list = root.get("detections")) {
      list->array();
      for (std::size_t i = 0; i < list->size(); ++i) {
        Detection d = detection((*list)[i]);
        if (!ids.insert(d.id).second) (*list)[i].at("id").fail("duplicate id \"" + d.id + "\"");
        out.detections.push_back(std::move(d));
      }
    }
    if (auto list = root.get("edge_scores")) {
      list->array();
      std::set<std::pair<std::string, std::string>> pairs;
      for (std::size_t i = 0; i < list->size(); ++i) {
        const Value e = (*list)[i];
        if (!e.is_object()) e.fail("expected an object");
        EdgeScore s;
        const Value parent = e.at("parent"), child = e.at("child"), score = e.at("score");
        s.parent_id = id_text(parent);
        s.child_id = id_text(child);
        s.score = score.number();
        if (!ids.count(s.parent_id)) parent.fail("\"" + s.parent_id + "\" is not a detection of this frame");
        if (!ids.count(s.child_id)) child.fail("\"" + s.child_id + "\" is not a detection of this frame");
        if (s.parent_id == s.child_id) e.fail("parent and child are the same detection");
        // Open interval: the engine takes log-odds of s_2D.
        if (!(s.score > 0.0 && s.score < 1.0)) score.fail(fmt(s.score) + " is outside (0, 1)");
        if (!pairs.insert({s.parent_id, s.child_id}).second)
          e.fail("duplicate pair (" + s.parent_id + ", " + s.child_id + ")");
        out.edge_scores.push_back(s);
      }
    }
    return out;
  }

 private:
  static std::string id_text(const Value& j) {
    if (j.is_integer()) return std::to_string(j.integer());
    return j.nonempty_text();
  }

  Detection detection(const Value& j) const {
    if (!j.is_object()) j.fail("expected an object");
    Detection d;
    d.id = id_text(j.at("id"));
    d.label = j.at("label").nonempty_text();
    if (auto r = j.get("role")) {
      const std::string role = r->text();
      d.role = parse_role(role);
      if (!d.role) r->fail("unknown role \"" + role + "\" (expected object, carrier or unit)");
    }
    const Value score = j.at("score");
    d.score = score.number();
    if (!(d.score > 0.0 && d.score <= 1.0)) score.fail(fmt(d.score) + " is outside (0, 1]");
    const Value b = j.at("box");
    if (!b.is_array() || b.size() != 4) b.fail("expected [x0, y0, x1, y1]");
    for (std::size_t k = 0; k < 4; ++k) d.box[static_cast<Eigen::Index>(k)] = b[k].number();
    if (!(d.box[0] >= 0 && d.box[1] >= 0 && d.box[2] <= w_.image_width && d.box[3] <= w_.image_height &&
          d.box[0] < d.box[2] && d.box[1] < d.box[3]))
      b.fail("[" + fmt(d.box[0]) + ", " + fmt(d.box[1]) + ", " + fmt(d.box[2]) + ", " + fmt(d.box[3]) +
             "] is outside the " + std::to_string(w_.image_width) + "x" + std::to_string(w_.image_height) +
             " image or empty");
    d.mask = mask(j.at("mask"), box_window(d.box));
    if (auto e = j.get("embedding")) {
      e->array();
      for (std::size_t k = 0; k < e->size(); ++k) d.embedding.push_back(static_cast<float>((*e)[k].number()));
    }
    return d;
  }

  Mask mask(const Value& j, const PixelWindow& win) const {
    if (!j.is_object()) j.fail("expected {\"size\": [h, w], \"counts\": ...} or {\"png\": PATH}");
    CocoRle rle;
    std::optional<Value> counts_at;
    if (auto png = j.get("png")) {
      const std::string rel = png->text();
      if (const std::string why = unsafe_path_reason(rel); !why.empty()) png->fail("path \"" + rel + "\" " + why);
      Image<std::uint8_t> img;
      try {
        img = read_u8_file(inside_folder(w_.sequence_folder, rel), {w_.image_width, w_.image_height});
      } catch (const std::runtime_error& e) {
        png->fail("\"" + rel + "\" " + e.what());
      }
      Mask full{0, 0, img.width, img.height, {}};
      full.bits.reserve(img.pixels.size());
      for (auto v : img.pixels) full.bits.push_back(v != 0);
      rle = encode_rle(full, img.width, img.height);
    } else {
      if (!j.has("size") || !j.has("counts")) j.fail("missing \"size\" or \"counts\"");
      const Value size = j.at("size");
      if (!size.is_array() || size.size() != 2 || !size[0].is_integer() || !size[1].is_integer())
        size.fail("expected [height, width]");
      const std::int64_t h = size[0].integer(), w = size[1].integer();
      if (h != w_.image_height || w != w_.image_width)
        size.fail("[" + std::to_string(h) + ", " + std::to_string(w) + "] does not match the image (height " +
                  std::to_string(w_.image_height) + ", width " + std::to_string(w_.image_width) + ")");
      rle.height = static_cast<int>(h);
      rle.width = static_cast<int>(w);
      const Value counts = j.at("counts");
      counts_at = counts;
      if (counts.is_string()) {
        try {
          rle.counts = decompress_counts(counts.text());
        } catch (const std::invalid_argument& e) {
          counts.fail(e.what());
        }
      } else if (counts.is_array()) {
        // Read straight from the parsed array: counts[k] would build the
        // element's JSON path for its messages, a string per run length
        // (a tenth of the reading threads' time on RedKitchen). Anything
        // but a 32-bit unsigned run goes through counts[k] for its message.
        const nlohmann::json& runs = counts.raw();
        rle.counts.reserve(runs.size());
        for (std::size_t k = 0; k < runs.size(); ++k) {
          const nlohmann::json& run = runs[k];
          if (run.is_number_unsigned() && run.get<std::uint64_t>() <= 0xffffffffULL)
            rle.counts.push_back(static_cast<std::uint32_t>(run.get<std::uint64_t>()));
          else
            rle.counts.push_back(static_cast<std::uint32_t>(counts[k].integer(0, 0xffffffffLL)));
        }
      } else {
        counts.fail("expected a list of run lengths or a compressed COCO string");
      }
    }
    Mask m;
    try {
      const std::size_t outside = rle_pixels_outside(rle, win.x0, win.y0, win.width, win.height);
      if (outside > 0) j.fail(std::to_string(outside) + " mask pixels lie outside the box");
      m = decode_rle(rle, win.x0, win.y0, win.width, win.height);
    } catch (const std::invalid_argument& e) {
      (counts_at ? *counts_at : j).fail(e.what());
    }
    if (m.area() == 0) j.fail("is empty");
    return m;
  }

  const DetectionsContext& w_;
};

}  // namespace

FrameDetections parse_detections_json(const std::string& text, const DetectionsContext& where) {
  try {
    return Parser(where).parse(text);
  } catch (const io::InputError& e) {
    throw SequenceError(e.what());
  }
}

FrameDetections read_detections_file(const DetectionsContext& where) {
  std::string text;
  try {
    text = io::read_file(where.file);
  } catch (const io::InputError& e) {
    throw SequenceError(where.file + ": frame " + where.frame + ": detections: " + e.what());
  }
  return parse_detections_json(text, where);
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
