// libFuzzer target: the SceneFun3D importer (storage/interchange/scenefun3d).
// Every input must be refused with FormatError or give a graph whose edges
// refer to its own nodes and whose boxes are not empty.
#include "storage/interchange/graph_json.h"
#include "storage/interchange/scenefun3d.h"

#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fsg::SceneGraph g;
  try {
    g = fsg::read_scenefun3d_text(text, "fuzz.json");
  } catch (const fsg::FormatError&) {
    return 0;
  }
  std::set<fsg::NodeId> ids;
  for (const fsg::Node& n : g.nodes) {
    if (n.box.is_empty() || !n.centroid.allFinite()) std::abort();
    ids.insert(n.id);
  }
  for (const fsg::Edge& e : g.edges)
    if (!ids.count(e.child_id) || !ids.count(e.parent_id) || e.child_id == e.parent_id) std::abort();
  if (fsg::find_parent_cycle(g.nodes, g.edges)) std::abort();
  return 0;
}
