// Paths inside a sequence folder: relative, no "..", no NUL, and after
// symbolic links are resolved still inside the folder, so a manifest (or a
// link planted in the folder) can never make a reader touch files outside it.
#pragma once

#include <string>

namespace fsg {

// Empty when `rel` is acceptable as written, else the reason ("is absolute",
// "contains '..'", "is empty", "contains a NUL character").
std::string unsafe_path_reason(const std::string& rel);
// folder / rel, as a string (no checks: for paths the reader made itself).
std::string join_path(const std::string& folder, const std::string& rel);
// folder / rel, after checking that with every symbolic link resolved it
// still lies inside the folder's real path; throws std::runtime_error ("leaves
// the folder through a symbolic link (to '/etc/passwd')") when not. A missing
// file passes (the caller reports it missing).
std::string inside_folder(const std::string& folder, const std::string& rel);
// Empty when `path` is a regular file (after links), else what it is instead:
// "is missing", "is a folder, not a file", "is not a regular file".
std::string not_a_file_reason(const std::string& path);

}  // namespace fsg
