// The fsg graph interchange format (JSON), version 1. See docs/interchange.md.
#pragma once

#include "engine/graph.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace fsg {

constexpr const char* kGraphFormatName = "fsg-graph";
constexpr int kGraphFormatVersion = 1;

// A malformed interchange file; the message names the file and the JSON path.
class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Serialises scene graphs. Geometry is written only when `with_geometry`.
std::string write_graph_json(const std::vector<SceneGraph>& graphs, bool with_geometry);
// Parses a document; `source` names it in error messages (usually the path).
std::vector<SceneGraph> read_graph_json(const std::string& text, const std::string& source);
std::vector<SceneGraph> read_graph_json_file(const std::string& path);

}  // namespace fsg
