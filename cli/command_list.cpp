#include "cli/command.h"

namespace fsg::cli {

const std::vector<Command>& all_commands() {
  // One command per line keeps merges of new commands trivial.
  static const std::vector<Command> all = {
      init_command(),
      import_command(),
      export_command(),
      scenes_command(),
      stats_command(),
      show_command(),
      validate_command(),
      label_command(),
      synth_command(),
      ingest_command(),
      query_command(),
      repl_command(),
      eval_command(),
      view_command(),
      look_command(),
      mcp_command(),
      push_command(),
      pull_command(),
  };
  return all;
}

}  // namespace fsg::cli
