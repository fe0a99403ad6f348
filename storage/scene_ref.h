// A scene as a user names it: `--scene`, `in scene "..."`, Python's scene=,
// the viewer's `--scene` and query `scene=`. The rule, implemented once in
// Store::find_scene_by_name_or_id: '#N' is the scene with id N; otherwise
// the scene of that name, else (all digits, at most 18 of them) of that id.
// A bare number that is one scene's name and another's id throws StoreError
// (Invalid) naming both ("scene '2' is ambiguous: it is the name of scene #1
// and the id of scene 'chain'; write '#1' or '#2'").
#pragma once

#include "storage/store.h"

#include <string>

namespace fsg {

// The scene `ref` names, or StoreError NotFound listing the scenes: "no scene
// with id N" for '#N', "no scene named 'x'" otherwise. An ambiguous bare
// number throws Invalid (find_scene_by_name_or_id).
Scene get_scene_by_name_or_id(const Store& store, const std::string& ref);

}  // namespace fsg
