// `fsg query DB "QUERY" [--scene S | --all-scenes] [--format F] [--limit N] [--tentative] [--min-p P]
// [--frame scene|world] [--width N]`:
// one FSGQL statement.
#include "cli/command.h"
#include "io/printable.h"
#include "cli/common.h"
#include "fsg/query.h"
#include "query/format.h"

#include <iostream>

namespace fsg::cli {

Command query_command() {
  CommandSpec spec{"query",
                   "DB \"QUERY\" [--scene S] [--format F | --json] [--limit N] [--tentative] [--min-p P] [--frame scene|world] [--width N] [--all-scenes]",
                   "Run one query (docs/query-language.md) against DB and print the rows: an\n"
                   "aligned table, or box, markdown, csv, tsv or json with --format. A malformed\n"
                   "query, or a scene that is not in DB, exits with 1 and a message on stderr.\n"
                   "On a terminal, table and box output fit its width (columns left out or\n"
                   "cut with ...); piped output, and --width 0, keep full lines.",
                   {{"scene", "S", "scene (name or id) when the query has no `in scene`"},
                    {"format", "F", "table (default), box, markdown, csv, tsv or json"},
                    {"json", "", "same as --format json: {\"rows\": [...], \"note\": ...}"},
                    {"limit", "N", "print at most N rows (0: none, only the count)"},
                    {"tentative", "", "let tentative nodes (unlikely to exist) answer too"},
                    {"min-p", "P", "edge cut: follow edges that are confirmed or have posterior >= P (default 0.5)"},
                    {"frame", "F", "scene (default: gravity-aligned) or world (the sequence's frame) for rows' geometry"},
                    {"all-scenes", "", "run the query in every scene of DB (as `in all scenes`); rows name their scene"},
                    {"width", "N", "fit table and box output to N columns (0: full width; default: the terminal's)"}},
                   2,
                   2};
  return {spec, [](const Args& a) {
            const ql::OutputMode mode = output_mode(a, ql::OutputMode::Table);
            const bool world = world_frame_option(a);
            const std::size_t width = table_width_option(a);
            std::optional<std::size_t> limit;
            if (a.value("limit")) {
              const long long n = a.int_or("limit", 0);
              if (n < 0) throw UsageError("fsg query: --limit must be >= 0");
              limit = static_cast<std::size_t>(n);
            }
            require_database_file(a.positional(0));
            const ql::Database db = ql::Database::open(a.positional(0));
            if (!db.ok()) throw CommandError(db.error());
            ql::Connection conn = db.connect();
            ql::QueryOptions options;
            if (const auto scene = a.value("scene")) {
              if (!conn.use_scene(*scene)) {
                // An ambiguous reference throws its own message (naming both scenes).
                (void)open_store_for_reading(a.positional(0)).find_scene_by_name_or_id(*scene);
                throw CommandError(missing_scene_message(*scene, conn.scenes()));
              }
              options.scene = *scene;
            }
            if (a.has("all-scenes")) {
              if (a.value("scene")) throw UsageError("fsg query: --scene and --all-scenes contradict each other");
              options.all_scenes = true;
            }
            options.limit = limit;
            options.include_tentative = a.has("tentative");
            options.min_p = a.double_or("min-p", options.min_p);
            if (!(options.min_p >= 0.0 && options.min_p <= 1.0))
              throw UsageError("fsg query: --min-p must be in [0, 1], got '" + *a.value("min-p") + "'");
            if (world) options.frame = ql::GeometryFrame::World;
            const ql::Result r = conn.execute(a.positional(1), options);
            if (!r.ok()) {
              if (mode == ql::OutputMode::Json) std::cout << ql::format_json(r);
              throw CommandError(r.error() + scene_choice_hint(r.error(), "--scene NAME"));
            }
            try {  // an unknown scene named by the statement (`in scene "x"`) fails too
              require_known_scene(r, conn);
            } catch (const CommandError&) {
              if (mode == ql::OutputMode::Json) std::cout << ql::format_json(r);
              throw;
            }
            std::cout << ql::format_result(r, mode, true, width);
            if (ql::machine_readable(mode) && mode != ql::OutputMode::Json && !r.note().empty())
              std::cerr << "note: " << io::printable(r.note()) << "\n";
            return kExitOk;
          }};
}

}  // namespace fsg::cli
