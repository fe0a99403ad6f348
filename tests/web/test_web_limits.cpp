// Issue 20 items 8 and 9: the viewer's resources have ceilings for the whole
// server. Queries share one memory budget (at most query_slots run at once,
// each with its share), and clients that stop mid-request cannot stall the
// others for longer than the read timeout.
#include "tests/web/viewer_fixture.h"

#include "storage/store.h"
#include "web/query_slots.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace fsg::test {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

TEST(QuerySlots, AtMostSlotsRunAndEachGetsItsShareOfTheMemory) {
  web::QuerySlots slots(2, 512);
  EXPECT_EQ(slots.memory_mb_per_query(), 256u);
  EXPECT_EQ(web::QuerySlots(3, 2).memory_mb_per_query(), 1u);  // never below 1 MiB
  EXPECT_EQ(web::QuerySlots(0, 64).memory_mb_per_query(), 64u);  // at least one slot
  auto a = slots.acquire(std::chrono::milliseconds(0));
  auto b = slots.acquire(std::chrono::milliseconds(0));
  ASSERT_TRUE(a && b);
  EXPECT_EQ(slots.running(), 2);
  const auto t0 = Clock::now();
  EXPECT_FALSE(slots.acquire(std::chrono::milliseconds(50)));  // full: waits, then gives up
  EXPECT_GE(seconds_since(t0), 0.045);
  // A slot freed while a query waits goes to it.
  std::thread release([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    web::QuerySlots::Slot gone = std::move(a);
  });
  auto c = slots.acquire(std::chrono::seconds(10));
  release.join();
  EXPECT_TRUE(c);
  EXPECT_EQ(slots.running(), 2);
}

// Node k+1 is the only child of node k: `count * <<- *` holds a closure of
// 2,000 x 2,000 / 2 pairs, far above 1 MiB.
std::string chain_db(const TempDir& dir) {
  const std::string db = dir.path("chain.fsg");
  Store s = Store::open(db, OpenOptions{OpenOptions::Mode::Create});
  Store::Transaction tx(s);
  Scene chain;
  chain.name = "chain";
  const SceneId c = s.add_scene(chain);
  NodeId prev = kNoNode;
  for (int k = 0; k < 2000; ++k) {
    Node n = box_node(0, "box", Role::Object, Eigen::Vector3d(k, 0, 0), Eigen::Vector3d(k + 0.5, 0.5, 0.5));
    n.scene_id = c;
    const NodeId id = s.add_node(n);
    if (prev != kNoNode) {
      Edge e;
      e.child_id = id;
      e.parent_id = prev;
      s.add_edge(e);
    }
    prev = id;
  }
  tx.commit();
  return db;
}

TEST(WebLimits, QueriesShareOneMemoryBudget) {
  TempDir tmp;
  const std::string db = chain_db(tmp);
  web::ViewerOptions o = RunningViewer::options_for(db);
  o.query_slots = 2;
  o.query_memory_mb = 2;  // 1 MiB each
  RunningViewer viewer(o);
  const Reply r = viewer.get("/api/query?q=" + url_encode("count * <<- *"));
  EXPECT_EQ(r.status, 400);
  EXPECT_EQ(r.json()["error"], "query stopped at its memory limit of 1 MiB of intermediate results (narrow a term)");
  // The same query with the default budget (256 MiB each of two) runs.
  RunningViewer roomy(RunningViewer::options_for(db));
  const Reply ok = roomy.get("/api/query?q=" + url_encode("count * <<- *"));
  EXPECT_EQ(ok.status, 200) << ok.body;
}

TEST(WebLimits, AQueryThatFindsNoFreeSlotIsABusyReply) {
  TempDir tmp;
  web::ViewerOptions o = RunningViewer::options_for(chain_db(tmp));
  o.query_slots = 1;
  o.query_wait_ms = 0;  // no waiting: a second concurrent query is refused at once
  RunningViewer viewer(o);
  // Eight heavy queries at once: never more than one runs, the rest are 503s.
  std::atomic<int> ok{0}, busy{0}, other{0};
  std::vector<std::thread> clients;
  for (int i = 0; i < 8; ++i)
    clients.emplace_back([&] {
      const Reply r = viewer.get("/api/query?q=" + url_encode("count * <<- *"));
      (r.status == 200 ? ok : r.status == 503 ? busy : other)++;
      if (r.status == 503) {
        EXPECT_EQ(r.json()["error"], "the viewer is busy: 1 queries are running; try again");
      }
    });
  for (std::thread& t : clients) t.join();
  EXPECT_GE(ok.load(), 1);
  EXPECT_EQ(ok + busy, 8);
  EXPECT_EQ(other.load(), 0);
}

// /api/look runs its query under the same ceilings as /api/query: one query's
// share of the memory budget ...
TEST(WebLimits, LookSharesTheQueriesMemoryBudget) {
  TempDir tmp;
  web::ViewerOptions o = RunningViewer::options_for(chain_db(tmp));
  o.query_slots = 2;
  o.query_memory_mb = 2;  // 1 MiB each
  RunningViewer viewer(o);
  const Reply r = viewer.get("/api/look?q=" + url_encode("* <<- *"));
  EXPECT_EQ(r.status, 400) << r.body;
  EXPECT_EQ(r.json()["error"], "query stopped at its memory limit of 1 MiB of intermediate results (narrow a term)");
}

// ... and one of its slots: while a heavy query holds the only slot, a look
// waits query_wait_ms for it and is then a busy reply (and the other way round
// when the look happened to take the slot first).
TEST(WebLimits, ALookThatFindsNoFreeSlotIsABusyReply) {
  TempDir tmp;
  web::ViewerOptions o = RunningViewer::options_for(chain_db(tmp));
  o.query_slots = 1;
  o.query_wait_ms = 0;
  RunningViewer viewer(o);
  const std::string busy = "the viewer is busy: 1 queries are running; try again";
  bool overlapped = false;
  for (int attempt = 0; attempt < 5 && !overlapped; ++attempt) {
    std::atomic<bool> heavy_done{false};
    Reply heavy;
    std::thread t([&] {
      heavy = viewer.get("/api/query?q=" + url_encode("count * <<- *"));
      heavy_done = true;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const Reply look = viewer.get("/api/look?q=" + url_encode("#5"));
    // Both ran at once when the look's reply came before the heavy one's.
    overlapped = !heavy_done;
    t.join();
    if (!overlapped) continue;  // the heavy query was already over: try again
    const bool look_refused = look.status == 503;
    EXPECT_NE(look_refused, heavy.status == 503) << "exactly one of the two gets the slot: " << look.body << " / "
                                                 << heavy.body;
    const Reply& refused = look_refused ? look : heavy;
    EXPECT_EQ(refused.json()["error"], busy);
    EXPECT_EQ((look_refused ? heavy : look).status, 200);
  }
  EXPECT_TRUE(overlapped) << "`count * <<- *` on 2,000 chained nodes never outlasted a look by 100 ms";
}

// A connection that sends half a request line and then nothing.
int half_sent_request(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return -1;
  }
  const char partial[] = "GET /api/version HTTP/1.1\r\nHost: 127.0.0.1";
  (void)!::write(fd, partial, sizeof partial - 1);
  return fd;
}

TEST(WebLimits, HalfSentRequestsDoNotStallOtherClients) {
  web::ViewerOptions o = RunningViewer::options_for(example_db());
  o.threads = 4;
  o.read_timeout_ms = 250;
  RunningViewer viewer(o);
  // Twice as many stalled connections as threads: with a 0.25 s read timeout
  // a normal request waits about 1.4 s here (0.9 s + 2 x 0.25 s); without the
  // timeout each stalled one held a thread httplib's default 5 s and a normal
  // request waited over 10 s. The 5 s bound leaves a loaded CI machine room
  // (with a 1 s timeout and a 3 s bound CI once measured 3.9 s).
  std::vector<int> stalled;
  for (int i = 0; i < 8; ++i) stalled.push_back(half_sent_request(viewer.port()));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // all accepted and waiting
  const auto t0 = Clock::now();
  httplib::Client client("127.0.0.1", viewer.port());
  client.set_connection_timeout(5, 0);
  client.set_read_timeout(15, 0);
  const auto res = client.Get("/api/version");
  const double waited = seconds_since(t0);
  for (int fd : stalled)
    if (fd >= 0) ::close(fd);
  ASSERT_TRUE(res) << "no reply within 15 s";
  EXPECT_EQ(res->status, 200);
  EXPECT_LT(waited, 5.0) << "a normal request waited " << waited << " s behind 8 half-sent ones";
}

}  // namespace
}  // namespace fsg::test
