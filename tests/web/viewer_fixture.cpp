#include "tests/web/viewer_fixture.h"

#include <httplib.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>

namespace fsg::test {

const std::string& example_db() {
  static const std::string path = [] {
    namespace fs = std::filesystem;
    // One database per fsg binary (named by its build time): a rebuilt fsg
    // ingests anew, and a database other tests are reading is never replaced.
    const auto stamp = static_cast<unsigned long long>(fs::last_write_time(FSG_BINARY).time_since_epoch().count());
    const fs::path dir = FSG_WEB_TEST_DIR;
    const std::string db = (dir / ("web-kitchen-" + std::to_string(stamp) + ".fsg")).string();
    std::error_code ec;
    fs::create_directories(dir, ec);
    // ctest runs these tests as parallel processes: one makes the database
    // while the others wait on the lock (without it, one process's clean-up
    // removed another's half-made database, and its suite was skipped).
    const int lock = ::open((dir / "example.lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
    if (lock < 0 || ::flock(lock, LOCK_EX) != 0) ADD_FAILURE() << "cannot lock " << (dir / "example.lock");
    if (!fs::exists(db, ec)) {
      for (const auto& old : fs::directory_iterator(dir, ec))  // databases of earlier builds
        if (old.path().filename().string().rfind("web-kitchen-", 0) == 0) fs::remove(old.path(), ec);
      // Ingest beside it and rename: a reader never sees half a database.
      const std::string part = db + ".part";
      const CommandResult r = run_fsg("ingest '" + part + "' '" + source_path("examples/kitchen-sequence") + "' --quiet");
      if (r.exit_code != 0) ADD_FAILURE() << "ingest of the bundled example failed: " << r.err;
      fs::rename(part, db, ec);
      fs::remove(part + "-wal", ec);
      fs::remove(part + "-shm", ec);
    }
    if (lock >= 0) ::close(lock);  // releases the lock
    return db;
  }();
  return path;
}

nlohmann::json Reply::json() const {
  try {
    return nlohmann::json::parse(body);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not JSON (" << e.what() << "): " << body.substr(0, 200);
    return nullptr;
  }
}

web::ViewerOptions RunningViewer::options_for(const std::string& db) {
  web::ViewerOptions o;
  o.db_path = db;
  o.port = 0;
  o.assets_dir = FSG_WEB_ASSETS_DIR;
  return o;
}

RunningViewer::RunningViewer(web::ViewerOptions options)
    : server_(std::make_unique<web::ViewerServer>(std::move(options))) {
  port_ = server_->bind();
  thread_ = std::thread([this] { server_->run(); });
  server_->wait_until_running();
}

RunningViewer::~RunningViewer() {
  server_->stop();
  thread_.join();
}

Reply RunningViewer::get(const std::string& path, const std::string& host_header) const {
  httplib::Client client("127.0.0.1", port_);
  client.set_read_timeout(30, 0);
  httplib::Headers headers;
  if (!host_header.empty()) headers.emplace("Host", host_header);
  auto res = client.Get(path.c_str(), headers);
  if (!res) {
    ADD_FAILURE() << "GET " << path << ": no reply (" << httplib::to_string(res.error()) << ")";
    return {};
  }
  return {res->status, res->body, res->get_header_value("Content-Type")};
}

Reply RunningViewer::send(const std::string& method, const std::string& path, const std::string& body) const {
  httplib::Client client("127.0.0.1", port_);
  httplib::Result res = method == "POST"     ? client.Post(path.c_str(), body, "application/json")
                        : method == "PUT"    ? client.Put(path.c_str(), body, "application/json")
                        : method == "DELETE" ? client.Delete(path.c_str())
                                             : client.Patch(path.c_str(), body, "application/json");
  if (!res) {
    ADD_FAILURE() << method << " " << path << ": no reply";
    return {};
  }
  return {res->status, res->body, res->get_header_value("Content-Type")};
}

std::string url_encode(const std::string& text) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : text) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

}  // namespace fsg::test
