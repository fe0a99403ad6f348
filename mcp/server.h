// `fsg mcp DB`: a Model Context Protocol server over stdio (docs/mcp.md), so
// language-model agents can use fsg as a tool: list scenes, learn a scene's
// labels and links, run and explain FSGQL queries, show nodes. JSON-RPC 2.0,
// one message per line, on stdin and stdout; no network. The database is
// opened read-only.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace fsg::mcp {

struct ServerOptions {
  std::string db_path;
  std::size_t max_line_bytes{1 << 20};  // a longer message is refused (and skipped unread)
  std::size_t default_rows{20};         // rows a query returns when the call names no "limit"
  std::size_t max_rows{1000};           // the largest "limit" a call may ask for
};

// The protocol revisions this server speaks, newest first; initialize agrees
// on the client's when it is one of them, else offers the newest.
const char* const* supported_protocol_versions();

// One client's session: messages in, responses out. No I/O of its own, so
// tests and the fuzzer drive it directly.
class Session {
 public:
  // Opens the database read-only; throws std::runtime_error (StoreError)
  // naming what is wrong (missing, not an fsg database, ...).
  explicit Session(const ServerOptions& options);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Handles one line (one JSON-RPC message). Returns the response line
  // (without "\n"), or nothing for a notification, a client's response or a
  // blank line. Never throws.
  std::optional<std::string> handle(std::string_view line);
  // The response to a line longer than max_line_bytes (`length` bytes).
  std::string too_long(std::size_t length) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// Serves `in` until it ends, writing each response and a "\n" to `out`
// (flushed). Returns 0 at the end of the input; 1 as soon as `out` fails (the
// client went away, a full disk): the caller says why (the CLI's check_stdout).
int serve(std::istream& in, std::ostream& out, const ServerOptions& options);

}  // namespace fsg::mcp
