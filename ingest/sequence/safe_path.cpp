#include "ingest/sequence/safe_path.h"

#include <filesystem>

namespace fsg {

std::string unsafe_path_reason(const std::string& rel) {
  if (rel.empty()) return "is empty";
  const std::filesystem::path p(rel);
  if (p.is_absolute() || rel.front() == '/' || rel.front() == '\\') return "is absolute";
  if (rel.find('\\') != std::string::npos) return "contains a backslash";
  for (const auto& part : p)
    if (part == "..") return "contains '..'";
  return {};
}

std::string join_path(const std::string& folder, const std::string& rel) {
  return (std::filesystem::path(folder) / rel).string();
}

}  // namespace fsg
