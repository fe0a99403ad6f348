// A scene's nodes by state, worded one way everywhere: the ingest summary,
// `fsg scenes`, `fsg stats`, the REPL's `.schema`, Python's db.node_counts()
// and the viewer's scene list (/api/scenes; its page words them the same).
//
//   active     what queries answer (`count *`)
//   tentative  existence below the ingest's threshold: answered with --tentative
//   retired    merged into another node; kept so that `fsg show OLD` says where
//
// nodes = active + tentative + retired: every node row of the scene.
#pragma once

#include "storage/store.h"

#include <cstdint>
#include <string>

namespace fsg {

struct NodeCounts {
  std::int64_t nodes{0}, active{0}, tentative{0}, retired{0};
};

NodeCounts node_counts(const Store& store, SceneId scene);
// "54 active, 4 tentative, 24 retired"
std::string node_counts_text(const NodeCounts& c);

}  // namespace fsg
