// The test server: its state from scripts/pg-test-cluster.sh, fresh databases.
#include "tests/test_support.h"

#include <libpq-fe.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>

namespace fsg::test {
namespace {

struct Server {
  std::string socket;  // "" when unavailable
  std::string why;
};

// Reads STATE/env (export NAME='value' lines) once and exports PGPASSFILE.
const Server& server() {
  static const Server s = [] {
    Server out;
    // ctest's fixture starts the cluster with this state folder (tests/store_backends.cmake).
    const char* state = std::getenv("FSG_PG_STATE");
    if (!state || !*state) state = FSG_PG_STATE_DIR;
    std::ifstream unavailable(std::string(state) + "/unavailable");
    std::string line;
    if (unavailable && std::getline(unavailable, line)) {
      out.why = line;
      return out;
    }
    std::ifstream env(std::string(state) + "/env");
    if (!env) {
      out.why = "the cluster was not started (no " + std::string(state) + "/env)";
      return out;
    }
    while (std::getline(env, line)) {
      const std::size_t eq = line.find('=');
      if (line.rfind("export ", 0) != 0 || eq == std::string::npos) continue;
      const std::string name = line.substr(7, eq - 7);
      std::string value = line.substr(eq + 1);
      if (value.size() >= 2 && value.front() == '\'') value = value.substr(1, value.size() - 2);
      ::setenv(name.c_str(), value.c_str(), 1);
      if (name == "FSG_PG_SOCKET") out.socket = value;
    }
    if (out.socket.empty()) out.why = "the cluster's env file names no socket";
    return out;
  }();
  return s;
}

std::string address(const std::string& role, const std::string& db) {
  return "postgresql://" + role + "@/" + db + "?host=" + server().socket;
}

// Runs SQL as fsg_admin; "" or the server's message.
std::string admin_exec(const std::string& db, const std::string& sql) {
  PGconn* c = PQconnectdb(address("fsg_admin", db).c_str());
  std::string err;
  if (PQstatus(c) != CONNECTION_OK) {
    err = PQerrorMessage(c);
  } else {
    PGresult* r = PQexec(c, sql.c_str());
    if (PQresultStatus(r) != PGRES_COMMAND_OK && PQresultStatus(r) != PGRES_TUPLES_OK) err = PQresultErrorMessage(r);
    PQclear(r);
  }
  PQfinish(c);
  return err;
}

std::string database_of(const std::string& addr) {
  const std::size_t slash = addr.find("@/");
  const std::size_t q = addr.find('?');
  return addr.substr(slash + 2, q - slash - 2);
}

}  // namespace

bool testing_postgres() {
  const char* b = std::getenv("FSG_TEST_BACKEND");
  return b && std::string(b) == "postgres";
}

std::string pg_unavailable_reason() { return server().why; }

std::string new_pg_database(const std::string& role) {
  if (!server().why.empty()) {
    ADD_FAILURE() << "no PostgreSQL test server: " << server().why;
    return "";
  }
  static std::atomic<int> counter{0};
  const std::string db = "fsgt_" + std::to_string(::getpid()) + "_" + std::to_string(++counter);
  const std::string err = admin_exec("postgres", "CREATE DATABASE " + db);
  if (!err.empty()) ADD_FAILURE() << "CREATE DATABASE " << db << ": " << err;
  return address(role, db);
}

std::string pg_address_as(const std::string& addr, const std::string& role) { return address(role, database_of(addr)); }

void pg_admin_sql(const std::string& addr, const std::string& sql) {
  const std::string err = admin_exec(database_of(addr), sql);
  if (!err.empty()) ADD_FAILURE() << sql.substr(0, 120) << ": " << err;
}

std::string store_address(const TempDir& dir, const std::string& name) {
  if (!testing_postgres()) return dir.path(name);
  // One database per folder and name, as one file per path.
  static std::mutex mutex;
  static std::map<std::string, std::string> databases;
  const std::lock_guard<std::mutex> lock(mutex);
  std::string& db = databases[dir.path(name)];
  if (db.empty()) db = new_pg_database();
  return db;
}

namespace {

// A suite run on the server (FSG_TEST_BACKEND=postgres) with no server skips
// every test, saying why, instead of failing on its first store.
class SkipWithoutServer : public ::testing::Environment {
 public:
  void SetUp() override {
    if (testing_postgres() && !pg_unavailable_reason().empty())
      GTEST_SKIP() << "no PostgreSQL test server (" << pg_unavailable_reason() << "); skipping";
  }
};
[[maybe_unused]] ::testing::Environment* const skip_without_server =
    ::testing::AddGlobalTestEnvironment(new SkipWithoutServer);

}  // namespace

}  // namespace fsg::test
