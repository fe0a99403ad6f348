// Every endpoint of `fsg view` with good and malformed input, against the
// bundled example: answers equal what the store and the query library hold.
#include "tests/web/viewer_fixture.h"

#include "fsg/query.h"
#include "query/format.h"
#include "storage/node_counts.h"
#include "storage/store.h"
#include "web/readers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace fsg::test {
namespace {

Store open_read_only(const std::string& db) {
  OpenOptions o;
  o.mode = OpenOptions::Mode::ReadOnly;
  return Store::open(db, o);
}

std::string web_version() { return web::database_version(example_db(), open_read_only(example_db())); }

class WebEndpoints : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { viewer_ = new RunningViewer(example_db()); }
  static void TearDownTestSuite() { delete viewer_; }
  static RunningViewer* viewer_;

  Store store_ = open_read_only(example_db());
  Scene scene_ = store_.scenes().at(0);

  // A 4xx whose JSON body names the problem.
  void expect_error(const std::string& path, int status, const std::string& message_part) {
    const Reply r = viewer_->get(path);
    EXPECT_EQ(r.status, status) << path << ": " << r.body;
    const nlohmann::json j = r.json();
    ASSERT_TRUE(j.is_object()) << path;
    EXPECT_EQ(j.value("status", 0), status) << path;
    EXPECT_NE(j.value("error", "").find(message_part), std::string::npos) << path << ": " << j.dump();
  }
  nlohmann::json ok(const std::string& path) {
    const Reply r = viewer_->get(path);
    EXPECT_EQ(r.status, 200) << path << ": " << r.body.substr(0, 300);
    EXPECT_NE(r.content_type.find("application/json"), std::string::npos) << path;
    return r.json();
  }
};
RunningViewer* WebEndpoints::viewer_ = nullptr;

TEST_F(WebEndpoints, ConfigAndVersion) {
  const nlohmann::json c = ok("/api/config");
  EXPECT_EQ(c["database"], std::filesystem::path(example_db()).filename().string());
  EXPECT_TRUE(c["default_scene"].is_null());  // no --scene: the page takes the first
  EXPECT_EQ(c["read_only"], true);
  EXPECT_EQ(c["poll_ms"], 1000);
  // The page draws roles in the exports' colours (engine/role_colours.h): one table for both.
  EXPECT_EQ(c["role_colours"], (nlohmann::json{{"object", "#4e79a7"}, {"carrier", "#f28e2b"}, {"unit", "#59a14f"}}));
  const nlohmann::json v1 = ok("/api/version"), v2 = ok("/api/version");
  EXPECT_EQ(v1["version"], v2["version"]);  // nothing wrote in between
  EXPECT_EQ(v1["version"], web_version());
}

TEST_F(WebEndpoints, ConfigNamesTheSceneAskedFor) {
  web::ViewerOptions o = RunningViewer::options_for(example_db());
  o.scene = scene_.name;
  RunningViewer by_name(o);
  EXPECT_EQ(by_name.get("/api/config").json()["default_scene"], scene_.id);
  o.scene = std::to_string(scene_.id);
  RunningViewer by_id(o);
  EXPECT_EQ(by_id.get("/api/config").json()["default_scene"], scene_.id);
  o.scene = "no-such-scene";
  try {
    web::ViewerServer s(o);
    FAIL() << "an unknown --scene was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no scene 'no-such-scene' (scenes: " + scene_.name + ")"), std::string::npos)
        << e.what();
  }
}

TEST_F(WebEndpoints, ScenesListsCountsAndTheLastCommittedFrame) {
  const nlohmann::json j = ok("/api/scenes");
  ASSERT_EQ(j["scenes"].size(), 1u);
  const nlohmann::json& s = j["scenes"][0];
  const SceneStats st = store_.stats(scene_.id).scenes.at(0);
  EXPECT_EQ(s["id"], scene_.id);
  EXPECT_EQ(s["name"], scene_.name);
  EXPECT_EQ(s["nodes"], st.nodes);
  // Issue 20 item 12: the counts `fsg scenes` gives, with what each one is.
  const NodeCounts c = node_counts(store_, scene_.id);
  EXPECT_EQ(s["active"], c.active);
  EXPECT_EQ(s["tentative"], c.tentative);
  EXPECT_EQ(s["retired"], c.retired);
  EXPECT_EQ(st.nodes, c.active + c.tentative + c.retired);
  EXPECT_EQ(s["edges"], st.edges);
  EXPECT_EQ(s["up"], nlohmann::json::array({scene_.up.x(), scene_.up.y(), scene_.up.z()}));
  EXPECT_EQ(s["last_committed_frame"], store_.ingest_state(scene_.id)->last_committed_frame);
  EXPECT_EQ(s["last_committed_frame"], 23);  // the example's 24 frames
}

TEST_F(WebEndpoints, GraphHasEveryNodeBoxAndEdgePosterior) {
  const nlohmann::json g = ok("/api/scenes/" + std::to_string(scene_.id) + "/graph");
  const std::vector<Node> nodes = store_.nodes(scene_.id);
  const std::vector<Edge> edges = store_.edges(scene_.id);
  ASSERT_EQ(g["nodes"].size(), nodes.size());
  ASSERT_EQ(g["edges"].size(), edges.size());
  ASSERT_GT(edges.size(), 10u);
  // Ingest stores existence beliefs, and reconciliation leaves retired rows behind.
  EXPECT_TRUE(std::any_of(nodes.begin(), nodes.end(), [](const Node& n) { return n.existence.has_value(); }));
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const nlohmann::json& n = g["nodes"][i];
    EXPECT_EQ(n["id"], nodes[i].id);
    EXPECT_EQ(n["label"], nodes[i].label);
    EXPECT_EQ(n["role"], to_string(nodes[i].role));
    EXPECT_EQ(n["status"], to_string(nodes[i].status));
    EXPECT_EQ(n["tentative"], nodes[i].tentative);
    if (nodes[i].existence) EXPECT_EQ(n["existence"], *nodes[i].existence);
    else EXPECT_TRUE(n["existence"].is_null());
    EXPECT_EQ(n["box"]["min"][2], nodes[i].box.min.z());
    EXPECT_EQ(n["box"]["max"][0], nodes[i].box.max.x());
    EXPECT_EQ(n["observation_count"], nodes[i].observation_count);
  }
  for (std::size_t i = 0; i < edges.size(); ++i) {
    EXPECT_EQ(g["edges"][i]["child"], edges[i].child_id);
    EXPECT_EQ(g["edges"][i]["parent"], edges[i].parent_id);
    EXPECT_EQ(g["edges"][i]["posterior"], edges[i].posterior);
    EXPECT_EQ(g["edges"][i]["kind"], to_string(edges[i].kind));
    EXPECT_EQ(g["edges"][i]["relation"], edges[i].relation);
  }
  // The page's first camera: where the observations were taken from.
  const std::vector<Observation> obs = store_.scene_observations(scene_.id);
  EXPECT_EQ(g["cameras"]["count"], obs.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Observation& o : obs) mean += o.camera_position / static_cast<double>(obs.size());
  EXPECT_NEAR(g["cameras"]["mean_position"][0].get<double>(), mean.x(), 1e-9);
  EXPECT_EQ(g["last_committed_frame"], 23);
}

TEST_F(WebEndpoints, GraphRefusesBadSceneIds) {
  expect_error("/api/scenes/abc/graph", 400, "scene id must be a positive integer, got 'abc'");
  expect_error("/api/scenes/0/graph", 400, "got '0'");
  expect_error("/api/scenes/-1/graph", 400, "got '-1'");
  expect_error("/api/scenes/99999999999999999999999/graph", 400, "positive integer");
  expect_error("/api/scenes/%20/graph", 400, "positive integer");
  expect_error("/api/scenes/999/graph", 404, "no scene with id 999");
  expect_error("/api/scenes/" + std::string(500, '7') + "/graph", 400, "...'");  // long input is cut in the message
}

TEST_F(WebEndpoints, PointsAreDecimatedWithOneStride) {
  const std::string base = "/api/scenes/" + std::to_string(scene_.id) + "/points";
  const std::vector<Node> nodes = store_.nodes(scene_.id);
  std::int64_t total = 0;
  for (const Node& n : nodes) total += n.point_count;
  ASSERT_GT(total, 1000);

  const nlohmann::json all = ok(base + "?max=" + std::to_string(total));
  EXPECT_EQ(all["stride"], 1);
  EXPECT_EQ(all["kept"], total);
  // Values are the stored points rounded to millimetres.
  const nlohmann::json& first = all["nodes"][0];
  const PointCloud cloud = *store_.geometry(first["id"].get<NodeId>());
  EXPECT_EQ(first["xyz"].size(), 3 * cloud.xyz.size());
  EXPECT_NEAR(first["xyz"][4].get<double>(), cloud.xyz[1].y(), 0.0005 + 1e-9);
  EXPECT_EQ(first["rgb"].size(), 3 * cloud.rgb.size());
  EXPECT_EQ(first["rgb"][5], cloud.rgb[1][2]);

  const nlohmann::json few = ok(base + "?max=500");
  const std::int64_t stride = few["stride"];
  EXPECT_EQ(stride, (total + 499) / 500);
  std::int64_t expected = 0;
  for (const Node& n : nodes) {
    const auto c = store_.geometry(n.id);
    if (c) expected += (static_cast<std::int64_t>(c->xyz.size()) + stride - 1) / stride;
  }
  EXPECT_EQ(few["kept"], expected);
  EXPECT_LE(few["kept"].get<std::int64_t>(), 500 + static_cast<std::int64_t>(nodes.size()));
  EXPECT_EQ(few["total"], total);

  EXPECT_EQ(ok(base + "?max=0")["kept"], 0);
  EXPECT_EQ(ok(base)["max"], 150000);  // the default cap
  expect_error(base + "?max=abc", 400, "parameter 'max' must be an integer from 0 to 2000000, got 'abc'");
  expect_error(base + "?max=-5", 400, "got '-5'");
  expect_error(base + "?max=2000001", 400, "from 0 to 2000000");
  expect_error("/api/scenes/x/points", 400, "scene id");
  expect_error("/api/scenes/42/points", 404, "no scene with id 42");
}

TEST_F(WebEndpoints, NodeDetailHasCandidatesHistoryAndObservations) {
  // A handle: its candidate parents carry a distribution and a history.
  const ql::Database db = ql::Database::open(example_db());
  ql::Connection conn = db.connect();
  const ql::Result r = conn.execute("handle <- drawer");
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_FALSE(r.rows().empty());
  const NodeId id = r.rows()[0].id;
  const nlohmann::json d = ok("/api/nodes/" + std::to_string(id));
  EXPECT_EQ(d["node"]["id"], id);
  EXPECT_EQ(d["node"]["label"], "handle");
  EXPECT_EQ(d["scene_id"], scene_.id);

  const std::vector<Candidate> cands = store_.candidates(id);
  ASSERT_GE(cands.size(), 2u);  // at least a parent and the null parent
  ASSERT_EQ(d["candidates"].size(), cands.size());
  double sum = 0;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    EXPECT_EQ(d["candidates"][i]["probability"], cands[i].probability);
    EXPECT_EQ(d["candidates"][i]["observations"], cands[i].observations);
    if (cands[i].parent_id == kNoNode) {
      EXPECT_TRUE(d["candidates"][i]["parent"].is_null());
      EXPECT_TRUE(d["candidates"][i]["node"].is_null());
    } else {
      EXPECT_EQ(d["candidates"][i]["node"]["label"], store_.get_node(cands[i].parent_id).label);
    }
    sum += cands[i].probability;
  }
  // Calibrated z (docs/evaluation.md, "Calibration map"): each the chance that this
  // candidate is the true parent, so they sum to at most 1 (the rest: none of them).
  EXPECT_LE(sum, 1.0 + 1e-9);
  EXPECT_GT(sum, 0.5);
  const auto history = store_.candidate_history(id);
  ASSERT_FALSE(history.empty());
  EXPECT_EQ(d["history"].size(), history.size());
  EXPECT_EQ(d["history"][0]["frame"], history[0].frame);
  EXPECT_EQ(d["history"][0]["probability"], history[0].probability);
  EXPECT_EQ(d["observations"].size(), store_.observations(id).size());
  EXPECT_EQ(d["observations"].size(), d["node"]["observation_count"].get<std::size_t>());

  const std::vector<Edge> parents = store_.parent_edges(id);
  ASSERT_EQ(d["parents"].size(), parents.size());
  EXPECT_EQ(d["parents"][0]["node"]["id"], parents[0].parent_id);
  EXPECT_EQ(d["parents"][0]["node"]["label"], store_.get_node(parents[0].parent_id).label);
  EXPECT_EQ(d["children"].size(), store_.child_edges(id).size());
}

TEST_F(WebEndpoints, NodeRefusesBadIds) {
  expect_error("/api/nodes/handle", 400, "node id must be a positive integer, got 'handle'");
  expect_error("/api/nodes/1.5", 400, "got '1.5'");
  expect_error("/api/nodes/", 400, "got ''");
  expect_error("/api/nodes/123456", 404, "no node with id 123456");
}

TEST_F(WebEndpoints, QueryReturnsTheQueryLibrarysRows) {
  const std::string q = "handle <- drawer[top] <- cabinet";
  const ql::Database db = ql::Database::open(example_db());
  ql::Connection conn = db.connect();
  const ql::Result expected = conn.execute(q);
  ASSERT_TRUE(expected.ok()) << expected.error();
  ASSERT_FALSE(expected.rows().empty());
  nlohmann::json j = ok("/api/query?q=" + url_encode(q));
  EXPECT_EQ(j["version"], web_version());
  j.erase("version");
  EXPECT_EQ(j, nlohmann::json::parse(ql::format_json(expected)));  // exactly `fsg query --json`
  EXPECT_EQ(j["rows"].size(), expected.rows().size());
  EXPECT_EQ(j["rows"][0]["path"].size(), 3u);  // handle, drawer, cabinet: the chain

  EXPECT_EQ(ok("/api/query?q=" + url_encode(q) + "&limit=1")["rows"].size(), 1u);
  EXPECT_EQ(ok("/api/query?q=" + url_encode(q) + "&scene=" + url_encode(scene_.name))["scene"], scene_.name);
  EXPECT_EQ(ok("/api/query?q=" + url_encode("count handle"))["count"], ok("/api/query?q=handle")["count"]);
}

// The page's "include tentative" box: tentative=1 is `fsg query --tentative`,
// and an empty answer's note names the box rather than the CLI's flag.
TEST_F(WebEndpoints, QueryIncludesTentativeNodesWhenAsked) {
  const std::vector<Node> nodes = store_.nodes(scene_.id);
  const auto tentative = std::find_if(nodes.begin(), nodes.end(), [](const Node& n) { return n.tentative; });
  ASSERT_NE(tentative, nodes.end()) << "the default ingest of the example leaves tentative nodes";
  const std::string q = "=\"" + tentative->label + "\"";
  const ql::Database db = ql::Database::open(example_db());
  ql::Connection conn = db.connect();
  ql::QueryOptions all;
  all.include_tentative = true;
  const nlohmann::json with = nlohmann::json::parse(ql::format_json(conn.execute(q, all)));
  ql::QueryOptions page;  // what the server asks: notes name its box
  page.tentative_hint = "the \"include tentative\" box";
  const nlohmann::json without = nlohmann::json::parse(ql::format_json(conn.execute(q, page)));
  ASSERT_GT(with["rows"].size(), without["rows"].size());
  const auto served = [&](const std::string& flag) {
    nlohmann::json j = ok("/api/query?q=" + url_encode(q) + flag);
    j.erase("version");
    return j;
  };
  EXPECT_EQ(served("&tentative=1"), with);
  EXPECT_EQ(served("&tentative=true"), with);
  EXPECT_EQ(served("&tentative=0"), without);
  EXPECT_EQ(served("&tentative=false"), without);
  EXPECT_EQ(served(""), without);
  bool any = false;
  for (const auto& row : with["rows"]) any = any || (row["tentative"] == true && row["id"] == tentative->id);
  EXPECT_TRUE(any) << with.dump();

  const std::string empty = q + "[9 from left]";
  const std::string cli_note = conn.execute(empty).note();
  ASSERT_NE(cli_note.find("ask for them with --tentative or a filter"), std::string::npos) << cli_note;
  const nlohmann::json e = ok("/api/query?q=" + url_encode(empty));
  EXPECT_TRUE(e["rows"].empty());
  std::string expected = cli_note;
  expected.replace(expected.find("--tentative"), 11, "the \"include tentative\" box");
  EXPECT_EQ(e["note"], expected);
  expect_error("/api/query?q=handle&tentative=yes", 400,
               "parameter 'tentative' must be 1 or 0 (true or false), got 'yes'");
}

TEST_F(WebEndpoints, RefusedQueriesCarryTheCaretPosition) {
  const std::string bad = "handle <- drawer[top <- cabinet";
  const ql::Database db = ql::Database::open(example_db());
  ql::Connection conn = db.connect();
  const ql::Result expected = conn.execute(bad);
  ASSERT_FALSE(expected.ok());
  const Reply r = viewer_->get("/api/query?q=" + url_encode(bad));
  EXPECT_EQ(r.status, 400);
  const nlohmann::json j = r.json();
  EXPECT_EQ(j["error"], expected.error());  // the full caret message
  EXPECT_EQ(j["line"], 1);
  const std::string& e = expected.error();
  const int column = std::stoi(e.substr(e.find("column ") + 7));
  EXPECT_EQ(j["column"], column);
  EXPECT_GE(j["length"].get<int>(), 1);
  EXPECT_EQ(e.substr(e.find_last_of('\n') + 3 + static_cast<std::size_t>(column) - 1, 1), "^");
  EXPECT_EQ(j["message"], e.substr(e.find(": ") + 2, e.find('\n') - e.find(": ") - 2));

  // An unknown scene is no error for the query library: no rows, and a note why.
  const nlohmann::json unknown = ok("/api/query?q=handle&scene=nowhere");
  EXPECT_TRUE(unknown["rows"].empty());
  EXPECT_NE(unknown["note"].get<std::string>().find("no scene 'nowhere'"), std::string::npos) << unknown.dump();

  expect_error("/api/query", 400, "missing query: pass the FSGQL statement as parameter q");
  expect_error("/api/query?q=%20%20", 400, "missing query");
  expect_error("/api/query?q=" + std::string(4001, 'a'), 400, "query is 4001 bytes; the viewer runs at most 4000");
  expect_error("/api/query?q=handle&limit=many", 400, "parameter 'limit'");
  expect_error("/api/query?q=%22unterminated", 400, "line 1, column 1");
}

TEST_F(WebEndpoints, UnknownPathsMethodsAndHostsAreRefused) {
  expect_error("/api/nothing", 404, "no endpoint GET /api/nothing; endpoints: GET /api/config");
  expect_error("/api/scenes/1/graph/extra", 404, "no endpoint");
  for (const char* method : {"POST", "PUT", "DELETE", "PATCH"}) {
    const Reply r = viewer_->send(method, "/api/scenes");
    EXPECT_EQ(r.status, 405) << method;
    EXPECT_NE(r.json()["error"].get<std::string>().find("the viewer is read-only; use GET"), std::string::npos);
  }
  EXPECT_EQ(viewer_->send("POST", "/api/query", std::string(100 * 1024, 'x')).status, 413);  // bodies are capped
  // DNS rebinding: a loopback server answers loopback names only.
  const std::string port = std::to_string(viewer_->port());
  const Reply evil = viewer_->get("/api/scenes", "attacker.example:8765");
  EXPECT_EQ(evil.status, 403);
  EXPECT_NE(evil.body.find("Host 'attacker.example:8765' is refused"), std::string::npos) << evil.body;
  // Names that start like a loopback address but resolve anywhere (issue 20).
  for (const std::string& bad : {"127.evil.example:" + port, "127.0.0.1.rebind.example:" + port,
                                 "127.0.0.1:" + port + "0", "localhost.evil.example:" + port}) {
    const Reply r = viewer_->get("/api/scenes", bad);
    EXPECT_EQ(r.status, 403) << bad;
    EXPECT_EQ(r.body.find("\"scenes\""), std::string::npos) << bad;
  }
  EXPECT_EQ(viewer_->get("/api/version", "localhost:" + port).status, 200);
  EXPECT_EQ(viewer_->get("/api/version", "[::1]:" + port).status, 200);
  EXPECT_EQ(viewer_->get("/api/version", "127.0.0.1:" + port).status, 200);
}

// The Host rule itself, without a server: exact loopback literals with this port.
TEST(HostHeader, OnlyExactLoopbackLiteralsWithThePortPass) {
  const std::string bind = "127.0.0.1";
  for (const char* good : {"127.0.0.1:18800", "127.1.2.3:18800", "127.255.255.255:18800", "localhost:18800",
                           "LocalHost:18800", "[::1]:18800"})
    EXPECT_TRUE(web::host_header_allowed(good, bind, 18800)) << good;
  for (const char* bad :
       {"127.evil.example:18800", "127.0.0.1.rebind.example:18800", "127.0.0.1.rebind.example", "127.0.0.1:8080",
        "127.0.0.1", "localhost", "127.0.0:18800", "127.0.0.256:18800", "127.0.0.1.:18800", "127..0.1:18800",
        "127.0.0.0001:18800", "[::1]x:18800", "[::1:18800", "::1:18800", "localhost.:18800", "localhostx:18800",
        "attacker.example:18800", "", ":18800", "127.0.0.1:", "127.0.0.1:+18800", "127.0.0.1:18800:1",
        "[::ffff:127.0.0.1]:18800", "0x7f.0.0.1:18800", "2130706433:18800"})
    EXPECT_FALSE(web::host_header_allowed(bad, bind, 18800)) << bad;
  // Port 80: browsers send no port.
  EXPECT_TRUE(web::host_header_allowed("localhost", bind, 80));
  EXPECT_TRUE(web::host_header_allowed("127.0.0.1:80", bind, 80));
  // What --host names passes too (an IPv6 literal in brackets, as a browser writes it).
  EXPECT_TRUE(web::host_header_allowed("127.0.0.2:18800", "127.0.0.2", 18800));
  EXPECT_TRUE(web::host_header_allowed("[::1]:18800", "::1", 18800));
  EXPECT_TRUE(web::host_header_allowed("myhost.lan:18800", "myhost.lan", 18800));
  EXPECT_FALSE(web::host_header_allowed("myhost.lan.evil:18800", "myhost.lan", 18800));
  // The --host rule: exact literals only.
  EXPECT_TRUE(web::is_loopback_host("127.0.0.1"));
  EXPECT_TRUE(web::is_loopback_host("::1"));
  EXPECT_FALSE(web::is_loopback_host("127.evil.example"));
  EXPECT_FALSE(web::is_loopback_host("127.0.0.1.rebind.example"));
}

TEST_F(WebEndpoints, ServesThePageAndThreeJsFromTheInstalledFiles) {
  const Reply index = viewer_->get("/");
  EXPECT_EQ(index.status, 200);
  EXPECT_NE(index.content_type.find("text/html"), std::string::npos);
  EXPECT_NE(index.body.find("<title>fsg view</title>"), std::string::npos);
  EXPECT_EQ(viewer_->get("/index.html").body, index.body);
  const Reply three = viewer_->get("/vendor/three/build/three.module.js");
  EXPECT_EQ(three.status, 200);
  EXPECT_NE(three.content_type.find("text/javascript"), std::string::npos);
  EXPECT_EQ(three.body, read_text(std::string(FSG_THREE_DIR) + "/build/three.module.js"));
  const Reply controls = viewer_->get("/vendor/three/examples/jsm/controls/OrbitControls.js");
  EXPECT_EQ(controls.status, 200);
  EXPECT_NE(controls.body.find("from \"../../../build/three.module.js\""), std::string::npos);
  EXPECT_EQ(viewer_->get("/js/main.js").status, 200);
  EXPECT_EQ(viewer_->get("/style.css").content_type.substr(0, 8), "text/css");
  // The page names no outside address: it works offline.
  for (const char* f : {"/", "/js/main.js", "/js/scene_view.js", "/js/api.js"})
    EXPECT_EQ(viewer_->get(f).body.find("http"), std::string::npos) << f;

  EXPECT_EQ(viewer_->get("/nope.js").status, 404);
  EXPECT_EQ(viewer_->get("/../../etc/passwd").status == 200, false);
  EXPECT_EQ(viewer_->get("/js/../../../CMakeLists.txt").status == 200, false);
}

TEST(WebQuery, ARefusalWithoutAPositionHasNullLineAndColumn) {
  TempDir tmp;
  const std::string db = tmp.path("two.fsg");
  const std::string graph = source_path("examples/kitchen-graph.json");
  fsg_out("import '" + db + "' '" + graph + "' --scene first");
  fsg_out("import '" + db + "' '" + graph + "' --scene second");
  RunningViewer viewer(db);
  const Reply r = viewer.get("/api/query?q=handle");  // two scenes, none named
  EXPECT_EQ(r.status, 400);
  const nlohmann::json j = r.json();
  EXPECT_NE(j["error"].get<std::string>().find("the database holds 2 scenes (first, second)"), std::string::npos)
      << r.body;
  EXPECT_EQ(j["message"], j["error"]);
  EXPECT_TRUE(j["line"].is_null());
  EXPECT_TRUE(j["column"].is_null());
  EXPECT_EQ(viewer.get("/api/query?q=handle&scene=second").status, 200);
  // Issue 20 item 15: '#N' (what the page sends) is the id N.
  const Reply by_id = viewer.get("/api/query?q=handle&scene=%232");
  EXPECT_EQ(by_id.status, 200) << by_id.body;
  EXPECT_EQ(by_id.json()["scene"], "second");
}

TEST(WebScenes, AnAmbiguousSceneIsRefusedNamingBoth) {
  TempDir tmp;
  const std::string db = tmp.path("two.fsg");
  const std::string graph = source_path("examples/kitchen-graph.json");
  fsg_out("import '" + db + "' '" + graph + "' --scene 2");
  fsg_out("import '" + db + "' '" + graph + "' --scene chain");
  web::ViewerOptions o = RunningViewer::options_for(db);
  o.scene = "#2";
  RunningViewer by_id(o);
  EXPECT_EQ(by_id.get("/api/config").json()["default_scene"], 2);
  o.scene = "2";
  try {
    web::ViewerServer s(o);
    FAIL() << "an ambiguous --scene was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("scene '2' is ambiguous: it is the name of scene #1 and the id of scene "
                                         "'chain'; write '#1' or '#2'"),
              std::string::npos)
        << e.what();
  }
}

TEST(WebServerStart, RefusesWhatItCannotServe) {
  TempDir tmp;
  auto refused = [](const web::ViewerOptions& o, const std::string& part) {
    try {
      web::ViewerServer s(o);
      ADD_FAILURE() << "accepted; expected: " << part;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  refused(RunningViewer::options_for(tmp.path("missing.fsg")), "missing.fsg");
  write_text(tmp.path("text.fsg"), "this is not a database, just text that is long enough to look like a file\n");
  refused(RunningViewer::options_for(tmp.path("text.fsg")), "text.fsg");
  web::ViewerOptions o = RunningViewer::options_for(example_db());
  o.assets_dir = tmp.path("no-page");
  refused(o, "the viewer's page is not installed: no index.html in '" + tmp.path("no-page") + "'");

  // A taken port is refused with a message naming it.
  RunningViewer first(example_db());
  o = RunningViewer::options_for(example_db());
  o.port = first.port();
  web::ViewerServer second(o);
  try {
    second.bind();
    ADD_FAILURE() << "bound a port already in use";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot listen on 127.0.0.1:" + std::to_string(first.port())),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace fsg::test
