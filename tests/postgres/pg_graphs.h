// Helpers of the server tests: a database with the role grants, and a scene's
// fsg-graph JSON with ids renumbered by rank (scenes written side by side on
// one server get interleaved ids; the graph is the same).
#pragma once

#include "storage/store.h"

#include <string>

namespace fsg::test {

// A new database on the test server with the schema (made by fsg_admin) and
// the grants of scripts/pg-roles.sql; its address as fsg_admin.
std::string pg_database_with_roles();
// The scene's fsg-graph JSON (with geometry) with its scene id and every node
// id replaced by its rank among the scene's ids, and its merges after it.
std::string ranked_graph_json(const Store& store, SceneId scene);

}  // namespace fsg::test
