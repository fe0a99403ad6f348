#include "io/json_reader.h"

#include <cctype>
#include <cmath>
#include <sstream>
#include <vector>

namespace fsg::io {
namespace {

using nlohmann::json;

std::string join(const std::string& path, const std::string& what) { return path.empty() ? what : path + ": " + what; }

// Re-parses a document that failed to find the JSON path of the failure:
// nlohmann's messages say where in the text, not where in the document.
class PathTracker final : public nlohmann::json_sax<json> {
 public:
  std::string path() const {
    std::string out;
    for (const Level& l : levels_) {
      if (l.array) out += "[" + std::to_string(l.index) + "]";
      else if (l.has_key) out += path_segment(l.key);
    }
    return !out.empty() && out[0] == '.' ? out.substr(1) : out;
  }
  std::size_t position{0};
  std::string token;
  std::string message;
  bool overflow{false};

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    levels_.push_back({false, 0, {}, false});
    return true;
  }
  bool key(string_t& k) override {
    levels_.back().key = k;
    levels_.back().has_key = true;
    return true;
  }
  bool end_object() override {
    levels_.pop_back();
    return value();
  }
  bool start_array(std::size_t) override {
    levels_.push_back({true, 0, {}, false});
    return true;
  }
  bool end_array() override {
    levels_.pop_back();
    return value();
  }
  bool parse_error(std::size_t pos, const std::string& last_token, const nlohmann::detail::exception& ex) override {
    position = pos;
    token = last_token;
    message = ex.what();
    overflow = ex.id == 406;
    return false;
  }

 private:
  struct Level {
    bool array;
    std::size_t index;
    std::string key;
    bool has_key;
  };
  // A value ended: the next one is the array's next element, or a new key.
  bool value() {
    if (levels_.empty()) return true;
    Level& l = levels_.back();
    if (l.array) ++l.index;
    else l.key.clear(), l.has_key = false;
    return true;
  }
  std::vector<Level> levels_;
};

// "line L, column C" of a byte offset (1-based; columns in bytes).
std::string line_column(std::string_view text, std::size_t pos) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < pos && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, col = 1;
    else ++col;
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

// nlohmann's text without its "[json.exception.parse_error.101] parse error at line 1, column 2: " prefix.
std::string reason(const std::string& what) {
  std::string s = what;
  if (s.rfind("[json.exception.", 0) == 0) {
    const auto end = s.find("] ");
    if (end != std::string::npos) s = s.substr(end + 2);
  }
  const auto colon = s.find(": ");
  if (s.rfind("parse error", 0) == 0 && colon != std::string::npos) s = s.substr(colon + 2);
  return s;
}

}  // namespace

std::string path_segment(const std::string& key) {
  bool plain = !key.empty();
  for (char c : key)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) plain = false;
  if (plain) return "." + key;
  return "[" + json(key).dump() + "]";
}

std::string format_number(double v) {
  // Whole numbers under a million as written (500, not the shortest "5e+02").
  if (v == std::floor(v) && std::abs(v) < 1e6) return std::to_string(static_cast<std::int64_t>(v));
  std::ostringstream s;
  s.precision(17);
  s << v;
  // Prefer the short form when it reads back the same.
  for (int p = 1; p < 17; ++p) {
    std::ostringstream t;
    t.precision(p);
    t << v;
    if (std::stod(t.str()) == v) return t.str();
  }
  return s.str();
}

Document Document::parse(std::string_view text, std::string source) {
  if (text.empty()) throw InputError(source + ": not valid JSON: the file is empty");
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::exception& first) {
    PathTracker t;
    json::sax_parse(text.begin(), text.end(), &t);
    if (t.message.empty()) t.message = first.what();  // (the two parses agree; kept for safety)
    const std::string where = t.path();
    if (t.overflow)
      throw InputError(source + ": " + join(where, "number " + t.token + " is out of range (beyond the largest double)"));
    throw InputError(source + ": not valid JSON: " + line_column(text, t.position > 0 ? t.position - 1 : 0) +
                     (where.empty() ? "" : " (in " + where + ")") + ": " + reason(t.message));
  }
  return Document(std::move(doc), std::move(source));
}

Value Document::root() const { return Value(doc_, source_, ""); }

void Value::fail(const std::string& what) const {
  throw InputError(*source_ + ": " + (path_.empty() ? "(document)" : path_) + ": " + what);
}

std::string Value::member_path(const std::string& key) const {
  const std::string seg = path_segment(key);
  if (path_.empty() && seg[0] == '.') return seg.substr(1);
  return path_ + seg;
}

const Value& Value::object() const {
  if (!j_->is_object()) fail("expected an object");
  return *this;
}

Value Value::at(const char* key) const {
  object();
  auto it = j_->find(key);
  if (it == j_->end()) fail(std::string("missing \"") + key + "\"");
  return Value(*it, *source_, member_path(key));
}

std::optional<Value> Value::get(const char* key) const {
  object();
  auto it = j_->find(key);
  if (it == j_->end() || it->is_null()) return std::nullopt;
  return Value(*it, *source_, member_path(key));
}

bool Value::has(const char* key) const { return object().j_->contains(key); }

const Value& Value::array() const {
  if (!j_->is_array()) fail("expected an array");
  return *this;
}

const Value& Value::array(std::size_t n) const {
  if (!j_->is_array() || j_->size() != n) fail("expected an array of " + std::to_string(n) + " elements");
  return *this;
}

std::size_t Value::size() const { return array().j_->size(); }

Value Value::operator[](std::size_t i) const {
  array();
  if (i >= j_->size()) fail("has no element " + std::to_string(i));
  return Value((*j_)[i], *source_, path_ + "[" + std::to_string(i) + "]");
}

double Value::number() const {
  if (!j_->is_number()) fail("expected a number");
  const double d = j_->get<double>();
  if (!std::isfinite(d)) fail("expected a finite number");
  return d;
}

std::int64_t Value::integer(std::int64_t lo, std::int64_t hi) const {
  if (!j_->is_number_integer()) fail(j_->is_number() ? format_number(j_->get<double>()) + " is not an integer"
                                                     : "expected an integer");
  const auto range = [&] { return "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]"; };
  if (j_->is_number_unsigned()) {
    const std::uint64_t u = j_->get<std::uint64_t>();
    if (hi < 0 || u > static_cast<std::uint64_t>(hi)) fail(std::to_string(u) + " is outside " + range());
    const auto v = static_cast<std::int64_t>(u);
    if (v < lo) fail(std::to_string(v) + " is outside " + range());
    return v;
  }
  const std::int64_t v = j_->get<std::int64_t>();
  if (v < lo || v > hi) fail(std::to_string(v) + " is outside " + range());
  return v;
}

std::string Value::text() const {
  if (!j_->is_string()) fail("expected a string");
  const std::string& s = j_->get_ref<const std::string&>();
  if (s.find('\0') != std::string::npos) fail("contains a NUL character");
  return s;
}

std::string Value::nonempty_text() const {
  std::string s = text();
  if (s.empty()) fail("is empty");
  return s;
}

bool Value::boolean() const {
  if (!j_->is_boolean()) fail("expected true or false");
  return j_->get<bool>();
}

Eigen::Vector3d Value::vec3() const {
  if (!j_->is_array() || j_->size() != 3) fail("expected an array of 3 numbers");
  return {(*this)[0].number(), (*this)[1].number(), (*this)[2].number()};
}

}  // namespace fsg::io
