// A scene as a user names it (`--scene`, Python's scene=, the viewer's URLs),
// on top of Store::find_scene_by_name_or_id, the one place the rule lives.
#pragma once

#include "storage/store.h"

#include <string>

namespace fsg {

// The scene `ref` names, or StoreError NotFound listing the scenes: "no scene
// with id N" for '#N', "no scene named 'x'" otherwise. An ambiguous bare
// number throws Invalid (find_scene_by_name_or_id).
Scene get_scene_by_name_or_id(const Store& store, const std::string& ref);

}  // namespace fsg
