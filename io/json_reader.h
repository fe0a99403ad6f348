// The one JSON reading layer of every reader of untrusted files: fsg-graph and
// SceneFun3D imports, sequence manifests, per-frame detections, interactability
// maps and engine configs. Each error names the source (the file, and the frame
// where there is one) and the JSON path of the offending value:
//
//   g.json: scenes[0].nodes[3].score: -5 is outside [0, 1]
//   SEQ/detections/f1.json: frame f1: detections[2].box[1]: expected a number
//   g.json: scenes[0].nodes[0].score: number 1e400 is out of range (beyond the largest double)
//
// Readers throw their own error types; they catch InputError at their entry
// point and rethrow it with the same message. nlohmann::json appears here, so
// include this header from .cpp files only (never from a public header).
#pragma once

#include "io/input_error.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace fsg::io {

class Value;

// A parsed document and the name its errors start with.
class Document {
 public:
  // Parses `text`. Syntax errors name line, column and the JSON path reached;
  // a number beyond the double range names its JSON path. `source` is the
  // prefix of every message ("FILE" or "FILE: frame ID").
  static Document parse(std::string_view text, std::string source);

  Value root() const;
  const std::string& source() const { return source_; }

 private:
  Document(nlohmann::json doc, std::string source) : doc_(std::move(doc)), source_(std::move(source)) {}
  nlohmann::json doc_;
  std::string source_;
};

// One value of a document with its JSON path ("" is the document itself).
// Cheap to copy; it refers to its Document, which must outlive it.
class Value {
 public:
  Value(const nlohmann::json& j, const std::string& source, std::string path)
      : j_(&j), source_(&source), path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  const std::string& source() const { return *source_; }
  const nlohmann::json& raw() const { return *j_; }
  // Throws InputError "SOURCE: PATH: what".
  [[noreturn]] void fail(const std::string& what) const;

  bool is_null() const { return j_->is_null(); }
  bool is_object() const { return j_->is_object(); }
  bool is_array() const { return j_->is_array(); }
  bool is_string() const { return j_->is_string(); }
  bool is_number() const { return j_->is_number(); }
  bool is_integer() const { return j_->is_number_integer(); }
  bool is_bool() const { return j_->is_boolean(); }

  // ---- objects ----
  const Value& object() const;                     // checks it is an object
  Value at(const char* key) const;                 // required member ("missing \"key\"")
  std::optional<Value> get(const char* key) const;  // optional member; null counts as absent
  bool has(const char* key) const;                 // present (even when null)
  // Calls f(key, value) for each member, in key order (nlohmann keeps members sorted).
  template <class F>
  void for_each_member(F&& f) const {
    object();
    for (auto it = j_->begin(); it != j_->end(); ++it) f(it.key(), Value(*it, *source_, member_path(it.key())));
  }

  // ---- arrays ----
  const Value& array() const;             // checks it is an array
  const Value& array(std::size_t n) const;  // ... of exactly n elements
  std::size_t size() const;               // of an array
  Value operator[](std::size_t i) const;  // element of an array

  // ---- scalars ----
  double number() const;  // a finite number
  // An integer in [lo, hi]; 1.0 or 2^63 (for the default hi) are refused.
  std::int64_t integer(std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
                       std::int64_t hi = std::numeric_limits<std::int64_t>::max()) const;
  std::string text() const;          // a string without NUL characters
  std::string nonempty_text() const;  // ... and not empty
  bool boolean() const;
  Eigen::Vector3d vec3() const;  // [x, y, z], finite

 private:
  std::string member_path(const std::string& key) const;
  const nlohmann::json* j_;
  const std::string* source_;
  std::string path_;
};

// How a path segment for `key` is written: .key, or ["key"] when it is not a plain name.
std::string path_segment(const std::string& key);

// A number for messages: the shortest text that reads back the same (whole
// numbers under a million in full: 500, not 5e+02).
std::string format_number(double v);

}  // namespace fsg::io
