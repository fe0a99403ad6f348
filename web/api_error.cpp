#include "web/api_error.h"

#include <limits>

namespace fsg::web {
namespace {

// Shows a bad value in a message without echoing a whole oversized parameter.
std::string shown(const std::string& text) {
  return "'" + (text.size() > 40 ? text.substr(0, 40) + "..." : text) + "'";
}

bool all_digits(const std::string& text) {
  return !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

std::int64_t parse_id(const std::string& text, const std::string& what) {
  // 18 digits always fit an int64; longer ids do not exist in any store.
  if (!all_digits(text) || text.size() > 18 || std::stoll(text) == 0)
    throw ApiError(400, what + " must be a positive integer, got " + shown(text));
  return std::stoll(text);
}

std::size_t count_param(const Params& params, const std::string& name, std::size_t fallback, std::size_t max) {
  const auto it = params.find(name);
  if (it == params.end()) return fallback;
  if (!all_digits(it->second) || it->second.size() > 18 || std::stoull(it->second) > max)
    throw ApiError(400, "parameter '" + name + "' must be an integer from 0 to " + std::to_string(max) + ", got " +
                            shown(it->second));
  return static_cast<std::size_t>(std::stoull(it->second));
}

bool flag_param(const Params& params, const std::string& name) {
  const auto it = params.find(name);
  if (it == params.end()) return false;
  if (it->second == "1" || it->second == "true") return true;
  if (it->second == "0" || it->second == "false") return false;
  throw ApiError(400, "parameter '" + name + "' must be 1 or 0 (true or false), got " + shown(it->second));
}

}  // namespace fsg::web
