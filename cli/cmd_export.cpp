// `fsg export`.
#include "cli/command.h"
#include "cli/common.h"
#include "cli/export_view.h"
#include "cli/graphviz.h"
#include "cli/output_file.h"
#include "storage/interchange/exporters.h"
#include "storage/interchange/graph_json.h"
#include "storage/scene_frame.h"

#include <unistd.h>

#include <iostream>
#include <map>
#include <optional>

namespace fsg::cli {

Command export_command() {
  CommandSpec spec{"export",
                   "DB [--scene S] [--format json|dot|svg|png|ply] [-o OUT] [--geometry] [--frame scene|world] [--tentative] [--retired]",
                   "Export one scene: json (the fsg interchange format, re-importable), dot\n"
                   "(Graphviz text of the hierarchy: each object a cluster with its parts), svg or\n"
                   "png (that picture rendered by Graphviz's dot, which must be installed) or ply\n"
                   "(node points coloured by role). Geometry is in the scene's gravity-aligned\n"
                   "frame, or with --frame world in the world frame of the sequence it was ingested\n"
                   "from (docs/storage.md). The pictures and ply draw the nodes queries answer;\n"
                   "--tentative and --retired add those nodes, marked (json always holds every node).\n"
                   "png is binary: it needs -o FILE when standard output is a terminal.",
                   {{"scene", "S", "scene name or id (default: the only scene)"},
                    {"format", "FMT", "json, dot, svg, png or ply (default: json)"},
                    {"output", "OUT", "output file; - for standard output (default: -)", 'o'},
                    {"geometry", "", "json: include node points"},
                    {"frame", "F", "scene (default: as stored) or world (the sequence's own frame)"},
                    {"tentative", "", "dot, svg, png, ply: also draw tentative nodes (dotted, grey; faded in ply)"},
                    {"retired", "", "dot, svg, png, ply: also draw retired (merged) nodes (dashed, grey; faded in ply)"}},
                   1,
                   1};
  return {spec, [](const Args& a) {
            const std::string format = a.value_or("format", "json");
            const bool picture = format == "svg" || format == "png";
            if (format != "json" && format != "dot" && format != "ply" && !picture)
              throw UsageError("fsg export: unknown --format '" + format + "' (expected json, dot, svg, png or ply)");
            const bool world = world_frame_option(a);
            const std::string out = a.value_or("output", "-");
            if (format == "json" && (a.has("tentative") || a.has("retired")))
              throw UsageError("fsg export: --tentative and --retired are for dot, svg, png and ply; json always holds "
                               "every node");
            // Binary bytes on a terminal are garbage and can drive it: PNG needs a file or a pipe.
            if (format == "png" && out == "-" && isatty(STDOUT_FILENO))
              throw UsageError("fsg export: --format png writes binary data; give -o FILE (or pipe it, e.g. | display)");
            Store store = open_store_for_reading(a.positional(0));
            const Scene scene = resolve_scene(store, a.value("scene"));
            const bool geometry = format == "ply" || (format == "json" && a.has("geometry"));  // pictures draw no points
            SceneGraph g = store.read_scene_graph(scene.id, geometry);
            // What the picture shows: the nodes queries answer, unless asked for more (cli/export_view.h).
            std::map<NodeId, NodeId> merged_into;
            for (const NodeMerge& m : store.merges(scene.id)) merged_into[m.old_id] = m.survivor_id;
            const HiddenNodes hidden = find_hidden_nodes(g, merged_into, a.has("retired"), a.has("tentative"));
            if (format != "json") drop_hidden_nodes(g, hidden);
            // Only PLY carries geometry this command converts; json converts (and says so)
            // itself, and the pictures draw no coordinates.
            if (world && format == "ply") scene_to_world(g);
            if (out != "-") refuse_output_over_input(out, database_files(a.positional(0)));
            if (picture) {
              // dot writes a temporary file beside OUT, renamed over it once complete.
              std::optional<OutputFile> file;
              if (out != "-") file.emplace(out);
              render_with_graphviz(mark_hidden_in_dot(export_dot(g), g, hidden), format, file ? file->write_path() : out);
              if (file) file->commit();
            } else {
              const std::string text = format == "json"
                                           ? write_graph_json({g}, geometry, world ? GeometryFrame::World : GeometryFrame::Scene)
                                       : format == "dot" ? mark_hidden_in_dot(export_dot(g), g, hidden)
                                                         : fade_hidden_in_ply(export_ply(g), hidden);
              if (out == "-") {
                std::cout << text;
                return kExitOk;
              }
              write_output_file(out, text);
            }
            if (out != "-")
              std::cerr << "exported scene '" << scene.name << "' (" << g.nodes.size() << " nodes"
                        << (format == "json" ? "" : left_out_text(hidden)) << ") to " << out << "\n";
            return kExitOk;
          }};
}

}  // namespace fsg::cli
