#include "cli/common.h"
#include "storage/scene_ref.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include <sys/ioctl.h>
#include <unistd.h>

namespace fsg::cli {

void require_database_file(const std::string& path) {
  Store::check_path(path);
  if (Store::is_server_address(path)) return;  // the server says whether the database exists
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw StoreError(StoreError::Kind::NotFound, "no database at '" + path + "' (make one with `fsg init " + path +
                                                     "`, `fsg import " + path + " FILE` or `fsg ingest " + path +
                                                     " SEQ`)");
}

// Read commands never write: no schema for an empty file, no migration (the
// store's message names `fsg init`, which migrates).
Store open_store_for_reading(const std::string& path) {
  require_database_file(path);
  OpenOptions o;
  o.mode = OpenOptions::Mode::ReadOnly;
  return Store::open(path, o);
}

Store open_store_for_writing(const std::string& path) {
  OpenOptions o;
  o.mode = OpenOptions::Mode::ReadWrite;
  return Store::open(path, o);
}

std::size_t stdout_terminal_width() {
  if (!isatty(STDOUT_FILENO)) return 0;
  winsize ws{};
  if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
  if (const char* c = std::getenv("COLUMNS")) {
    char* end = nullptr;
    const long n = std::strtol(c, &end, 10);
    if (end != c && *end == '\0' && n > 0 && n < 100000) return static_cast<std::size_t>(n);
  }
  return 80;
}

std::size_t table_width_option(const Args& a) {
  if (a.value("width")) {
    const long long n = a.int_or("width", 0);
    if (n < 0 || n > 100000) throw UsageError("fsg " + a.command() + ": --width must be between 0 and 100000");
    return static_cast<std::size_t>(n);
  }
  return stdout_terminal_width();
}

bool world_frame_option(const Args& a) {
  const std::string frame = a.value_or("frame", "scene");
  if (frame != "scene" && frame != "world")
    throw UsageError("fsg " + a.command() + ": unknown --frame '" + frame + "' (expected scene or world)");
  return frame == "world";
}

Scene resolve_scene(const Store& store, const std::optional<std::string>& ref) {
  if (ref) {
    return get_scene_by_name_or_id(store, *ref);  // throws with the list of scenes
  }
  const auto all = store.scenes();
  if (all.size() == 1) return all.front();
  if (all.empty()) throw StoreError(StoreError::Kind::NotFound, "'" + store.path() + "' has no scenes");
  std::string names;
  for (const Scene& s : all) names += (names.empty() ? "" : ", ") + s.name;
  // Exit 1, not 2: the command line is well-formed, the database decides (docs/cli.md).
  throw CommandError("'" + store.path() + "' has " + std::to_string(all.size()) + " scenes; pick one with --scene (" +
                     names + ")");
}

Node resolve_node(const Store& store, const std::string& ref, const std::optional<Scene>& scene) {
  // '#12' is node 12, as queries write it (`show #12`); never an external id.
  if (ref.size() > 1 && ref[0] == '#' && ref.size() < 20 && ref.find_first_not_of("0123456789", 1) == std::string::npos) {
    if (auto n = store.find_node(std::stoll(ref.substr(1))))
      if (!scene || n->scene_id == scene->id) return *n;
    throw StoreError(StoreError::Kind::NotFound, "no node with id " + ref.substr(1) +
                                                     (scene ? " in scene '" + scene->name + "'" : std::string()));
  }
  if (!ref.empty() && ref.size() < 19 && ref.find_first_not_of("0123456789") == std::string::npos) {
    if (auto n = store.find_node(std::stoll(ref)))
      if (!scene || n->scene_id == scene->id) return *n;
  }
  std::vector<Node> found;
  for (const Scene& s : store.scenes()) {
    if (scene && s.id != scene->id) continue;
    if (auto n = store.find_node_by_external_id(s.id, ref)) found.push_back(*n);
  }
  if (found.size() == 1) return found.front();
  if (found.empty())
    throw StoreError(StoreError::Kind::NotFound,
                     "no node '" + ref + "'" + (scene ? " in scene '" + scene->name + "'" : std::string()) +
                         " (use a numeric id, #id or an external id)");
  throw CommandError("node '" + ref + "' is ambiguous: it is an external id in " + std::to_string(found.size()) +
                   " scenes; pick one with --scene");
}

std::string missing_scene_message(const std::string& wanted, const std::vector<std::string>& scenes) {
  std::string list;
  for (const std::string& n : scenes) list += (list.empty() ? "" : ", ") + n;
  return "no scene '" + wanted + "' in the database (scenes: " + (list.empty() ? "none" : list) + ")";
}

std::string scene_choice_hint(const std::string& error, const std::string& how) {
  const bool choose = error.rfind("the database holds ", 0) == 0 && error.find("choose one with") != std::string::npos;
  return choose ? " or " + how : "";
}

void require_known_scene(const ql::Result& r, const ql::Connection& conn) {
  const std::vector<std::string> scenes = conn.scenes();
  if (r.all_scenes()) {  // `in all scenes` fails only on a database without scenes
    if (scenes.empty()) throw CommandError(r.note());
    return;
  }
  if (std::find(scenes.begin(), scenes.end(), r.scene()) == scenes.end()) throw CommandError(r.note());
}

ql::OutputMode output_mode(const Args& a, ql::OutputMode fallback) {
  const auto f = a.value("format");
  if (!f) return a.has("json") ? ql::OutputMode::Json : fallback;
  const auto m = ql::parse_output_mode(*f);
  if (!m) throw UsageError("fsg " + a.command() + ": unknown --format '" + *f + "' (expected " + ql::output_mode_list() + ")");
  if (a.has("json") && *m != ql::OutputMode::Json)
    throw UsageError("fsg " + a.command() + ": --json and --format " + *f + " contradict each other");
  return *m;
}

nlohmann::json vec_json(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

void print_json(const nlohmann::json& j) { std::cout << j.dump(2) << "\n"; }

}  // namespace fsg::cli
