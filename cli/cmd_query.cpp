// `fsg query DB "QUERY" [--scene S] [--json] [--limit N] [--tentative]`: one FSGQL statement.
#include "cli/command.h"
#include "fsg/query.h"
#include "query/format.h"

#include <iostream>

namespace fsg::cli {

Command query_command() {
  CommandSpec spec{"query",
                   "DB \"QUERY\" [--scene S] [--json] [--limit N] [--tentative]",
                   "Run one query (docs/query-language.md) against DB and print the rows\n"
                   "(a table, or JSON with --json). A malformed query exits with 1 and a caret message.",
                   {{"scene", "S", "scene (name or id) when the query has no `in scene`"},
                    {"json", "", "print {\"rows\": [...], \"note\": ...}"},
                    {"limit", "N", "print at most N rows"},
                    {"tentative", "", "let tentative nodes (unlikely to exist) answer too"}},
                   2,
                   2};
  return {spec, [](const Args& a) {
            const ql::Database db = ql::Database::open(a.positional(0));
            if (!db.ok()) {
              std::cerr << "fsg query: " << db.error() << "\n";
              return kExitFailure;
            }
            ql::Connection conn = db.connect();
            ql::QueryOptions options;
            options.scene = a.value("scene");
            const long long limit = a.int_or("limit", 0);
            if (limit < 0) throw UsageError("fsg query: --limit must be >= 0");
            options.limit = static_cast<std::size_t>(limit);
            options.include_tentative = a.has("tentative");
            const ql::Result r = conn.execute(a.positional(1), options);
            if (!r.ok()) {
              if (a.has("json")) std::cout << ql::format_json(r);
              std::cerr << "fsg query: " << r.error() << "\n";
              return kExitFailure;
            }
            std::cout << (a.has("json") ? ql::format_json(r) : ql::format_table(r));
            return kExitOk;
          }};
}

}  // namespace fsg::cli
