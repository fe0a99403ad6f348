// /api/look: `fsg look --json` for the page's "Look" button: the undecided
// nodes of a query's answer and a camera pose to decide them, from the same
// library call (planning/look.h) over this request's reader.
#include "web/api.h"

#include "planning/look_json.h"
#include "web/query_params.h"

#include <cstdlib>

namespace fsg::web {
namespace {

// Parameter decided: the bar of `fsg look --decided`, a number in (0, 1].
double decided_param(const Params& params, double fallback) {
  const auto it = params.find("decided");
  if (it == params.end() || it->second.empty()) return fallback;
  char* end = nullptr;
  const double p = std::strtod(it->second.c_str(), &end);
  if (end != it->second.c_str() + it->second.size() || !(p > 0.0 && p <= 1.0))
    throw ApiError(400, "parameter 'decided' must be a probability in (0, 1], got '" +
                            (it->second.size() > 40 ? it->second.substr(0, 40) + "..." : it->second) + "'");
  return p;
}

}  // namespace

nlohmann::json api_look(Reader& reader, const Params& params, const ql::QueryLimits& limits) {
  const std::string& q = query_text_param(params);
  const ql::QueryOptions options = query_options_of(params, limits);
  LookSettings settings;
  settings.decided_probability = decided_param(params, settings.decided_probability);
  // Named here so the message names the parameter (the library's says only "no scene").
  if (options.scene) {
    try {
      find_scene_or_404(reader.store, *options.scene);
    } catch (const ApiError& e) {
      throw ApiError(400, std::string("parameter 'scene': ") + e.what());
    }
  }
  LookAnswer answer;
  try {
    answer = look(reader.queries, reader.store, q, options, settings);
  } catch (const LookError& e) {
    // A refused query keeps the query library's caret text and its position.
    throw ApiError(400, e.what(), query_error_position(e.what()));
  }
  nlohmann::json out = look_answer_json(answer);
  out["decided_probability"] = settings.decided_probability;
  out["version"] = reader.version;
  return out;
}

}  // namespace fsg::web
