// Routing and HTTP plumbing of `fsg view`; the endpoints themselves are in api_*.cpp.
#include "web/server.h"
#include "io/printable.h"

#include "web/api.h"
#include "web/json_model.h"
#include "web/query_slots.h"
#include "web/static_files.h"

#include <httplib.h>

#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>

namespace fsg::web {
namespace {

// 127.a.b.c with four decimal octets of at most three digits, each <= 255.
bool is_loopback_ipv4(const std::string& host) {
  if (host.rfind("127.", 0) != 0) return false;
  int octets = 0;
  std::size_t i = 0;
  while (i <= host.size()) {
    const std::size_t end = std::min(host.find('.', i), host.size());
    const std::string part = host.substr(i, end - i);
    if (part.empty() || part.size() > 3 || part.find_first_not_of("0123456789") != std::string::npos ||
        std::stoi(part) > 255)
      return false;
    ++octets;
    i = end + 1;
  }
  return octets == 4;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

Params params_of(const httplib::Request& req) {
  Params p;
  for (const auto& [k, v] : req.params) p[k] = v;
  return p;
}

void send_json(httplib::Response& res, int status, const nlohmann::json& body) {
  res.status = status;
  // Replace invalid UTF-8 (labels are free text) rather than failing the reply.
  res.set_content(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n", "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& message,
                const nlohmann::json& details = nlohmann::json::object()) {
  nlohmann::json body = details;
  body["error"] = message;
  body["status"] = status;
  send_json(res, status, body);
}

int store_error_status(const StoreError& e) {
  switch (e.kind()) {
    case StoreError::Kind::NotFound: return 404;
    case StoreError::Kind::Busy: return 503;
    default: return 500;
  }
}

const char* kEndpoints =
    "GET /api/config, /api/version, /api/scenes, /api/scenes/{id}/graph, /api/scenes/{id}/points?max=N, "
    "/api/nodes/{id}, /api/query?q=FSGQL[&scene=S][&limit=N], /api/look?q=FSGQL[&scene=S][&decided=P]";

}  // namespace

bool is_loopback_host(const std::string& host) {
  const std::string h = lower(host);
  return h == "localhost" || h == "::1" || h == "[::1]" || is_loopback_ipv4(h);
}

bool host_header_allowed(const std::string& header, const std::string& bind_host, int port) {
  // Split NAME[:PORT]; a bracketed IPv6 literal keeps its brackets.
  std::string name, port_text;
  bool has_port = false;
  if (!header.empty() && header[0] == '[') {
    const std::size_t close = header.find(']');
    if (close == std::string::npos) return false;
    name = header.substr(0, close + 1);
    const std::string rest = header.substr(close + 1);
    if (!rest.empty()) {
      if (rest[0] != ':') return false;
      has_port = true;
      port_text = rest.substr(1);
    }
  } else {
    const std::size_t colon = header.find(':');
    name = header.substr(0, colon);
    if (colon != std::string::npos) {
      has_port = true;
      port_text = header.substr(colon + 1);
    }
  }
  // The port must be this server's: a browser leaves it out only for port 80.
  if (has_port) {
    if (port_text.empty() || port_text.size() > 5 || port_text.find_first_not_of("0123456789") != std::string::npos ||
        std::stoi(port_text) != port)
      return false;
  } else if (port != 80) {
    return false;
  }
  name = lower(name);
  if (name == "localhost" || name == "[::1]" || is_loopback_ipv4(name)) return true;
  // What --host names, as a browser writes it (IPv6 literals in brackets).
  const std::string bound = lower(bind_host);
  const std::string bracketed = bound.find(':') != std::string::npos && bound[0] != '[' ? "[" + bound + "]" : bound;
  return !bound.empty() && name == bracketed;
}

std::string default_assets_dir() {
  if (const char* env = std::getenv("FSG_WEB_DIR"); env && *env) return env;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "share/fsg/web";
  return (exe.parent_path().parent_path() / "share" / "fsg" / "web").string();
}

struct ViewerServer::Impl {
  ViewerOptions options;
  ReaderPool readers;
  StaticFiles files;
  QuerySlots queries;
  nlohmann::json default_scene = nullptr;
  httplib::Server http;
  int port{0};

  explicit Impl(ViewerOptions o)
      : options(std::move(o)),
        readers(options.db_path),
        files(options.assets_dir.empty() ? default_assets_dir() : options.assets_dir),
        queries(options.query_slots, options.query_memory_mb) {
    if (options.scene) default_scene = find_scene_or_404(readers.acquire()->store, *options.scene).id;
    routes();
  }

  // Runs one endpoint: a reader for its duration, errors as JSON with a status.
  template <class F>
  httplib::Server::Handler api(F endpoint) {
    return [this, endpoint](const httplib::Request& req, httplib::Response& res) {
      res.set_header("Cache-Control", "no-store");
      try {
        auto lease = readers.acquire();
        send_json(res, 200, endpoint(*lease, req));
      } catch (const ApiError& e) {
        send_error(res, e.status(), e.what(), e.details());
      } catch (const StoreError& e) {
        send_error(res, store_error_status(e), e.what());
      } catch (const std::exception& e) {
        send_error(res, 500, e.what());
        std::cerr << "fsg view: " << req.method << " " << io::printable(req.path) << ": " << io::printable(e.what()) << "\n";
      }
    };
  }

  // One of the server's query slots for the request's duration, or a 503
  // after query_wait_ms.
  QuerySlots::Slot query_slot() {
    QuerySlots::Slot slot = queries.acquire(std::chrono::milliseconds(options.query_wait_ms));
    if (!slot)
      throw ApiError(503, "the viewer is busy: " + std::to_string(options.query_slots) +
                              " queries are running; try again");
    return slot;
  }
  ql::QueryLimits query_limits() const {
    ql::QueryLimits limits;
    limits.memory_mb = queries.memory_mb_per_query();
    return limits;
  }

  void routes() {
    http.new_task_queue = [n = options.threads] { return new httplib::ThreadPool(static_cast<std::size_t>(n)); };
    // Idle keep-alive connections hold a thread; browsers open several.
    http.set_keep_alive_timeout(1);
    // A client that stops mid-request (half-sent headers) holds its thread
    // only this long, so a few of them cannot stall everyone else for seconds.
    http.set_read_timeout(std::chrono::milliseconds(options.read_timeout_ms));
    http.set_payload_max_length(64 * 1024);
    http.set_default_headers({{"X-Content-Type-Options", "nosniff"}});
    // SO_REUSEADDR only: httplib's default SO_REUSEPORT would let a second
    // `fsg view` share the port and answer half the requests from another database.
    http.set_socket_options([](int sock) {
      int yes = 1;
      setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });

    // A loopback server answers only requests addressed to a loopback name, so a
    // web page elsewhere cannot reach it through DNS rebinding.
    http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      // No compression: Debian's httplib answers "br" with brotli at quality 11,
      // 12 s for a scene's 2 MB of points (and 4 s for three.js), and over
      // loopback compression gains nothing. The request object is httplib's own
      // non-const one, handed to this hook as const.
      const_cast<httplib::Request&>(req).headers.erase("Accept-Encoding");
      if (!is_loopback_host(options.host)) return httplib::Server::HandlerResponse::Unhandled;
      const std::string host = req.get_header_value("Host");
      if (host_header_allowed(host, options.host, port)) return httplib::Server::HandlerResponse::Unhandled;
      send_error(res, 403, "this viewer serves loopback only; Host '" + host + "' is refused (use http://127.0.0.1:" +
                               std::to_string(port) + "/ or http://localhost:" + std::to_string(port) + "/)");
      return httplib::Server::HandlerResponse::Handled;
    });

    http.Get("/api/config", api([this](Reader& r, const httplib::Request&) {
      // A file by its name; a server by its address, which Store::path() gives without its password.
      const std::string database = Store::is_server_address(options.db_path)
                                       ? r.store.path()
                                       : std::filesystem::path(options.db_path).filename().string();
      return nlohmann::json{{"database", database},
                            {"default_scene", default_scene},
                            {"poll_ms", options.poll_ms},
                            {"max_points", options.max_points},
                            {"read_only", true},
                            {"role_colours", role_colours_json()},
                            {"version", r.version}};
    }));
    http.Get("/api/version", api([](Reader& r, const httplib::Request&) { return nlohmann::json{{"version", r.version}}; }));
    http.Get("/api/scenes", api([](Reader& r, const httplib::Request&) { return api_scenes(r); }));
    http.Get(R"(/api/scenes/([^/]*)/graph)",
             api([](Reader& r, const httplib::Request& q) { return api_graph(r, q.matches[1].str()); }));
    http.Get(R"(/api/scenes/([^/]*)/points)", api([this](Reader& r, const httplib::Request& q) {
      return api_points(r, q.matches[1].str(), params_of(q), options.max_points);
    }));
    http.Get(R"(/api/nodes/([^/]*))",
             api([](Reader& r, const httplib::Request& q) { return api_node(r, q.matches[1].str()); }));
    http.Get("/api/query", api([this](Reader& r, const httplib::Request& q) {
      const QuerySlots::Slot slot = query_slot();
      return api_query(r, params_of(q), query_limits());
    }));
    // look runs the query (twice when the answer is empty) and plans a view:
    // one query slot and one query's memory share, like /api/query.
    http.Get("/api/look", api([this](Reader& r, const httplib::Request& q) {
      const QuerySlots::Slot slot = query_slot();
      return api_look(r, params_of(q), query_limits());
    }));
    http.Get(R"(/api/.*)", [](const httplib::Request& req, httplib::Response& res) {
      send_error(res, 404, "no endpoint GET " + req.path + "; endpoints: " + kEndpoints);
    });
    http.Get(R"(/.*)", [this](const httplib::Request& req, httplib::Response& res) {
      if (const StaticFile* f = files.find(req.path)) {
        res.set_content(f->content, f->mime.c_str());
        return;
      }
      res.status = 404;
      res.set_content("no file " + req.path + " in the viewer\n", "text/plain");
    });
    const auto read_only = [](const httplib::Request& req, httplib::Response& res) {
      send_error(res, 405, req.method + " " + req.path + ": the viewer is read-only; use GET");
    };
    http.Post(R"(/.*)", read_only);
    http.Put(R"(/.*)", read_only);
    http.Patch(R"(/.*)", read_only);
    http.Delete(R"(/.*)", read_only);
  }
};

ViewerServer::ViewerServer(ViewerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
ViewerServer::~ViewerServer() { stop(); }

int ViewerServer::bind() {
  const ViewerOptions& o = impl_->options;
  if (o.port == 0) {
    impl_->port = impl_->http.bind_to_any_port(o.host);
    if (impl_->port < 0) throw std::runtime_error("cannot listen on " + o.host + " (no free port)");
  } else {
    if (!impl_->http.bind_to_port(o.host, o.port))
      throw std::runtime_error("cannot listen on " + o.host + ":" + std::to_string(o.port) +
                               " (in use, or not an address of this machine); pick another with --port/--host");
    impl_->port = o.port;
  }
  return impl_->port;
}

void ViewerServer::run() { impl_->http.listen_after_bind(); }
void ViewerServer::stop() {
  if (impl_ && impl_->http.is_running()) impl_->http.stop();
}

void ViewerServer::wait_until_running() const {
  while (!impl_->http.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

std::string ViewerServer::url() const {
  const std::string& h = impl_->options.host;
  const std::string host = h.find(':') != std::string::npos && h[0] != '[' ? "[" + h + "]" : h;
  return "http://" + host + ":" + std::to_string(impl_->port) + "/";
}

const ViewerOptions& ViewerServer::options() const { return impl_->options; }

}  // namespace fsg::web
