// libFuzzer target: the fsg-graph importer (storage/interchange/graph_json).
// Every input must either be refused with FormatError or read into graphs
// that export and re-import to the same export (the format's exact round trip).
#include "storage/interchange/graph_json.h"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<fsg::SceneGraph> graphs;
  try {
    graphs = fsg::read_graph_json(text, "fuzz.json");
  } catch (const fsg::FormatError&) {
    return 0;
  }
  const std::string once = fsg::write_graph_json(graphs, true);
  const std::string twice = fsg::write_graph_json(fsg::read_graph_json(once, "export.json"), true);
  if (once != twice) std::abort();  // an accepted graph must round-trip exactly
  return 0;
}
