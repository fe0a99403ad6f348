// `fsg init` and `fsg import`.
#include "cli/command.h"
#include "cli/common.h"
#include "storage/interchange/graph_json.h"
#include "storage/interchange/scenefun3d.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fsg::cli {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError("cannot read '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Sniffs the format from the document itself when --format is not given.
std::string detect_format(const std::string& text, const std::string& path) {
  try {
    const auto j = nlohmann::json::parse(text);
    if (j.is_object() && j.value("format", "") == kGraphFormatName) return "fsg";
    if (j.is_object() && j.contains("node_list")) return "scenefun3d";
  } catch (const nlohmann::json::parse_error& e) {
    throw FormatError(path + ": not valid JSON: " + e.what());
  }
  throw FormatError(path + ": cannot tell its format (neither an fsg-graph nor a SceneFun3D scene); use --format");
}

}  // namespace

Command init_command() {
  return {{"init", "DB", "Create an empty fsg database (a no-op on an existing fsg database).", {}, 1, 1},
          [](const Args& a) {
            OpenOptions o;
            o.mode = OpenOptions::Mode::Create;
            Store s = Store::open(a.positional(0), o);
            std::cout << "fsg database '" << s.path() << "' ready (schema version " << s.schema_version() << ")\n";
            return kExitOk;
          }};
}

Command import_command() {
  CommandSpec spec{"import",
                   "DB FILE... [--format fsg|scenefun3d] [--scene NAME] [--replace]",
                   "Import graphs into DB (created if missing). All files go in one transaction:\n"
                   "either every scene is imported or none is.",
                   {{"format", "FMT", "fsg (interchange JSON) or scenefun3d; default: detected"},
                    {"scene", "NAME", "name of the imported scene (one scene only)"},
                    {"replace", "", "replace scenes that already exist under the same name"}},
                   2,
                   SIZE_MAX};
  return {spec, [](const Args& a) {
            std::vector<SceneGraph> graphs;
            for (std::size_t i = 1; i < a.positionals().size(); ++i) {
              const std::string& path = a.positional(i);
              const std::string text = read_file(path);
              const std::string format = a.value_or("format", detect_format(text, path));
              if (format == "fsg") {
                for (SceneGraph& g : read_graph_json(text, path)) graphs.push_back(std::move(g));
              } else if (format == "scenefun3d") {
                graphs.push_back(read_scenefun3d_text(text, path));
              } else {
                throw UsageError("fsg import: unknown --format '" + format + "' (expected fsg or scenefun3d)");
              }
            }
            if (auto name = a.value("scene")) {
              if (graphs.size() != 1)
                throw UsageError("fsg import: --scene names one scene, but the files hold " +
                                 std::to_string(graphs.size()));
              graphs.front().scene.name = *name;
            }
            OpenOptions o;
            o.mode = OpenOptions::Mode::Create;
            Store store = Store::open(a.positional(0), o);
            Store::Transaction tx(store);
            for (const SceneGraph& g : graphs) {
              if (auto existing = store.find_scene(g.scene.name)) {
                if (!a.has("replace"))
                  throw StoreError(StoreError::Kind::Invalid, "scene '" + g.scene.name + "' already exists in '" +
                                                                  store.path() + "' (use --replace to overwrite it)");
                store.delete_scene(existing->id);
              }
              store.write_scene_graph(g);
            }
            tx.commit();
            for (const SceneGraph& g : graphs)
              std::cout << "imported scene '" << g.scene.name << "': " << g.nodes.size() << " nodes, " << g.edges.size()
                        << " edges\n";
            return kExitOk;
          }};
}

}  // namespace fsg::cli
