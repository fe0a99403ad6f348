// Reading a whole input file (text or binary), with errors that say which file and why.
#pragma once

#include <cstdint>
#include <string>

namespace fsg::io {

// Inputs above this size are refused rather than read (a JSON document takes
// several times its size in memory once parsed).
constexpr std::uint64_t kMaxInputBytes = std::uint64_t(1) << 30;  // 1 GiB

// The bytes of `path`. Throws InputError "'PATH' is a directory, not a file",
// "... does not exist", "... cannot be read: REASON", "... is larger than 1 GiB".
// `what` names the file's role in messages ("config file", ...); "" for none.
std::string read_file(const std::string& path, const std::string& what = "");

}  // namespace fsg::io
