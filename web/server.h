// The `fsg view` server: a local HTTP server that serves the 3D viewer page and
// read-only JSON endpoints over the store and the query library (web/README.md).
//
// The database is only ever opened read-only, so a viewer can watch a map being
// written by `fsg ingest` or an IngestSession in another process.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

namespace fsg::web {

struct ViewerOptions {
  std::string db_path;
  std::string host{"127.0.0.1"};      // loopback unless asked otherwise
  int port{8765};                      // 0: any free port (tests)
  std::optional<std::string> scene;    // scene (name or id) the page opens first
  std::string assets_dir;              // the page's files; "" = default_assets_dir()
  int poll_ms{1000};                   // how often the page asks whether the database changed
  std::size_t max_points{150000};      // default cap on points sent per scene
  // Request threads; browsers keep up to 6 connections open, and a client
  // that stops sending holds one for at most read_timeout_ms.
  int threads{16};
  int read_timeout_ms{1000};           // a request whose next bytes take longer is dropped
  int query_slots{2};                  // FSGQL queries running at once (web/query_slots.h)
  std::size_t query_memory_mb{512};    // memory of all running queries together, split between the slots
  int query_wait_ms{15000};            // how long a query waits for a slot before a 503
};

// 127.x.y.z (four decimal octets), ::1 or localhost: addresses only this
// machine reaches. Exact literals only: "127.evil.example" is not one.
bool is_loopback_host(const std::string& host);

// The DNS-rebinding guard of a loopback viewer: does a request's Host header
// ("127.0.0.1:8765", "[::1]:8765", "localhost:8765") name this server? Only an
// exact loopback literal or `bind_host` (what --host named), with `port` (which
// a browser leaves out only for port 80). "127.evil.example:8765",
// "127.0.0.1.rebind.example:8765" and "localhost:9999" are refused.
bool host_header_allowed(const std::string& header, const std::string& bind_host, int port);

// Where the build installs the page: <dir of the fsg executable>/../share/fsg/web
// (the same layout in the build tree and under an install prefix), or $FSG_WEB_DIR.
std::string default_assets_dir();

class ViewerServer {
 public:
  // Opens the database read-only, resolves the scene and checks that the page's
  // files are there. Throws std::runtime_error naming what is wrong.
  explicit ViewerServer(ViewerOptions options);
  ~ViewerServer();
  ViewerServer(const ViewerServer&) = delete;
  ViewerServer& operator=(const ViewerServer&) = delete;

  // Binds host:port and returns the port (the chosen one when port is 0).
  // Throws std::runtime_error when the address cannot be bound.
  int bind();
  // Serves until stop() is called (from any thread). bind() first.
  void run();
  void stop();
  // Blocks until run() is accepting connections (for tests that run it in a thread).
  void wait_until_running() const;

  std::string url() const;  // http://host:port/
  const ViewerOptions& options() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace fsg::web
