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
  int threads{8};                      // request threads; browsers keep up to 6 connections open
};

// 127.x.y.z, ::1 or localhost: addresses only this machine reaches.
bool is_loopback_host(const std::string& host);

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
