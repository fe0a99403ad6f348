// What a scene holds, for the REPL's `.schema`: counts by role and edge kind,
// the labels of each role with their counts, and the scene's interactability
// map as it stands: which labels hang under which (child <- parent, as FSGQL
// chains one can paste), with edge counts.
#pragma once

#include "query/text_table.h"
#include "storage/store.h"

#include <string>

namespace fsg::cli {

std::string describe_scene(const Store& store, const Scene& scene);
// label, role, nodes: one row per (label, role) of the scene's active nodes.
ql::TextTable label_table(const Store& store, const Scene& scene);

}  // namespace fsg::cli
