// Helpers for the viewer's server tests: the bundled example ingested once per
// build, a ViewerServer on a free loopback port in a thread, and GET requests.
#pragma once

#include "tests/test_support.h"
#include "web/server.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <thread>

namespace fsg::test {

// examples/kitchen-sequence ingested into a database in the build tree (made on
// first use, again for a rebuilt fsg). Tests only read it.
const std::string& example_db();

struct Reply {
  int status{0};
  std::string body;
  std::string content_type;
  nlohmann::json json() const;  // parses body (a test failure if it is not JSON)
};

class RunningViewer {
 public:
  explicit RunningViewer(web::ViewerOptions options);
  explicit RunningViewer(const std::string& db) : RunningViewer(options_for(db)) {}
  ~RunningViewer();

  static web::ViewerOptions options_for(const std::string& db);
  Reply get(const std::string& path, const std::string& host_header = "") const;
  Reply send(const std::string& method, const std::string& path, const std::string& body = "{}") const;
  int port() const { return port_; }

 private:
  std::unique_ptr<web::ViewerServer> server_;
  std::thread thread_;
  int port_{0};
};

// "a%20b" etc. for a query-string value.
std::string url_encode(const std::string& text);

}  // namespace fsg::test
