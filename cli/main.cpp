// The `fsg` executable: dispatches to subcommands. Exit codes: docs/cli.md.
#include "cli/command.h"
#include "storage/interchange/graph_json.h"
#include "storage/store.h"

#include <iostream>

namespace {

using namespace fsg::cli;

const std::vector<Command>& commands() {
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
  };
  return all;
}

void print_usage(std::ostream& out) {
  out << "usage: fsg COMMAND [ARGS]   (fsg COMMAND --help for details)\n\ncommands:\n";
  for (const Command& c : commands()) {
    const std::string first_line = c.spec.summary.substr(0, c.spec.summary.find('\n'));
    out << "  " << c.spec.name << std::string(c.spec.name.size() < 10 ? 10 - c.spec.name.size() : 1, ' ')
        << first_line << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    print_usage(std::cerr);
    return kExitUsage;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_usage(std::cout);
    return kExitOk;
  }
  if (args[0] == "--version") {
    std::cout << "fsg 0.1.0 (schema " << fsg::Store::code_schema_version() << ", graph format "
              << fsg::kGraphFormatVersion << ")\n";
    return kExitOk;
  }
  for (const Command& c : commands()) {
    if (c.spec.name != args[0]) continue;
    try {
      const auto parsed = Args::parse(c.spec, {args.begin() + 1, args.end()});
      if (!parsed) return kExitOk;  // --help
      return c.run(*parsed);
    } catch (const UsageError& e) {
      std::cerr << e.what() << "\n";
      return kExitUsage;
    } catch (const std::exception& e) {
      std::cerr << "fsg " << c.spec.name << ": " << e.what() << "\n";
      return kExitFailure;
    }
  }
  std::cerr << "fsg: unknown command '" << args[0] << "'\n";
  print_usage(std::cerr);
  return kExitUsage;
}
