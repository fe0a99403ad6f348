// `fsg mcp DB`: a Model Context Protocol server on stdin/stdout (mcp/, docs/mcp.md).
#include "cli/command.h"
#include "cli/common.h"
#include "mcp/fd_input.h"
#include "mcp/server.h"

#include <unistd.h>

#include <csignal>
#include <iostream>
#include <istream>

namespace fsg::cli {

Command mcp_command() {
  CommandSpec spec{"mcp", "DB",
                   "Serve DB to language-model agents as an MCP server (Model Context Protocol).\n"
                   "JSON-RPC 2.0 on stdin and stdout, one message per line; no network. Its tools\n"
                   "list scenes, describe a scene's labels and links, run and explain FSGQL queries\n"
                   "and show nodes. Read-only; it ends when stdin ends. Client setup: docs/mcp.md.",
                   {},
                   1,
                   1};
  return {spec, [](const Args& a) {
            require_database_file(a.positional(0));
            mcp::ServerOptions o;
            o.db_path = a.positional(0);
            // A client that hangs up makes a write fail (reported, exit 1) instead of killing fsg.
            std::signal(SIGPIPE, SIG_IGN);
            if (isatty(STDIN_FILENO))
              std::cerr << "fsg mcp: serving " << o.db_path
                        << " read-only: one JSON-RPC message per line on stdin; Ctrl-D ends (docs/mcp.md)\n";
            mcp::FdInputBuffer stdin_buffer(STDIN_FILENO);
            std::istream in(&stdin_buffer);
            return mcp::serve(in, std::cout, o);  // a failed write: main's check_stdout says why
          }};
}

}  // namespace fsg::cli
