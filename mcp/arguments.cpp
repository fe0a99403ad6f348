#include "mcp/arguments.h"

#include "query/errors.h"

#include <vector>

namespace fsg::mcp {
namespace {

using nlohmann::json;

// What a value is, for messages (never the value itself: it may be huge or deep).
const char* kind_of(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_float: return "a number with a fraction";
    default: return "an integer";
  }
}

}  // namespace

Arguments::Arguments(const json& definition, const std::optional<io::Value>& args)
    : tool_(definition["name"].get<std::string>()) {
  const json& schema = definition["inputSchema"];
  std::vector<std::string> names;
  for (auto it = schema["properties"].begin(); it != schema["properties"].end(); ++it) names.push_back(it.key());
  if (args) {
    if (!args->is_object()) throw ToolError(tool_ + ": \"arguments\" must be an object, not " + kind_of(args->raw()));
    args_ = &args->raw();
    for (auto it = args_->begin(); it != args_->end(); ++it) {
      if (schema["properties"].contains(it.key())) continue;
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      const std::string near = ql::closest_word(it.key(), names);
      throw ToolError(tool_ + ": unknown argument " + json(it.key()).dump(-1, ' ', false, json::error_handler_t::replace) +
                      (near.empty() ? "" : " (did you mean \"" + near + "\"?)") +
                      (list.empty() ? "; this tool takes no arguments" : "; arguments: " + list));
    }
  }
  for (const json& r : schema["required"]) {
    const std::string key = r.get<std::string>();
    if (!find(key.c_str())) fail(key.c_str(), "is required");
  }
}

const json* Arguments::find(const char* key) const {
  if (!args_) return nullptr;
  const auto it = args_->find(key);
  return it == args_->end() || it->is_null() ? nullptr : &*it;
}

void Arguments::fail(const char* key, const std::string& what) const {
  throw ToolError(tool_ + ": argument \"" + key + "\" " + what);
}

std::optional<std::string> Arguments::text(const char* key) const {
  const json* v = find(key);
  if (!v) return std::nullopt;
  if (!v->is_string()) fail(key, std::string("must be a string, not ") + kind_of(*v));
  const std::string s = v->get<std::string>();
  if (s.find('\0') != std::string::npos) fail(key, "must not contain a NUL character");
  return s;
}

std::string Arguments::required_text(const char* key) const {
  const auto s = text(key);
  if (!s) fail(key, "is required");
  return *s;
}

std::optional<std::int64_t> Arguments::integer(const char* key, std::int64_t lo, std::int64_t hi) const {
  const json* v = find(key);
  if (!v) return std::nullopt;
  const std::string range = "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (!v->is_number_integer()) fail(key, range + ", not " + kind_of(*v));
  // nlohmann reads every non-negative integer as unsigned, up to 2^64 - 1.
  if (v->is_number_unsigned()) {
    const std::uint64_t u = v->get<std::uint64_t>();
    if (hi < 0 || u > static_cast<std::uint64_t>(hi)) fail(key, range + ", not " + std::to_string(u));
    if (static_cast<std::int64_t>(u) < lo) fail(key, range + ", not " + std::to_string(u));
    return static_cast<std::int64_t>(u);
  }
  const std::int64_t n = v->get<std::int64_t>();
  if (n < lo || n > hi) fail(key, range + ", not " + std::to_string(n));
  return n;
}

std::optional<bool> Arguments::boolean(const char* key) const {
  const json* v = find(key);
  if (!v) return std::nullopt;
  if (!v->is_boolean()) fail(key, std::string("must be true or false, not ") + kind_of(*v));
  return v->get<bool>();
}

std::optional<std::string> Arguments::text_or_integer(const char* key) const {
  const json* v = find(key);
  if (v && v->is_number_integer()) return v->dump();
  if (v && !v->is_string()) fail(key, std::string("must be a string or an integer, not ") + kind_of(*v));
  return text(key);
}

}  // namespace fsg::mcp
