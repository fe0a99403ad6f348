#include "storage/node_counts.h"

namespace fsg {

NodeCounts node_counts(const Store& store, SceneId scene) {
  NodeCounts c;
  for (const Node& n : store.nodes(scene)) {
    ++c.nodes;
    if (n.status == NodeStatus::Retired) ++c.retired;
    else if (n.tentative) ++c.tentative;
    else ++c.active;
  }
  return c;
}

std::string node_counts_text(const NodeCounts& c) {
  return std::to_string(c.active) + " active, " + std::to_string(c.tentative) + " tentative, " +
         std::to_string(c.retired) + " retired";
}

}  // namespace fsg
