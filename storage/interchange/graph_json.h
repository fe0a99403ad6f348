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

// Which coordinates a file's geometry is written in: the scene frame it is
// stored in (the default; exact round trip), or the world frame of the
// sequence it came from (the scene's world_to_scene undone; the file keeps the
// rotation and says "frame": "world", so reading it returns the scene frame).
enum class GeometryFrame { Scene, World };

// Serialises scene graphs. Geometry is written only when `with_geometry`.
std::string write_graph_json(const std::vector<SceneGraph>& graphs, bool with_geometry,
                             GeometryFrame frame = GeometryFrame::Scene);
// Parses a document; `source` names it in error messages (usually the path).
// Graphs always come back in their scene frame (a "world" file is rotated by
// its world_to_scene).
std::vector<SceneGraph> read_graph_json(const std::string& text, const std::string& source);
std::vector<SceneGraph> read_graph_json_file(const std::string& path);

}  // namespace fsg
