// The `fsg` executable: dispatches to subcommands. Exit codes: docs/cli.md.
#include "cli/command.h"
#include "io/printable.h"
#include "cli/stdout_check.h"
#include "query/errors.h"
#include "storage/interchange/graph_json.h"
#include "storage/store.h"

#include <csignal>
#include <malloc.h>
#include <iostream>

namespace {

using namespace fsg::cli;

const std::vector<Command>& commands() { return all_commands(); }

std::vector<CommandSpec> specs() {
  std::vector<CommandSpec> out;
  for (const Command& c : commands()) out.push_back(c.spec);
  return out;
}

const Command* find_command(const std::string& name) {
  for (const Command& c : commands())
    if (c.spec.name == name) return &c;
  return nullptr;
}

// "fsg: unknown command 'qurey' (did you mean 'query'?)" and the command list.
int unknown_command(const std::string& name) {
  std::vector<std::string> names;
  for (const Command& c : commands()) names.push_back(c.spec.name);
  const std::string near = fsg::ql::closest_word(name, names);
  std::cerr << "fsg: unknown command '" << fsg::io::printable(name) << "'" << (near.empty() ? "" : " (did you mean '" + near + "'?)")
            << "\n";
  if (near.empty()) std::cerr << "\n" << usage_text(specs());
  return kExitUsage;
}

int run(const Command& c, const std::vector<std::string>& args) {
  try {
    const auto parsed = Args::parse(c.spec, args);
    if (!parsed) return kExitOk;  // --help
    return c.run(*parsed);
  } catch (const UsageError& e) {
    std::cerr << fsg::io::printable(e.what()) << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "fsg " << c.spec.name << ": " << fsg::io::printable(e.what()) << "\n";
    return kExitFailure;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Past a file-size limit (ulimit -f) a write fails with EFBIG, reported like
  // any write error, instead of SIGXFSZ killing fsg midway without a word.
  std::signal(SIGXFSZ, SIG_IGN);
#ifdef __GLIBC__
  // Reading a frame allocates and frees buffers of 0.3-1.2 MB (decoded
  // colour, depth, masks), on several threads: by default glibc gives them
  // back to the kernel and the next frame faults them in again, zeroed, which
  // was about 40% of reading's CPU time (docs/ingest.md). Keep freed memory
  // in the process for reuse instead.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
  install_stdout_buffer();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << usage_text(specs());
    return kExitUsage;
  }
  int code = kExitOk;
  std::string name = "fsg";
  if (args[0] == "--help" || args[0] == "-h" || (args[0] == "help" && args.size() == 1)) {
    std::cout << usage_text(specs());
  } else if (args[0] == "help") {  // fsg help COMMAND
    const Command* c = find_command(args[1]);
    if (!c) return unknown_command(args[1]);
    if (args.size() > 2) {
      std::cerr << "usage: fsg help [COMMAND]\n";
      return kExitUsage;
    }
    std::cout << help_text(c->spec);
  } else if (args[0] == "--version") {
    std::cout << "fsg 0.1.0 (schema " << fsg::Store::code_schema_version() << ", graph format "
              << fsg::kGraphFormatVersion << ")\n";
  } else {
    const Command* c = find_command(args[0]);
    if (!c) return unknown_command(args[0]);
    name = "fsg " + c->spec.name;
    code = run(*c, {args.begin() + 1, args.end()});
  }
  // Output that never reached its file (a full disk, a closed pipe) is a failure.
  return check_stdout(name, code);
}
