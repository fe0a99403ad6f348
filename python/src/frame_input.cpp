#include "python/src/frame_input.h"

#include "ingest/sequence/detections_json.h"
#include "ingest/sequence/layouts.h"
#include "ingest/sequence/mask_rle.h"
#include "engine/pose_check.h"
#include "python/src/errors.h"

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>

#include <cmath>
#include <cstring>

namespace fsg::py {
namespace {

namespace pyb = pybind11;
using nlohmann::json;

std::string type_name(const pyb::handle& o) { return pyb::str(pyb::type::handle_of(o).attr("__name__")); }

std::string shape_text(const pyb::array& a) {
  std::string s = "(";
  for (pyb::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string dtype_text(const pyb::array& a) { return pyb::str(a.dtype()); }

pyb::array as_array(const pyb::object& o, const std::string& where) {
  if (!pyb::isinstance<pyb::array>(o)) throw InputError(where + ": expected a numpy array, got " + type_name(o));
  return pyb::reinterpret_borrow<pyb::array>(o);
}

void check_image_shape(const pyb::array& a, const FrameGeometry& g, int channels, const std::string& where,
                       const std::string& expected) {
  const bool ok = channels == 1 ? a.ndim() == 2 : a.ndim() == 3 && a.shape(2) == channels;
  if (!ok || a.shape(0) != g.intrinsics.height || a.shape(1) != g.intrinsics.width)
    throw InputError(where + ": shape " + shape_text(a) + ", expected " + expected + " with H x W = " +
                     std::to_string(g.intrinsics.height) + " x " + std::to_string(g.intrinsics.width) +
                     " (the intrinsics)");
}

// Python value -> JSON, for the detections parser. Numpy arrays and scalars go
// through tolist()/item(); non-negative integers stay unsigned (RLE counts).
json to_json(const pyb::handle& o, const std::string& where) {
  if (o.is_none()) return nullptr;
  if (pyb::isinstance<pyb::bool_>(o)) return o.cast<bool>();
  if (pyb::isinstance<pyb::int_>(o)) {
    const pyb::int_ i = pyb::reinterpret_borrow<pyb::int_>(o);
    try {
      if (PyObject_RichCompareBool(i.ptr(), pyb::int_(0).ptr(), Py_GE) == 1) return o.cast<std::uint64_t>();
      return o.cast<std::int64_t>();
    } catch (const pyb::cast_error&) {
      throw InputError(where + ": integer " + std::string(pyb::str(o)) + " is out of range");
    }
  }
  if (pyb::isinstance<pyb::float_>(o)) {
    const double v = o.cast<double>();
    if (!std::isfinite(v)) throw InputError(where + ": is not finite");  // JSON (and the files) cannot hold it
    return v;
  }
  if (pyb::isinstance<pyb::str>(o)) return o.cast<std::string>();
  if (pyb::isinstance<pyb::bytes>(o)) return o.cast<std::string>();  // compressed RLE counts as bytes (pycocotools)
  if (pyb::isinstance<pyb::dict>(o)) {
    json j = json::object();
    for (auto item : pyb::reinterpret_borrow<pyb::dict>(o)) {
      if (!pyb::isinstance<pyb::str>(item.first)) throw InputError(where + ": keys must be strings");
      const std::string key = item.first.cast<std::string>();
      j[key] = to_json(item.second, where + "." + key);
    }
    return j;
  }
  if (pyb::isinstance<pyb::list>(o) || pyb::isinstance<pyb::tuple>(o)) {
    json j = json::array();
    std::size_t k = 0;
    for (auto item : o) j.push_back(to_json(item, where + "[" + std::to_string(k++) + "]"));
    return j;
  }
  if (pyb::hasattr(o, "tolist")) return to_json(o.attr("tolist")(), where);  // numpy arrays and scalars
  throw InputError(where + ": cannot use a " + type_name(o) + " here");
}

// A boolean H x W mask -> COCO RLE over the full image (the parser then
// checks it against the box exactly as for a file).
json rle_from_bool_array(const pyb::array& a, const FrameGeometry& g, const std::string& where) {
  if (a.ndim() != 2 || a.shape(0) != g.intrinsics.height || a.shape(1) != g.intrinsics.width)
    throw InputError(where + ": boolean mask of shape " + shape_text(a) + ", expected the image size H x W = " +
                     std::to_string(g.intrinsics.height) + " x " + std::to_string(g.intrinsics.width));
  const auto c = pyb::array_t<bool, pyb::array::c_style | pyb::array::forcecast>::ensure(a);
  Mask full{0, 0, g.intrinsics.width, g.intrinsics.height, {}};
  full.bits.resize(static_cast<std::size_t>(c.size()));
  const bool* p = c.data();
  for (std::size_t k = 0; k < full.bits.size(); ++k) full.bits[k] = p[k] ? 1 : 0;
  const CocoRle rle = encode_rle(full, g.intrinsics.width, g.intrinsics.height);
  return {{"size", {rle.height, rle.width}}, {"counts", rle.counts}};
}

json detection_json(const pyb::handle& d, std::size_t index, const FrameGeometry& g) {
  const std::string where = "detections[" + std::to_string(index) + "]";
  if (!pyb::isinstance<pyb::dict>(d)) throw InputError(where + ": expected a dict, got " + type_name(d));
  const pyb::dict dict = pyb::reinterpret_borrow<pyb::dict>(d);
  json j = json::object();
  for (auto item : dict) {
    if (!pyb::isinstance<pyb::str>(item.first)) throw InputError(where + ": keys must be strings");
    const std::string key = item.first.cast<std::string>();
    if (key == "mask" && pyb::isinstance<pyb::array>(item.second)) {
      const pyb::array a = pyb::reinterpret_borrow<pyb::array>(item.second);
      if (a.dtype().kind() != 'b')
        throw InputError(where + ".mask: array of dtype " + dtype_text(a) + ", expected bool (or COCO RLE)");
      j[key] = rle_from_bool_array(a, g, where + ".mask");
    } else if (key == "mask" && pyb::isinstance<pyb::dict>(item.second) &&
               pyb::reinterpret_borrow<pyb::dict>(item.second).contains("png")) {
      throw InputError(where + ".mask: PNG masks are for files; pass a boolean array or COCO RLE");
    } else {
      j[key] = to_json(item.second, where + "." + key);
    }
  }
  if (!j.contains("id")) j["id"] = std::to_string(index);
  return j;
}

// Python detections -> the fsg-detections document -> the file parser.
void parse_python_detections(const pyb::object& detections, const pyb::object& edge_scores, const FrameGeometry& g,
                             const std::string& frame_name, Frame& frame) {
  json doc = json::object();
  json dets = json::array();
  if (!detections.is_none()) {
    if (!pyb::isinstance<pyb::list>(detections) && !pyb::isinstance<pyb::tuple>(detections))
      throw InputError("detections: expected a list of dicts, got " + type_name(detections));
    std::size_t i = 0;
    for (auto d : detections) dets.push_back(detection_json(d, i++, g));
  }
  doc["detections"] = std::move(dets);
  if (!edge_scores.is_none()) doc["edge_scores"] = to_json(edge_scores, "edge_scores");
  DetectionsContext where{"IngestSession.feed", frame_name, g.intrinsics.width, g.intrinsics.height, ""};
  FrameDetections fd = parse_detections_json(doc.dump(), where);
  frame.detections = std::move(fd.detections);
  frame.edge_scores = std::move(fd.edge_scores);
}

}  // namespace

CameraIntrinsics intrinsics_from_python(const pyb::object& o) {
  if (pyb::isinstance<CameraIntrinsics>(o)) {
    const CameraIntrinsics k = o.cast<CameraIntrinsics>();
    if (const auto why = intrinsics_problem(k)) throw InputError("intrinsics: " + why->key + ": " + why->what);
    return k;
  }
  if (!pyb::isinstance<pyb::dict>(o))
    throw InputError("intrinsics: expected a dict {width, height, fx, fy, cx, cy} or fsg.Intrinsics, got " + type_name(o));
  const pyb::dict d = pyb::reinterpret_borrow<pyb::dict>(o);
  CameraIntrinsics k;
  for (const char* key : {"width", "height", "fx", "fy", "cx", "cy"})
    if (!d.contains(key)) throw InputError(std::string("intrinsics: missing \"") + key + "\"");
  try {
    k.width = d["width"].cast<int>();
    k.height = d["height"].cast<int>();
    k.fx = d["fx"].cast<double>();
    k.fy = d["fy"].cast<double>();
    k.cx = d["cx"].cast<double>();
    k.cy = d["cy"].cast<double>();
  } catch (const pyb::cast_error&) {
    throw InputError("intrinsics: width and height must be integers, fx, fy, cx, cy numbers");
  }
  if (k.width <= 0 || k.height <= 0 || k.width > 100000 || k.height > 100000)
    throw InputError("intrinsics: width and height must be positive (got " + std::to_string(k.width) + " x " +
                     std::to_string(k.height) + ")");
  // The readers' rule (engine/pose_check.h), so Python refuses what `fsg validate` refuses.
  if (const auto why = intrinsics_problem(k)) throw InputError("intrinsics: " + why->key + ": " + why->what);
  return k;
}

RgbImage rgb_from_array(const pyb::object& o, const FrameGeometry& g, const std::string& where) {
  if (o.is_none()) return {};
  const pyb::array a = as_array(o, where);
  if (a.dtype().kind() != 'u' || a.itemsize() != 1)
    throw InputError(where + ": dtype " + dtype_text(a) + ", expected uint8 (H x W x 3 RGB)");
  check_image_shape(a, g, 3, where, "H x W x 3 uint8 RGB");
  const auto c = pyb::array_t<std::uint8_t, pyb::array::c_style | pyb::array::forcecast>::ensure(a);
  RgbImage img(g.intrinsics.width, g.intrinsics.height);
  std::memcpy(img.pixels.data(), c.data(), img.pixels.size() * 3);
  return img;
}

DepthImage depth_from_array(const pyb::object& o, const FrameGeometry& g, const std::string& where) {
  const pyb::array a = as_array(o, where);
  const char kind = a.dtype().kind();
  const bool u16 = kind == 'u' && a.itemsize() == 2, f32 = kind == 'f' && a.itemsize() == 4;
  if (!u16 && !f32)
    throw InputError(where + ": dtype " + dtype_text(a) + ", expected uint16 (raw units) or float32 (metres)");
  check_image_shape(a, g, 1, where, u16 ? "H x W uint16" : "H x W float32");
  const int w = g.intrinsics.width, h = g.intrinsics.height;
  if (u16) {
    // The readers' conversion, so a frame fed from Python equals one read from files.
    const auto c = pyb::array_t<std::uint16_t, pyb::array::c_style | pyb::array::forcecast>::ensure(a);
    Image<std::uint16_t> raw(w, h);
    std::memcpy(raw.pixels.data(), c.data(), raw.pixels.size() * sizeof(std::uint16_t));
    return depth_from_raw(raw, g.depth_scale, 0);
  }
  const auto c = pyb::array_t<float, pyb::array::c_style | pyb::array::forcecast>::ensure(a);
  DepthImage d(w, h, 0.0f);
  const float* p = c.data();
  for (std::size_t k = 0; k < d.pixels.size(); ++k) d.pixels[k] = std::isfinite(p[k]) && p[k] > 0 ? p[k] : 0.0f;
  return d;
}

Eigen::Matrix4d pose_from_array(const pyb::object& o, const std::string& where) {
  pyb::array a;
  try {
    a = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(o);
  } catch (const pyb::error_already_set&) {
    a = pyb::array();
  }
  if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
    throw InputError(where + ": expected a 4 x 4 camera-to-world matrix" +
                     (a ? std::string(", got shape ") + shape_text(a) : std::string()));
  Eigen::Matrix4d m;
  const double* p = static_cast<const double*>(a.data());
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = p[r * 4 + c];
  if (const std::string why = pose_problem(m); !why.empty()) throw InputError(where + ": " + why);
  return m;
}

void detections_from_python(const pyb::object& detections, const pyb::object& edge_scores, const FrameGeometry& g,
                            const std::string& frame_name, Frame& frame) {
  try {
    // A SequenceError (not an InputError) passes through: its message already
    // reads "IngestSession.feed: frame F: FIELD: problem".
    parse_python_detections(detections, edge_scores, g, frame_name, frame);
  } catch (const InputError& e) {
    throw InputError("IngestSession.feed: frame " + frame_name + ": " + e.what());
  }
}

}  // namespace fsg::py

