#include "storage/scene_ref.h"

namespace fsg {

Scene get_scene_by_name_or_id(const Store& store, const std::string& ref) {
  if (auto s = store.find_scene_by_name_or_id(ref)) return *s;
  if (ref.size() > 1 && ref[0] == '#') {
    std::string known;
    for (const Scene& sc : store.scenes()) known += (known.empty() ? "" : ", ") + ("#" + std::to_string(sc.id) + " " + sc.name);
    throw StoreError(StoreError::Kind::NotFound, "no scene with id " + ref.substr(1) + " in '" + store.path() + "'" +
                                                     (known.empty() ? " (it has no scenes)" : " (scenes: " + known + ")"));
  }
  return store.get_scene(ref);  // throws NotFound with the list of scenes
}

}  // namespace fsg
