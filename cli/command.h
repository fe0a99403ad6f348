// One fsg subcommand: its spec (for parsing and --help) and its action.
#pragma once

#include "cli/args.h"

#include <functional>
#include <vector>

namespace fsg::cli {

struct Command {
  CommandSpec spec;
  std::function<int(const Args&)> run;
};

// Each cmd_*.cpp defines one of these.
Command init_command();
Command import_command();
Command export_command();
Command scenes_command();
Command stats_command();
Command show_command();
Command validate_command();
Command label_command();
Command synth_command();
Command ingest_command();
Command query_command();  // cmd_query.cpp
Command repl_command();   // cmd_repl.cpp
Command eval_command();
Command view_command();   // cmd_view.cpp (server in web/)
Command look_command();   // cmd_look.cpp (planning/)
Command mcp_command();    // cmd_mcp.cpp (server in mcp/)
Command push_command();   // cmd_push_pull.cpp
Command pull_command();

// Every command, in `fsg --help` order (command_list.cpp).
const std::vector<Command>& all_commands();

}  // namespace fsg::cli
