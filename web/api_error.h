// Errors of the viewer's JSON endpoints: thrown inside a handler, turned by the
// server into an HTTP status with {"error": message}.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

namespace fsg::web {

class ApiError : public std::runtime_error {
 public:
  // `details` are extra fields of the error body (e.g. a query error's position).
  ApiError(int status, const std::string& message, nlohmann::json details = nlohmann::json::object())
      : std::runtime_error(message), status_(status), details_(std::move(details)) {}
  int status() const { return status_; }
  const nlohmann::json& details() const { return details_; }

 private:
  int status_;
  nlohmann::json details_;
};

// A request's query-string parameters (the last value wins when one repeats).
using Params = std::map<std::string, std::string>;

// A store id from a URL or parameter: a positive decimal integer, else a 400
// naming `what` and the text received.
std::int64_t parse_id(const std::string& text, const std::string& what);
// An optional non-negative count parameter, at most `max` (400 otherwise).
std::size_t count_param(const Params& params, const std::string& name, std::size_t fallback, std::size_t max);
// An optional flag parameter: "1" or "true", "0" or "false" (400 otherwise); absent: false.
bool flag_param(const Params& params, const std::string& name);

}  // namespace fsg::web
