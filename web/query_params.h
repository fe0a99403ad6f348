// The query parameters /api/query and /api/look share: the FSGQL text, the
// scene, "include tentative" and the edge cut, checked the same way for both,
// and a refused query's position for the page's query box.
#pragma once

#include "fsg/query.h"
#include "web/api_error.h"

#include <nlohmann/json.hpp>

#include <string>

namespace fsg::web {

// Longest query text the viewer runs (a query box holds one statement).
constexpr std::size_t kMaxQueryLength = 4000;

// Parameter q: present, not blank, at most kMaxQueryLength bytes (400 otherwise).
const std::string& query_text_param(const Params& params);
// scene (as given: the query library resolves it), tentative and min_p, the
// server's limits, and an empty answer's note naming the page's box.
ql::QueryOptions query_options_of(const Params& params, const ql::QueryLimits& limits);
// A refused query's {message, line, column, length}, from the query library's
// "line L, column C: MESSAGE\n  QUERY\n  ^^^" (nulls when it has no position).
nlohmann::json query_error_position(const std::string& error);

}  // namespace fsg::web
