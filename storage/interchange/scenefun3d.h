// Importer for the SceneFun3D functional graphs of the OpenFunGraph benchmark
// (one scene per file; format in ../shared/data/README.md and docs/interchange.md).
#pragma once

#include "engine/graph.h"

#include <string>

namespace fsg {

// Is an annotated relation a remote one (the child operates the parent from a
// distance: switch -> light, remote -> TV, outlet -> fridge)? See docs/interchange.md.
bool is_remote_relation(const std::string& child_label, const std::string& relation);

// Reads one scene file. Throws FormatError naming the file and field on bad input.
SceneGraph read_scenefun3d_text(const std::string& text, const std::string& source);
SceneGraph read_scenefun3d_file(const std::string& path);

}  // namespace fsg
