// Paths inside a sequence folder: relative, no "..", so a manifest can never
// make a reader touch files outside its folder.
#pragma once

#include <string>

namespace fsg {

// Empty when `rel` is acceptable, else the reason ("is absolute", "contains '..'", "is empty").
std::string unsafe_path_reason(const std::string& rel);
// folder / rel, as a string.
std::string join_path(const std::string& folder, const std::string& rel);

}  // namespace fsg
