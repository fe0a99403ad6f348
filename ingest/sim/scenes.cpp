#include "ingest/sim/scenes.h"

#include <stdexcept>

namespace fsg::sim {

const std::vector<std::string>& scene_kinds() {
  static const std::vector<std::string> k = {"kitchen", "bedroom", "tabletop"};
  return k;
}

SimScene make_scene(const std::string& kind, std::uint64_t seed) {
  if (kind == "kitchen") return make_kitchen(seed);
  if (kind == "bedroom") return make_bedroom(seed);
  if (kind == "tabletop") return make_tabletop(seed);
  throw std::invalid_argument("unknown scene kind '" + kind + "' (expected kitchen, bedroom or tabletop)");
}

}  // namespace fsg::sim
