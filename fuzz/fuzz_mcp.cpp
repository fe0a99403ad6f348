// libFuzzer target: `fsg mcp`'s message handling on arbitrary bytes, each line
// of the input one message to a Session over a small database. Every response
// must be one line of JSON: a JSON-RPC 2.0 response with exactly one of
// "result" and "error", and every tool result must have its content array;
// anything else (a crash, a sanitizer report, an exception) is a bug.
#include "mcp/server.h"
#include "storage/store.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <tuple>

namespace {

std::string g_dir;
void remove_dir() { std::filesystem::remove_all(g_dir); }

// A cabinet with a drawer and its handle, a lamp with a remote switch, in a
// temporary folder removed at exit.
std::string make_database() {
  char dir[] = "/tmp/fuzz-mcp-XXXXXX";
  if (!mkdtemp(dir)) std::abort();
  g_dir = dir;
  std::atexit(remove_dir);
  const std::string path = g_dir + "/f.fsg";
  fsg::OpenOptions o;
  o.mode = fsg::OpenOptions::Mode::Create;
  fsg::Store store = fsg::Store::open(path, o);
  fsg::SceneGraph g;
  g.scene.name = "fuzz";
  const char* labels[] = {"cabinet", "drawer", "handle", "lamp", "light switch"};
  const fsg::Role roles[] = {fsg::Role::Object, fsg::Role::Carrier, fsg::Role::Unit, fsg::Role::Object, fsg::Role::Unit};
  for (int i = 0; i < 5; ++i) {
    fsg::Node n;
    n.id = i + 1;
    n.label = labels[i];
    n.role = roles[i];
    n.external_id = "n" + std::to_string(i + 1);
    n.box = fsg::Box3::from_min_max(Eigen::Vector3d(i, 0, 0), Eigen::Vector3d(i + 0.5, 0.5, 0.5));
    n.centroid = n.box.center();
    g.nodes.push_back(n);
  }
  for (auto [c, p, kind] : {std::tuple{2, 1, fsg::EdgeKind::Part}, {3, 2, fsg::EdgeKind::Part}, {5, 4, fsg::EdgeKind::Remote}}) {
    fsg::Edge e;
    e.child_id = c, e.parent_id = p, e.kind = kind, e.relation = "pull";
    g.edges.push_back(e);
  }
  store.write_scene_graph(g);
  return path;
}

fsg::mcp::Session& session() {
  static const std::string db = make_database();
  static fsg::mcp::Session s([] {
    fsg::mcp::ServerOptions o;
    o.db_path = db;
    return o;
  }());
  return s;
}

void check(const std::string& response) {
  if (response.find('\n') != std::string::npos) std::abort();
  const nlohmann::json j = nlohmann::json::parse(response);  // throws (and so fails) on a malformed response
  if (!j.is_object() || j.value("jsonrpc", "") != "2.0" || !j.contains("id")) std::abort();
  if (j.contains("result") == j.contains("error")) std::abort();
  if (j.contains("error") && (!j["error"]["code"].is_number_integer() || !j["error"]["message"].is_string()))
    std::abort();
  if (j.contains("result") && j["result"].contains("isError") && !j["result"]["content"].is_array()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    if (const auto r = session().handle(text.substr(start, end - start))) check(*r);
    start = end + 1;
  }
  return 0;
}
