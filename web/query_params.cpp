#include "web/query_params.h"

#include <algorithm>
#include <cstdlib>
#include <regex>

namespace fsg::web {

const std::string& query_text_param(const Params& params) {
  const auto q = params.find("q");
  if (q == params.end() || q->second.find_first_not_of(" \t\r\n") == std::string::npos)
    throw ApiError(400, "missing query: pass the FSGQL statement as parameter q");
  if (q->second.size() > kMaxQueryLength)
    throw ApiError(400, "query is " + std::to_string(q->second.size()) + " bytes; the viewer runs at most " +
                            std::to_string(kMaxQueryLength));
  return q->second;
}

ql::QueryOptions query_options_of(const Params& params, const ql::QueryLimits& limits) {
  ql::QueryOptions options;
  options.limits = limits;
  if (auto s = params.find("scene"); s != params.end() && !s->second.empty()) options.scene = s->second;
  options.include_tentative = flag_param(params, "tentative");
  // The edge cut (`fsg query --min-p`): the page's "min p" control.
  if (auto m = params.find("min_p"); m != params.end() && !m->second.empty()) {
    char* end = nullptr;
    const double p = std::strtod(m->second.c_str(), &end);
    if (end != m->second.c_str() + m->second.size() || !(p >= 0.0 && p <= 1.0))
      throw ApiError(400, "min_p must be a probability in [0, 1], got '" + m->second + "'");
    options.min_p = p;
  }
  // An empty answer's note names the page's own control, not the CLI's flag.
  options.tentative_hint = "the \"include tentative\" box";
  return options;
}

nlohmann::json query_error_position(const std::string& error) {
  static const std::regex head(R"(^line (\d+), column (\d+): ([^\n]*))");
  std::smatch m;
  if (!std::regex_search(error, m, head))
    return {{"message", error}, {"line", nullptr}, {"column", nullptr}, {"length", nullptr}};
  const std::string carets = error.substr(error.find_last_of('\n') + 1);
  const auto length = std::count(carets.begin(), carets.end(), '^');
  return {{"message", m[3].str()},
          {"line", std::stoi(m[1].str())},
          {"column", std::stoi(m[2].str())},
          {"length", std::max<std::ptrdiff_t>(1, length)}};
}

}  // namespace fsg::web
