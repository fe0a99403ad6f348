#include "ingest/sequence/safe_path.h"

#include <filesystem>
#include <stdexcept>

namespace fsg {

namespace fs = std::filesystem;

std::string unsafe_path_reason(const std::string& rel) {
  if (rel.empty()) return "is empty";
  if (rel.find('\0') != std::string::npos) return "contains a NUL character";
  const fs::path p(rel);
  if (p.is_absolute() || rel.front() == '/' || rel.front() == '\\') return "is absolute";
  if (rel.find('\\') != std::string::npos) return "contains a backslash";
  for (const auto& part : p)
    if (part == "..") return "contains '..'";
  return {};
}

std::string join_path(const std::string& folder, const std::string& rel) { return (fs::path(folder) / rel).string(); }

std::string inside_folder(const std::string& folder, const std::string& rel) {
  if (const std::string why = unsafe_path_reason(rel); !why.empty()) throw std::runtime_error("path " + why);
  const fs::path joined = fs::path(folder) / rel;
  std::error_code ec;
  const fs::path root = fs::canonical(folder, ec);
  if (ec) throw std::runtime_error("cannot resolve the folder '" + folder + "': " + ec.message());
  // Resolves every link of the existing part of the path (the rest is kept as written).
  const fs::path real = fs::weakly_canonical(joined, ec);
  if (ec) throw std::runtime_error("cannot be resolved: " + ec.message());
  const fs::path inside = real.lexically_relative(root);
  if (inside.empty() || *inside.begin() == "..")
    throw std::runtime_error("leaves the folder through a symbolic link (to '" + real.string() + "')");
  return joined.string();
}

std::string not_a_file_reason(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) return "is missing";
  if (std::filesystem::is_directory(st)) return "is a folder, not a file";
  if (!std::filesystem::is_regular_file(st)) return "is not a regular file";
  return "";
}

}  // namespace fsg
