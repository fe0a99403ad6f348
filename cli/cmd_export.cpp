// `fsg export`.
#include "cli/command.h"
#include "cli/common.h"
#include "storage/interchange/exporters.h"
#include "storage/interchange/graph_json.h"
#include "storage/scene_frame.h"

#include <fstream>
#include <iostream>

namespace fsg::cli {

Command export_command() {
  CommandSpec spec{"export",
                   "DB --scene S --format json|dot|ply -o OUT [--frame scene|world]",
                   "Export one scene: json (the fsg interchange format, re-importable), dot\n"
                   "(Graphviz picture of the hierarchy) or ply (node points coloured by role).\n"
                   "Geometry is in the scene's gravity-aligned frame, or with --frame world in the\n"
                   "world frame of the sequence it was ingested from (docs/storage.md).",
                   {{"scene", "S", "scene name or id (default: the only scene)"},
                    {"format", "FMT", "json, dot or ply (default: json)"},
                    {"output", "OUT", "output file; - for standard output (default: -)", 'o'},
                    {"geometry", "", "json: include node points"},
                    {"frame", "F", "scene (default: as stored) or world (the sequence's own frame)"}},
                   1,
                   1};
  return {spec, [](const Args& a) {
            const std::string format = a.value_or("format", "json");
            if (format != "json" && format != "dot" && format != "ply")
              throw UsageError("fsg export: unknown --format '" + format + "' (expected json, dot or ply)");
            Store store = open_store_for_reading(a.positional(0));
            const Scene scene = resolve_scene(store, a.value("scene"));
            const bool geometry = format == "ply" || a.has("geometry");
            const std::string frame = a.value_or("frame", "scene");
            if (frame != "scene" && frame != "world")
              throw UsageError("fsg export: unknown --frame '" + frame + "' (expected scene or world)");
            const bool world = frame == "world";
            SceneGraph g = store.read_scene_graph(scene.id, geometry);
            std::string text;
            if (format == "json") {
              text = write_graph_json({g}, geometry, world ? GeometryFrame::World : GeometryFrame::Scene);
            } else {
              if (world) scene_to_world(g);
              text = format == "dot" ? export_dot(g) : export_ply(g);
            }
            const std::string out = a.value_or("output", "-");
            if (out == "-") {
              std::cout << text;
            } else {
              std::ofstream f(out, std::ios::binary);
              if (!f || !(f << text) || !f.flush()) throw StoreError(StoreError::Kind::Io, "cannot write '" + out + "'");
              std::cerr << "exported scene '" << scene.name << "' (" << g.nodes.size() << " nodes) to " << out << "\n";
            }
            return kExitOk;
          }};
}

}  // namespace fsg::cli
