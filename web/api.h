// The viewer's JSON endpoints as plain functions over a reader (web/README.md
// lists them). Each returns the response body or throws ApiError (4xx) /
// StoreError (mapped by the server); none of them writes.
#pragma once

#include "web/api_error.h"
#include "web/readers.h"

#include <nlohmann/json.hpp>

#include <optional>

namespace fsg::web {

// GET /api/scenes: every scene with its counts and the last frame an ingest committed.
nlohmann::json api_scenes(Reader& reader);
// GET /api/scenes/{id}/graph: the scene, its nodes with boxes, and its edges.
nlohmann::json api_graph(Reader& reader, const std::string& scene_id);
// GET /api/scenes/{id}/points?max=N: every node's points, decimated to at most N in all.
nlohmann::json api_points(Reader& reader, const std::string& scene_id, const Params& params, std::size_t default_max);
// GET /api/nodes/{id}: one node with its parents, children, candidate-parent
// distribution, the distribution's history over frames, and its observations.
nlohmann::json api_node(Reader& reader, const std::string& node_id);
// GET /api/query?q=FSGQL[&scene=S][&limit=N]: the query library's rows
// (fsg query --json). A query it refuses is a 400 with line, column and caret.
// `limits`: the ceilings the server gives each query (its memory share).
nlohmann::json api_query(Reader& reader, const Params& params, const ql::QueryLimits& limits = {});

// GET /api/look?q=FSGQL[&scene=S][&decided=P][&tentative=1][&min_p=P]: the
// undecided nodes of the answer and a camera pose to decide them (`fsg look
// --json`, planning/look.h), plus decided_probability and version. A query the
// library refuses is a 400 with line, column and caret, like api_query.
nlohmann::json api_look(Reader& reader, const Params& params, const ql::QueryLimits& limits = {});

// Scene ref (name or id) -> the scene, or 404 naming the scenes there are.
Scene find_scene_or_404(const Store& store, const std::string& name_or_id);

}  // namespace fsg::web
