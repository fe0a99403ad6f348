// `fsg view` as a whole: it never writes the database, it answers consistently
// while an ingest commits, the command starts and stops cleanly, and the
// installed layout serves the page.
#include "tests/web/viewer_fixture.h"

#include "fsg/query.h"
#include "storage/store.h"
#include "web/readers.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <set>
#include <unordered_set>

namespace fsg::test {
namespace {

namespace fs = std::filesystem;

// Every endpoint, with good and bad input.
std::vector<std::string> session_paths(SceneId scene, NodeId node) {
  const std::string s = std::to_string(scene), n = std::to_string(node);
  return {"/",
          "/js/main.js",
          "/api/config",
          "/api/version",
          "/api/scenes",
          "/api/scenes/" + s + "/graph",
          "/api/scenes/" + s + "/points",
          "/api/scenes/" + s + "/points?max=100",
          "/api/nodes/" + n,
          "/api/query?q=" + url_encode("handle <- drawer[top] <- cabinet"),
          "/api/query?q=" + url_encode("count knob"),
          "/api/query?q=" + url_encode("handle <- drawer[top <- cabinet"),
          "/api/query",
          "/api/look?q=" + url_encode("knob"),
          "/api/look?q=" + url_encode("cabinet") + "&decided=0.5",
          "/api/look?q=" + url_encode("count knob"),
          "/api/look?q=knob&decided=2",
          "/api/scenes/abc/graph",
          "/api/scenes/999/points?max=x",
          "/api/nodes/0",
          "/api/nothing"};
}

TEST(WebSessions, TheDatabaseFileIsUnchangedAfterASessionOfRequests) {
  TempDir tmp;
  const std::string db = tmp.path("kitchen.fsg");
  fs::copy_file(example_db(), db);
  ASSERT_FALSE(fs::exists(db + "-wal"));
  const std::string before = read_text(db);
  const auto mtime = fs::last_write_time(db);
  {
    const Store store = [&] {
      OpenOptions o;
      o.mode = OpenOptions::Mode::ReadOnly;
      return Store::open(db, o);
    }();
    const SceneId scene = store.scenes().at(0).id;
    const NodeId node = store.nodes(scene).at(0).id;
    RunningViewer viewer(db);
    int answered = 0;
    const std::vector<std::string> paths = session_paths(scene, node);
    for (int round = 0; round < 3; ++round)
      for (const std::string& p : paths) {
        const Reply r = viewer.get(p);
        EXPECT_TRUE(r.status == 200 || (r.status >= 400 && r.status < 500)) << p << " -> " << r.status;
        ++answered;
      }
    for (const char* method : {"POST", "PUT", "DELETE"}) EXPECT_EQ(viewer.send(method, "/api/scenes").status, 405);
    EXPECT_EQ(answered, 3 * static_cast<int>(paths.size()));
  }
  EXPECT_TRUE(read_text(db) == before) << "the database file changed";
  EXPECT_EQ(fs::last_write_time(db), mtime);
  // Nothing was left to be written back later either.
  EXPECT_TRUE(!fs::exists(db + "-wal") || fs::file_size(db + "-wal") == 0);
}

// The read-only rule itself (issue 20, item 27): the handles the server reads
// through cannot write, so a viewer opened read-write fails here by name
// rather than only in tests that compare bytes afterwards.
TEST(WebSessions, TheViewersReadersCannotWrite) {
  TempDir tmp;
  const std::string db = tmp.path("kitchen.fsg");
  fs::copy_file(example_db(), db);
  const std::string before = read_text(db);
  {
    web::ReaderPool pool(db);
    const auto lease = pool.acquire();
    Scene intruder;
    intruder.name = "written-by-the-viewer";
    try {
      lease->store.add_scene(intruder);
      ADD_FAILURE() << "the viewer's store handle wrote a scene";
    } catch (const StoreError& e) {
      EXPECT_EQ(e.kind(), StoreError::Kind::ReadOnly) << e.what();
    }
  }
  EXPECT_TRUE(read_text(db) == before);
  OpenOptions ro;
  ro.mode = OpenOptions::Mode::ReadOnly;
  EXPECT_FALSE(Store::open(db, ro).find_scene("written-by-the-viewer"));
}

TEST(WebSessions, AnOlderSchemaIsRefusedNotMigrated) {
  TempDir tmp;
  const std::string db = tmp.path("old.fsg");
  test::write_old_database(db, 1, {"INSERT INTO scenes(name, up_x, up_y, up_z) VALUES ('old', 0, 0, 1)"});
  const std::string before = read_text(db);
  try {
    web::ViewerServer server(RunningViewer::options_for(db));
    ADD_FAILURE() << "a schema-1 database was opened";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'" + db + "' has schema version 1"), std::string::npos) << m;
    EXPECT_NE(m.find("the viewer never writes the database, so migrate it first with a writing command"),
              std::string::npos)
        << m;
  }
  EXPECT_TRUE(read_text(db) == before);
  // A viewer that migrated would start serving: 30 s bounds it.
  const CommandResult cli = run_fsg("view '" + db + "' --port 0", "", 30);
  EXPECT_EQ(cli.exit_code, 1);
  EXPECT_NE(cli.err.find("migrate it first"), std::string::npos) << cli.err;
}

TEST(WebSessions, ADamagedDatabaseGivesErrorsNotACrash) {
  TempDir tmp;
  const std::string db = tmp.path("damaged.fsg");
  fs::copy_file(example_db(), db);
  RunningViewer viewer(db);
  ASSERT_EQ(viewer.get("/api/scenes/1/graph").status, 200);
  // Cut the file to its first page while the viewer has it open.
  fs::resize_file(db, 4096);
  for (const std::string p : {"/api/scenes", "/api/scenes/1/graph", "/api/scenes/1/points", "/api/nodes/3",
                              "/api/query?q=handle"}) {
    const Reply r = viewer.get(p);
    EXPECT_GE(r.status, 400) << p;
    const nlohmann::json j = r.json();
    EXPECT_FALSE(j.value("error", "").empty()) << p << ": " << r.body;
  }
  EXPECT_EQ(viewer.get("/api/version").status, 200);  // still serving
  EXPECT_EQ(viewer.get("/").status, 200);
}

// The version the page polls to refresh (/api/version), on the backend under
// test (FSG_TEST_BACKEND=postgres, the pg. twin: a database on the test
// server, where it was constant and the page never refreshed): any number of
// reads through every endpoint leave it, a commit by another connection and
// one by another process change it, and a rolled-back transaction does not;
// after a change the answers are the new commit's.
TEST(WebVersion, ChangesWithEveryCommitOfAnotherWriterAndNeverWithReads) {
  FSG_REQUIRE_BACKEND();
  TempDir tmp;
  const std::string db = store_address(tmp, "live.fsg");
  Store writer = Store::open(db, OpenOptions{OpenOptions::Mode::Create});
  const SceneId scene = writer.add_scene(Scene{0, "k", {0, 0, 1}, std::nullopt, "", ""});
  const auto add = [&](const std::string& label, double x) {
    Node n = box_node(0, label, Role::Object, {x, 0, 0}, {x + 0.5, 0.5, 0.5});
    n.scene_id = scene;
    return writer.add_node(n);
  };
  const NodeId cabinet = add("cabinet", 0);
  RunningViewer viewer(db);
  const auto version = [&] {
    const Reply r = viewer.get("/api/version");
    EXPECT_EQ(r.status, 200) << r.body;
    return r.json().value("version", std::string("(none)"));
  };
  const auto count = [&](const std::string& q) {
    return viewer.get("/api/query?q=" + url_encode(q) + "&scene=k").json().value("count", -1);
  };
  const std::string v0 = version();
  if (testing_postgres()) {
    EXPECT_EQ(v0.rfind("pg:", 0), 0u) << v0;
  }
  for (int round = 0; round < 2; ++round)
    for (const std::string& p : session_paths(scene, cabinet)) (void)viewer.get(p);
  EXPECT_EQ(version(), v0) << "reads changed the version";
  EXPECT_EQ(viewer.get("/api/config").json().value("version", ""), v0);
  EXPECT_EQ(count("count knob"), 0);

  add("knob", 1);  // another connection commits
  const std::string v1 = version();
  EXPECT_NE(v1, v0);
  EXPECT_EQ(version(), v1);
  EXPECT_EQ(count("count knob"), 1) << "the query snapshot did not follow the commit";
  {
    Store::Transaction tx(writer);
    add("knob", 2);
    // rolled back
  }
  EXPECT_EQ(version(), v1) << "a rolled-back transaction changed the version";
  EXPECT_EQ(count("count knob"), 1);

  // Another process: `fsg import` of a second scene.
  const CommandResult imported = run_fsg("import " + quoted(db) + " " + quoted(source_path("examples/kitchen-graph.json")));
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  const std::string v2 = version();
  EXPECT_NE(v2, v1);
  EXPECT_EQ(viewer.get("/api/scenes").json()["scenes"].size(), 2u);
  EXPECT_EQ(viewer.get("/api/scenes/" + std::to_string(scene) + "/graph").json().value("version", ""), v2);
}

TEST(WebSessions, AnswersStayConsistentWhileAnIngestCommits) {
  TempDir tmp;
  const std::string db = tmp.path("live.fsg");
  ASSERT_EQ(run_fsg("init '" + db + "'").exit_code, 0);
  RunningViewer viewer(db);

  std::atomic<bool> ingest_done{false};
  CommandResult ingest;
  std::thread writer([&] {
    ingest = run_fsg("ingest '" + db + "' '" + source_path("examples/kitchen-sequence") + "' --batch 1 --quiet");
    ingest_done = true;
  });

  struct Seen {
    int requests{0}, failures{0};
    std::set<std::int64_t> frames;
    std::set<std::string> versions;
    std::string first_failure;
  };
  std::vector<Seen> seen(3);
  std::vector<std::thread> readers;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  for (int t = 0; t < 3; ++t) {
    readers.emplace_back([&, t] {
      Seen& s = seen[static_cast<std::size_t>(t)];
      auto fail = [&](const std::string& what) {
        if (s.failures++ == 0) s.first_failure = what;
      };
      // Bounded: until the ingest is over (plus one last round), at most 3000 requests.
      bool last_round = false;
      while (s.requests < 3000 && std::chrono::steady_clock::now() < deadline) {
        if (ingest_done) {
          if (last_round) break;
          last_round = true;
        }
        const Reply scenes = viewer.get("/api/scenes");
        ++s.requests;
        if (scenes.status != 200) {
          fail("/api/scenes: " + std::to_string(scenes.status) + " " + scenes.body);
          continue;
        }
        const nlohmann::json list = scenes.json()["scenes"];
        if (list.empty()) continue;  // the ingest has not created its scene yet
        const std::string id = std::to_string(list[0]["id"].get<SceneId>());
        const Reply graph = viewer.get("/api/scenes/" + id + "/graph");
        const Reply points = viewer.get("/api/scenes/" + id + "/points?max=2000");
        const Reply query = viewer.get("/api/query?q=" + url_encode("handle <- drawer") + "&scene=" + id);
        s.requests += 3;
        for (const Reply* r : {&graph, &points, &query})
          if (r->status != 200) fail(std::to_string(r->status) + " " + r->body.substr(0, 200));
        if (graph.status != 200) continue;
        const nlohmann::json g = graph.json();
        std::unordered_set<NodeId> ids;
        for (const auto& n : g["nodes"]) ids.insert(n["id"].get<NodeId>());
        for (const auto& e : g["edges"])
          if (!ids.count(e["child"].get<NodeId>()) || !ids.count(e["parent"].get<NodeId>()))
            fail("edge " + e.dump() + " names a node that is not in the node list");
        if (!g["last_committed_frame"].is_null()) s.frames.insert(g["last_committed_frame"].get<std::int64_t>());
        s.versions.insert(g["version"].get<std::string>());
      }
    });
  }
  writer.join();
  for (std::thread& r : readers) r.join();
  ASSERT_EQ(ingest.exit_code, 0) << ingest.err;

  std::set<std::int64_t> frames;
  int requests = 0;
  for (const Seen& s : seen) {
    EXPECT_EQ(s.failures, 0) << s.first_failure;
    frames.insert(s.frames.begin(), s.frames.end());
    requests += s.requests;
  }
  // The readers saw the map grow: several committed frames, then the last one.
  EXPECT_GE(frames.size(), 3u) << "requests: " << requests;
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(*frames.rbegin(), 23);

  // After the ingest the viewer answers what the CLI answers.
  const std::string q = "handle <- drawer[top] <- cabinet";
  const nlohmann::json cli = nlohmann::json::parse(fsg_out("query '" + db + "' '" + q + "' --json"));
  const nlohmann::json web = viewer.get("/api/query?q=" + url_encode(q)).json();
  ASSERT_FALSE(cli["rows"].empty());
  EXPECT_EQ(web["rows"], cli["rows"]);
  const nlohmann::json stats = nlohmann::json::parse(fsg_out("stats '" + db + "' --json"));
  const nlohmann::json scenes = viewer.get("/api/scenes").json()["scenes"];
  EXPECT_EQ(scenes[0]["nodes"], stats["scenes"][0]["nodes"]["total"]);
  EXPECT_EQ(scenes[0]["edges"], stats["scenes"][0]["edges"]["total"]);
}

// `fsg view` as a process: prints its URL, serves, exits 0 on SIGTERM.
struct ViewProcess {
  pid_t pid{-1};
  int out{-1};
  std::string url;

  ViewProcess(const std::string& fsg, const std::vector<std::string>& args, const std::string& web_dir = "") {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid = fork();
    if (pid == 0) {
      dup2(fds[1], 1);
      close(fds[0]);
      if (!web_dir.empty()) setenv("FSG_WEB_DIR", web_dir.c_str(), 1);
      std::vector<char*> argv{const_cast<char*>(fsg.c_str()), const_cast<char*>("view")};
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(fsg.c_str(), argv.data());
      _exit(127);
    }
    close(fds[1]);
    out = fds[0];
    // The first line names the URL; give it 20 s.
    std::string text;
    char buf[256];
    pollfd p{out, POLLIN, 0};
    while (text.find('\n') == std::string::npos && ::poll(&p, 1, 20000) > 0) {
      const ssize_t n = read(out, buf, sizeof buf);
      if (n <= 0) break;
      text.append(buf, static_cast<std::size_t>(n));
    }
    const auto at = text.find("http://");
    if (at != std::string::npos) url = text.substr(at, text.find_first_of(" \n", at) - at);
  }
  int port() const { return std::stoi(url.substr(url.rfind(':') + 1)); }
  // SIGTERM, then at most 20 s for it to exit (else SIGKILL and a failure).
  int stop() {
    if (pid <= 0) return -1;
    kill(pid, SIGTERM);
    const int status = wait_for_child(pid, 20, "fsg view after SIGTERM");
    pid = -1;
    close(out);
    return status >= 0 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  // A test that failed before stop() leaves no server behind.
  ~ViewProcess() {
    if (pid <= 0) return;
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    close(out);
  }
  ViewProcess(const ViewProcess&) = delete;
  ViewProcess& operator=(const ViewProcess&) = delete;
};

TEST(WebSessions, ViewCommandPrintsItsUrlAndStopsOnSigterm) {
  ViewProcess view(FSG_BINARY, {example_db(), "--port", "0", "--scene", "kitchen-s3"});
  ASSERT_EQ(view.url.rfind("http://127.0.0.1:", 0), 0u) << "printed: " << view.url;
  httplib::Client client("127.0.0.1", view.port());
  const auto config = client.Get("/api/config");
  ASSERT_TRUE(config);
  EXPECT_EQ(config->status, 200);
  EXPECT_FALSE(nlohmann::json::parse(config->body)["default_scene"].is_null());
  const auto page = client.Get("/");
  ASSERT_TRUE(page);
  EXPECT_NE(page->body.find("<title>fsg view</title>"), std::string::npos);  // found beside the binary
  EXPECT_EQ(view.stop(), 0);
}

TEST(WebSessions, ViewCommandRefusesBadArguments) {
  // Each would serve forever if it did not refuse: 30 s bounds them.
  const CommandResult missing = run_fsg("view /nonexistent/k.fsg --port 0", "", 30);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("fsg view: "), std::string::npos);
  EXPECT_NE(missing.err.find("/nonexistent/k.fsg"), std::string::npos) << missing.err;
  const CommandResult port = run_fsg("view '" + example_db() + "' --port 70000", "", 30);
  EXPECT_EQ(port.exit_code, 2);
  EXPECT_NE(port.err.find("--port must be from 0 to 65535"), std::string::npos) << port.err;
  const CommandResult poll = run_fsg("view '" + example_db() + "' --poll-ms 5", "", 30);
  EXPECT_EQ(poll.exit_code, 2);
  const CommandResult scene = run_fsg("view '" + example_db() + "' --port 0 --scene attic", "", 30);
  EXPECT_EQ(scene.exit_code, 1);
  EXPECT_NE(scene.err.find("no scene 'attic'"), std::string::npos) << scene.err;
  const CommandResult host = run_fsg("view '" + example_db() + "' --port 0 --host 203.0.113.9", "", 30);
  EXPECT_EQ(host.exit_code, 1);
  EXPECT_NE(host.err.find("cannot listen on 203.0.113.9 "), std::string::npos) << host.err;
  EXPECT_NE(host.err.find("warning: --host 203.0.113.9 is not loopback"), std::string::npos) << host.err;
}

TEST(WebSessions, TheInstalledLayoutServesThePage) {
  TempDir tmp;
  const std::string prefix = tmp.path("prefix");
  const std::string cmd = std::string("timeout -k 5 120 '") + FSG_CMAKE_COMMAND + "' --install '" + FSG_BUILD_DIR +
                          "' --component viewer --prefix '" + prefix + "' >'" + tmp.path("install.log") + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_text(tmp.path("install.log"));
  const std::string web = prefix + "/share/fsg/web";
  for (const char* f : {"index.html", "js/main.js", "vendor/three/build/three.module.js",
                        "vendor/three/examples/jsm/controls/OrbitControls.js"})
    EXPECT_TRUE(fs::exists(web + "/" + f)) << f;
  ViewProcess view(prefix + "/bin/fsg", {example_db(), "--port", "0"});
  ASSERT_FALSE(view.url.empty());
  httplib::Client client("127.0.0.1", view.port());
  const auto page = client.Get("/js/scene_view.js");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->body, read_text(web + "/js/scene_view.js"));
  EXPECT_EQ(view.stop(), 0);
}

}  // namespace
}  // namespace fsg::test
