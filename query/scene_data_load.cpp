// Reading a scene snapshot from the store (kept apart so the fuzzer can build
// scene_data.cpp without SQLite).
#include "query/scene_data.h"

namespace fsg::ql {

SceneData SceneData::load(const Store& store, const Scene& scene) {
  return build(scene, store.nodes(scene.id), store.edges(scene.id), store.scene_observations(scene.id),
               store.scene_label_votes(scene.id));
}

}  // namespace fsg::ql
