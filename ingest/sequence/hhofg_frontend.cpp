#include "ingest/sequence/hhofg_frontend.h"

#include "ingest/sequence/sequence_reader.h"

#include "io/json_reader.h"
#include "io/npy.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

namespace fsg {
namespace {

using io::NpyArray;
using io::NpyDtype;
using io::Value;

std::string fmt(double v) { return io::format_number(v); }

std::string box_text(const Eigen::Vector4d& b) {
  return "[" + fmt(b[0]) + ", " + fmt(b[1]) + ", " + fmt(b[2]) + ", " + fmt(b[3]) + "]";
}

// The reference's ImageTransform2D: raw image -> resized -> cropped -> every d-th pixel.
struct ImageTransform {
  int raw_w{0}, raw_h{0}, resized_w{0}, resized_h{0};
  int crop_left{0}, crop_top{0}, crop_w{0}, crop_h{0};
  int downsample{1}, inference_w{0}, inference_h{0};
};

ImageTransform read_transform(const Value& t) {
  if (!t.is_object()) t.fail("expected an object (the reference's ImageTransform2D)");
  auto dim = [&](const char* k, std::int64_t lo) { return static_cast<int>(t.at(k).integer(lo, 1 << 20)); };
  ImageTransform x;
  x.raw_w = dim("raw_width", 1);
  x.raw_h = dim("raw_height", 1);
  x.resized_w = dim("resized_width", 1);
  x.resized_h = dim("resized_height", 1);
  x.crop_left = dim("crop_left", 0);
  x.crop_top = dim("crop_top", 0);
  x.crop_w = dim("crop_width", 1);
  x.crop_h = dim("crop_height", 1);
  x.downsample = std::max(1, dim("downsample", 0));
  x.inference_w = dim("inference_width", 1);
  x.inference_h = dim("inference_height", 1);
  if (x.crop_left + x.crop_w > x.resized_w || x.crop_top + x.crop_h > x.resized_h)
    t.fail("the crop lies outside the resized image");
  return x;
}

// Nearest neighbour back through the transform: raw pixel (x, y) takes the
// value of the inference pixel it was resized, cropped and downsampled into.
bool inference_pixel(const ImageTransform& t, const NpyArray& masks, std::size_t det, int x, int y) {
  const int rx = static_cast<int>((x + 0.5) * t.resized_w / t.raw_w);
  const int ry = static_cast<int>((y + 0.5) * t.resized_h / t.raw_h);
  const int cx = rx - t.crop_left, cy = ry - t.crop_top;
  if (cx < 0 || cy < 0 || cx >= t.crop_w || cy >= t.crop_h) return false;
  const int ix = cx / t.downsample, iy = cy / t.downsample;
  if (ix >= t.inference_w || iy >= t.inference_h) return false;
  const std::size_t plane = static_cast<std::size_t>(t.inference_w) * static_cast<std::size_t>(t.inference_h);
  return masks.flag(det * plane + static_cast<std::size_t>(iy) * static_cast<std::size_t>(t.inference_w) +
                    static_cast<std::size_t>(ix));
}

std::optional<Role> role_of_letter(const std::string& s) {
  if (s == "O") return Role::Object;
  if (s == "C") return Role::Carrier;
  if (s == "U") return Role::Unit;
  return std::nullopt;
}

}  // namespace

bool is_hhofg_run(const std::string& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path frames = fs::path(folder) / "frames";
  if (!fs::is_directory(frames, ec)) return false;
  for (const auto& e : fs::directory_iterator(frames, ec))
    if (e.path().extension() == ".npz") return true;
  return false;
}

HhofgFrameHeader read_hhofg_frame_header(const std::string& json_text, const std::string& json_path) {
  try {
    const io::Document doc = io::Document::parse(json_text, json_path);
    const Value root = doc.root();
    if (!root.is_object()) root.fail("expected a JSON object (a Frame2DResult)");
    HhofgFrameHeader h;
    // The reference reads a file without schema_version as version 1.
    if (auto v = root.get("schema_version")) {
      h.schema_version = static_cast<int>(v->integer());
      if (h.schema_version < 1 || h.schema_version > 3)
        v->fail(std::to_string(h.schema_version) + " is not supported (expected 1, 2 or 3)");
    }
    h.frame_key = root.at("frame_key").nonempty_text();
    h.frame_idx = root.at("frame_idx").integer(0);
    h.image_width = static_cast<int>(root.at("image_width").integer(1, 1 << 25));
    h.image_height = static_cast<int>(root.at("image_height").integer(1, 1 << 25));
    return h;
  } catch (const io::InputError& e) {
    throw SequenceError(e.what());
  }
}

FrameDetections read_hhofg_frame(const std::string& json_text, const std::string& json_path,
                                 const std::string& npz_path, int image_width, int image_height) {
  const HhofgFrameHeader h = read_hhofg_frame_header(json_text, json_path);
  const std::string frame = ": frame " + h.frame_key;
  try {
    const io::Document doc = io::Document::parse(json_text, json_path + frame);
    const Value root = doc.root();
    if (h.image_width != image_width || h.image_height != image_height)
      root.at("image_width")
          .fail("the result is for a " + std::to_string(h.image_width) + "x" + std::to_string(h.image_height) +
                " image, the RGB-D frame is " + std::to_string(image_width) + "x" + std::to_string(image_height));
    if (auto cs = root.get("coordinate_space"); cs && cs->text() != "raw")
      cs->fail("\"" + cs->text() + "\" (expected \"raw\": boxes and masks in the RGB-D frame's pixels)");

    FrameDetections out;
    const Value dets = root.at("detections");
    dets.array();
    const std::size_t n = dets.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Value d = dets[i];
      if (!d.is_object()) d.fail("expected an object (a Detection2D)");
      const Value id = d.at("det_id");
      if (id.integer() != static_cast<std::int64_t>(i))
        id.fail(std::to_string(id.integer()) + ": det_id must be consecutive 0..N-1 (expected " + std::to_string(i) +
                ")");
      Detection det;
      det.id = std::to_string(i);
      det.label = d.at("label").nonempty_text();
      const Value role = d.at("role");
      det.role = role_of_letter(role.text());
      if (!det.role) role.fail("unknown role \"" + role.text() + "\" (expected O, C or U)");
      const Value score = d.at("score");
      det.score = score.number();
      if (!(det.score > 0.0 && det.score <= 1.0)) score.fail(fmt(det.score) + " is outside (0, 1]");
      const Value b = d.at("box_xyxy");
      b.array(4);
      for (Eigen::Index k = 0; k < 4; ++k) det.box[k] = b[static_cast<std::size_t>(k)].number();
      if (!(det.box[0] >= 0 && det.box[1] >= 0 && det.box[2] <= image_width && det.box[3] <= image_height &&
            det.box[0] < det.box[2] && det.box[1] < det.box[3]))
        b.fail(box_text(det.box) + " is outside the " + std::to_string(image_width) + "x" +
               std::to_string(image_height) + " image or empty");
      out.detections.push_back(std::move(det));
    }

    // ---- arrays ----
    const io::NpzArchive z = io::NpzArchive::open_file(npz_path);
    const NpyArray scores = z.read("scores");
    scores.expect_dtype({NpyDtype::Float32, NpyDtype::Float64});
    scores.expect_shape({static_cast<long long>(n)});
    const std::string boxes_name = z.has("boxes_raw") ? "boxes_raw" : "boxes";
    if (z.has(boxes_name)) {
      const NpyArray boxes = z.read(boxes_name);
      boxes.expect_dtype({NpyDtype::Float32, NpyDtype::Float64});
      boxes.expect_shape({static_cast<long long>(n), 4});
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < 4; ++k) {
          const double j = out.detections[i].box[static_cast<Eigen::Index>(k)], a = boxes.number(i * 4 + k);
          if (std::abs(a - j) > 1e-3 * std::max(1.0, std::abs(j)))  // float32 of the JSON's double
            boxes.fail("row " + std::to_string(i),
                       "box differs from detections[" + std::to_string(i) + "].box_xyxy " +
                           box_text(out.detections[i].box) + " in " + json_path);
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double s = scores.number(i), j = out.detections[i].score;
      if (std::abs(s - j) > 1e-6 * std::max(1.0, std::abs(j)))
        scores.fail("element " + std::to_string(i), fmt(s) + " differs from detections[" + std::to_string(i) +
                                                        "].score " + fmt(j) + " in " + json_path);
    }
    // Masks at the raw size; an older run with only inference-size masks is
    // scaled back through its image_transform.
    const std::string raw_masks = z.has("masks_raw") ? "masks_raw" : "masks";
    const bool have_raw = z.has(raw_masks);
    std::optional<ImageTransform> transform;
    const NpyArray masks = z.read(have_raw ? raw_masks : "masks_inference");
    masks.expect_dtype({NpyDtype::Bool, NpyDtype::UInt8});
    if (have_raw) {
      masks.expect_shape({static_cast<long long>(n), image_height, image_width});
    } else {
      const auto t = root.get("image_transform");
      if (!t) root.at("image_transform").fail("is needed: the archive has inference-size masks only");
      transform = read_transform(*t);
      if (transform->raw_w != image_width || transform->raw_h != image_height)
        t->fail("raw size " + std::to_string(transform->raw_w) + "x" + std::to_string(transform->raw_h) +
                " is not the RGB-D frame's " + std::to_string(image_width) + "x" + std::to_string(image_height));
      masks.expect_shape({static_cast<long long>(n), transform->inference_h, transform->inference_w});
    }
    const std::size_t plane = static_cast<std::size_t>(image_width) * static_cast<std::size_t>(image_height);
    for (std::size_t i = 0; i < n; ++i) {
      Detection& det = out.detections[i];
      const PixelWindow w = box_window(det.box);
      det.mask = Mask{w.x0, w.y0, w.width, w.height,
                      std::vector<std::uint8_t>(static_cast<std::size_t>(w.width) * static_cast<std::size_t>(w.height))};
      std::size_t inside = 0;
      for (int y = w.y0; y < w.y0 + w.height; ++y)
        for (int x = w.x0; x < w.x0 + w.width; ++x) {
          const bool on = transform ? inference_pixel(*transform, masks, i, x, y)
                                    : masks.flag(i * plane + static_cast<std::size_t>(y) * image_width + x);
          if (on) {
            det.mask.bits[static_cast<std::size_t>(y - w.y0) * static_cast<std::size_t>(w.width) + (x - w.x0)] = 1;
            ++inside;
          }
        }
      if (inside == 0) masks.fail("mask " + std::to_string(i), "no mask pixel lies inside the detection's box");
    }

    // ---- 2D relations: the final stage ----
    const char* rel_key = root.has("local_relations_final") && !root.at("local_relations_final").is_null()
                              ? "local_relations_final"
                              : "local_relations";
    std::map<std::pair<std::string, std::string>, double> best;
    std::vector<std::pair<std::string, std::string>> order;
    if (auto rels = root.get(rel_key)) {
      rels->array();
      for (std::size_t r = 0; r < rels->size(); ++r) {
        const Value e = (*rels)[r];
        if (!e.is_object()) e.fail("expected an object (a LocalRelation2D)");
        const Value type = e.at("edge_type");
        const std::string t = type.text();
        if (t != "O-C" && t != "C-U" && t != "O-U") type.fail("unknown edge_type \"" + t + "\" (expected O-C, C-U or O-U)");
        const Role want_parent = *role_of_letter(t.substr(0, 1)), want_child = *role_of_letter(t.substr(2, 1));
        const auto endpoint = [&](const char* key, Role want) {
          const Value v = e.at(key);
          const std::int64_t k = v.integer();
          if (k < 0 || static_cast<std::size_t>(k) >= n)
            v.fail(std::to_string(k) + " is not a detection of this frame (" + std::to_string(n) + " detections)");
          if (*out.detections[static_cast<std::size_t>(k)].role != want)
            v.fail("detection " + std::to_string(k) + " has role " +
                   to_string(*out.detections[static_cast<std::size_t>(k)].role) + ", but edge_type " + t +
                   " needs " + to_string(want));
          return std::to_string(k);
        };
        const std::string parent = endpoint("parent_det_id", want_parent);
        const std::string child = endpoint("child_det_id", want_child);
        for (const char* k : {"parent_role", "child_role"})
          if (auto v = e.get(k); v && v->text() != t.substr(k[0] == 'p' ? 0 : 2, 1))
            v->fail("\"" + v->text() + "\" does not match edge_type " + t);
        if (auto v = e.get("relation_text")) (void)v->text();
        // s_2D: the mask containment, else the box containment; neither: no score.
        std::optional<double> s;
        for (const char* k : {"mask_contain", "contain"})
          if (!s)
            if (auto v = e.get(k)) {
              s = v->number();
              if (*s < 0.0 || *s > 1.0) v->fail(fmt(*s) + " is outside [0, 1]");
            }
        if (!s) continue;
        const double score = (*s > 0.0 && *s < 1.0) ? *s : std::clamp(*s, 0.01, 0.99);
        const auto key = std::make_pair(parent, child);
        const auto [it, fresh] = best.emplace(key, score);
        if (fresh) order.push_back(key);
        else it->second = std::max(it->second, score);
      }
    }
    for (const auto& key : order) out.edge_scores.push_back({key.first, key.second, best[key]});
    return out;
  } catch (const io::InputError& e) {
    throw SequenceError(e.what());
  }
}

}  // namespace fsg
