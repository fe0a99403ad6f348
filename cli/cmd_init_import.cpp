// `fsg init` and `fsg import`.
#include "cli/command.h"
#include "cli/common.h"
#include "storage/interchange/graph_json.h"
#include "storage/interchange/hhofg_map.h"
#include "storage/interchange/scenefun3d.h"

#include "io/file.h"
#include "io/json_reader.h"

#include <iostream>

namespace fsg::cli {
namespace {

std::string read_input(const std::string& path) {
  std::string text;
  try {
    text = io::read_file(path);
  } catch (const io::InputError& e) {
    throw FormatError(e.what());
  }
  // `fsg import DB OTHER.fsg`: the JSON reader would only say "not valid JSON ... last read 'S'".
  if (text.compare(0, 16, std::string("SQLite format 3\0", 16)) == 0)
    throw FormatError(path + ": is an SQLite database (an fsg database?), not a graph file; import reads fsg-graph "
                             "JSON or SceneFun3D JSON (`fsg export DB` writes the first)");
  return text;
}

// Sniffs the format from the document itself when --format is not given.
std::string detect_format(const std::string& text, const std::string& path) {
  try {
    const io::Document doc = io::Document::parse(text, path);
    const io::Value root = doc.root();
    if (root.is_object() && root.has("format") && root.at("format").is_string() &&
        root.at("format").text() == kGraphFormatName)
      return "fsg";
    if (root.is_object() && root.has("node_list")) return "scenefun3d";
  } catch (const io::InputError& e) {
    throw FormatError(e.what());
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
                   "DB FILE... [--format fsg|scenefun3d|hhofg] [--scene NAME] [--replace]",
                   "Import graphs into DB (created if missing). All files go in one transaction:\n"
                   "either every scene is imported or none is. A FILE may be the seed paper's\n"
                   "reference map folder (map_nodes.json + .npz, final_hierarchical_graph.json).",
                   {{"format", "FMT", "fsg (interchange JSON), scenefun3d or hhofg (a map folder); default: detected"},
                    {"scene", "NAME", "name of the imported scene (one scene only)"},
                    {"replace", "", "replace scenes that already exist under the same name"}},
                   2,
                   SIZE_MAX};
  return {spec, [](const Args& a) {
            std::vector<SceneGraph> graphs;
            std::vector<std::string> origin;  // per graph: "FILE: JSON path of its name"
            for (std::size_t i = 1; i < a.positionals().size(); ++i) {
              const std::string& path = a.positional(i);
              // The reference map is a folder of files, not one document.
              if (a.value_or("format", is_hhofg_map(path) ? "hhofg" : "") == "hhofg") {
                graphs.push_back(read_hhofg_map(path));
                origin.push_back(path + ": its folder name");
                continue;
              }
              const std::string text = read_input(path);
              const std::string format = a.has("format") ? *a.value("format") : detect_format(text, path);
              if (format == "fsg") {
                std::size_t k = 0;
                for (SceneGraph& g : read_graph_json(text, path)) {
                  graphs.push_back(std::move(g));
                  origin.push_back(path + ": scenes[" + std::to_string(k++) + "].name");
                }
              } else if (format == "scenefun3d") {
                graphs.push_back(read_scenefun3d_text(text, path));
                origin.push_back(path + ": scene_id");
              } else {
                throw UsageError("fsg import: unknown --format '" + format + "' (expected fsg, scenefun3d or hhofg)");
              }
            }
            // One name twice among the files is the input's fault, not the database's.
            for (std::size_t i = 0; i < graphs.size(); ++i)
              for (std::size_t k = 0; k < i; ++k)
                if (graphs[i].scene.name == graphs[k].scene.name)
                  throw FormatError(origin[i] + ": scene '" + graphs[i].scene.name + "' is also imported from " +
                                    origin[k]);
            if (auto name = a.value("scene")) {
              if (graphs.size() != 1)
                throw UsageError("fsg import: --scene names one scene, but the files hold " +
                                 std::to_string(graphs.size()));
              graphs.front().scene.name = *name;
            }
            OpenOptions o;
            o.mode = OpenOptions::Mode::Create;
            o.verify = true;  // a corrupted database is refused before anything is written to it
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
