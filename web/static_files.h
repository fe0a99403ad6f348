// The page's files, read once at start from the installed assets folder and
// served from memory: only files that exist there can be asked for, so no
// request path ever reaches the file system.
#pragma once

#include <map>
#include <optional>
#include <string>

namespace fsg::web {

struct StaticFile {
  std::string content;
  std::string mime;
};

class StaticFiles {
 public:
  // Reads every file under `dir`; throws std::runtime_error when `dir` has no index.html.
  explicit StaticFiles(const std::string& dir);
  // "/" is index.html; other paths are the files' paths relative to dir.
  const StaticFile* find(const std::string& url_path) const;
  std::size_t size() const { return files_.size(); }

 private:
  std::map<std::string, StaticFile> files_;
};

}  // namespace fsg::web
