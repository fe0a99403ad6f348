// A query result as the `query` tool returns it: compact rows for a language
// model (numbers rounded to 0.1 mm / 1e-4, one readable path per row) rather
// than `fsg query --json`'s full document.
#pragma once

#include "fsg/query.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace fsg::mcp {

// Each row's and alternative's path is the CLI table's (ql::readable_path,
// query/format.h): "handle #5 <-0.85 "pull to open or close" drawer #4 <-0.85
// cabinet #1".
// {"scene", "kind", "frame", "count" (rows before the limit, or the count),
// "returned", "truncated" (the `limit` the query ran with left rows out), "rows": [{id, external_id, label, role,
// confidence, existence, tentative, centroid, box_min, box_max, approach:
// {front, source}, relation, path, path_ids}] [, "note"] [, "text"]}, where
// a row's relation is that of the edge from its node up to its parent on the
// path ("" without one), the affordance ("pull to open or close").
nlohmann::json answer_json(const ql::Result& r, std::optional<std::size_t> limit);

}  // namespace fsg::mcp
