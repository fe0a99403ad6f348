#include "engine/labels/label_files.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fsg {
namespace {

bool read_file(const std::string& path, std::string& out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  f.seekg(0, std::ios::end);
  const std::streamoff size = f.tellg();
  if (size < 0) return false;
  out.resize(static_cast<std::size_t>(size));
  f.seekg(0, std::ios::beg);
  return static_cast<bool>(f.read(out.data(), size)) || size == 0;
}

}  // namespace

std::string default_wordnet_dir() {
  const char* env = std::getenv("FSG_WORDNET_DIR");
  return env && *env ? std::string(env) : std::string("/usr/share/wordnet");
}

std::shared_ptr<const WordNetNouns> load_wordnet(const std::string& dir) {
  std::string index, data, exc;
  if (!read_file(dir + "/index.noun", index)) throw std::runtime_error("cannot read " + dir + "/index.noun");
  if (!read_file(dir + "/data.noun", data)) throw std::runtime_error("cannot read " + dir + "/data.noun");
  read_file(dir + "/noun.exc", exc);  // optional: without it morphy uses its rules only
  try {
    return std::make_shared<const WordNetNouns>(std::move(index), std::move(data), std::move(exc));
  } catch (const std::exception& e) {
    throw std::runtime_error(dir + "/" + e.what());
  }
}

std::shared_ptr<const LabelEmbeddings> load_label_embeddings(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read embeddings file " + path);
  return std::make_shared<const LabelEmbeddings>(LabelEmbeddings::parse(f, path));
}

}  // namespace fsg
