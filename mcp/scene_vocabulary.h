// What an agent needs to write queries about a scene: its node counts, the
// labels of each role with their counts, and the links between labels (child
// <- parent, as FSGQL it can paste) with the edges' relation texts (the
// affordances: "pull to open or close"). Counted over what a query answers by
// default: active nodes (tentative ones are counted apart) and the edges that
// pass the default edge rule (confirmed or p >= 0.5).
#pragma once

#include "storage/store.h"

#include <nlohmann/json.hpp>

namespace fsg::mcp {

// {"scene", "id", "source", "nodes": {active, tentative, retired, object,
// carrier, unit}, "labels": [{label, role, nodes[, tentative]}], "links":
// [{query, child, parent, kind, edges, relations: [{text, edges}]}],
// "edges_below_default_rule"}
nlohmann::json scene_vocabulary(const Store& store, const Scene& scene);

// A label as an FSGQL term: bare when it is one plain word, else quoted.
std::string label_term(const std::string& label);
// An FSGQL string literal (the grammar's STRING): `"`, a backslash before each
// `"` and `\`, `"`.
std::string fsgql_string(const std::string& text);

}  // namespace fsg::mcp
