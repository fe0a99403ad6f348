// /api/query: FSGQL through the query library, the same rows as `fsg query --json`.
#include "web/api.h"

#include "query/format.h"
#include "web/query_params.h"

namespace fsg::web {

nlohmann::json api_query(Reader& reader, const Params& params, const ql::QueryLimits& limits) {
  const std::string& q = query_text_param(params);
  ql::QueryOptions options = query_options_of(params, limits);
  if (params.count("limit")) options.limit = count_param(params, "limit", 0, 1'000'000);  // absent: every row
  const ql::Result r = reader.queries.execute(q, options);
  if (!r.ok()) throw ApiError(400, r.error(), query_error_position(r.error()));
  nlohmann::json out = ql::result_json(r);
  out["version"] = reader.version;
  return out;
}

}  // namespace fsg::web
