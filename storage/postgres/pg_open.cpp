// Opening a store on a PostgreSQL server: connection, session settings,
// version checks and migrations; transactions; how server failures read.
#include "storage/internal/schema.h"
#include "storage/postgres/pg_backend.h"
#include "storage/postgres/pg_connection.h"
#include "storage/postgres/pg_schema.h"
#include "storage/postgres/pg_spatial_index.h"

namespace fsg {
namespace {

using K = StoreError::Kind;

class PgTransaction final : public BackendTransaction {
 public:
  // read: a REPEATABLE READ snapshot for reads that must agree (nothing
  // commits; destruction ends it).
  PgTransaction(const PgBackend& store, bool read) : store_(store) {
    store_.guarded([&] { store_.db().exec(read ? "BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY" : "BEGIN"); });
  }
  ~PgTransaction() override {
    if (open_) {
      try {
        store_.db().exec("ROLLBACK");
      } catch (const std::exception&) {
        // A lost connection has rolled it back already.
      }
    }
  }
  void commit() override {
    store_.guarded([&] {
      open_ = false;  // whatever COMMIT answers, the transaction is over
      // After a failed statement the server answers COMMIT with ROLLBACK, and no error.
      if (store_.db().exec("COMMIT").command_status() == "ROLLBACK")
        throw StoreError(StoreError::Kind::Io, "database '" + store_.path() +
                                                   "': the transaction was rolled back, not committed: a statement "
                                                   "in it had failed");
    });
  }

 private:
  const PgBackend& store_;
  bool open_{true};
};

}  // namespace

PgBackend::PgBackend(std::unique_ptr<pg::Connection> db, std::string display)
    : db_(std::move(db)), display_(std::move(display)) {}
PgBackend::~PgBackend() = default;

void PgBackend::rethrow(const std::exception_ptr& ep) const {
  try {
    std::rethrow_exception(ep);
  } catch (const pg::Error& e) {
    std::string msg = e.what();
    K kind = K::Io;
    if (e.is_busy()) {
      kind = K::Busy;
      msg += " (another writer holds what this needs; try again)";
    } else if (e.sqlstate() == "25006") {
      kind = K::ReadOnly;
      msg += " (opened read-only)";
    } else if (e.sqlstate() == "42501") {
      kind = K::ReadOnly;
      msg += " (role '" + db_->user() + "' may not write here: it is a reader, or not a writer of this database; "
             "docs/storage.md, \"Roles\")";
    } else if (e.is_constraint() || e.sqlstate().rfind("22", 0) == 0) {
      kind = K::Invalid;
    }
    throw StoreError(kind, msg);
  } catch (const std::exception& e) {
    // A value the server holds that fsg cannot read (a bad blob, JSON, role code).
    throw StoreError(K::Corrupt, "database '" + display_ + "': " + e.what());
  }
}

std::unique_ptr<StoreBackend> PgBackend::open(const std::string& address, const OpenOptions& options) {
  const std::string display = pg::redact_address(address);
  std::unique_ptr<pg::Connection> conn;
  try {
    conn = std::make_unique<pg::Connection>(address, display);
  } catch (const pg::Error& e) {
    const std::string what = e.what();
    if (what.find("does not exist") != std::string::npos && what.find("database") != std::string::npos)
      throw StoreError(K::NotFound, what + " (an administrator creates it: `createdb`, docs/storage.md)");
    throw StoreError(K::Io, what);
  }
  std::unique_ptr<PgBackend> s(new PgBackend(std::move(conn), display));
  s->read_only_ = options.mode == OpenOptions::Mode::ReadOnly;
  s->guarded([&] {
    pg::Connection& db = *s->db_;
    db.exec("SET lock_timeout = " + std::to_string(std::max(0, options.busy_timeout_ms)));
    if (s->read_only_) db.exec("SET default_transaction_read_only = on");
    // What the database holds; refused before anything is written to it.
    const auto read_version = [&] {
      const bool has_meta = !db.exec("SELECT to_regclass('fsg_meta')").is_null(0, 0);
      if (!has_meta) {
        const std::int64_t tables =
            // Tables of extensions (PostGIS's spatial_ref_sys) are not another application's.
            db.exec("SELECT count(*) FROM pg_class c JOIN pg_namespace s ON s.oid = c.relnamespace "
                    "WHERE s.nspname = current_schema() AND c.relkind IN ('r', 'p') AND NOT EXISTS (SELECT 1 FROM "
                    "pg_depend d WHERE d.classid = 'pg_class'::regclass AND d.objid = c.oid AND d.deptype = 'e')")
                .int64(0, 0);
        if (tables > 0)
          throw StoreError(K::NotFsg, "'" + display + "' is a PostgreSQL database but not an fsg database (schema '" +
                                          db.exec("SELECT current_schema()").text(0, 0) +
                                          "' has tables and no fsg_meta)");
        if (s->read_only_)
          throw StoreError(K::NotFsg, "'" + display + "' is an empty PostgreSQL database, not an fsg database (create one with `fsg init " +
                                          display + "`)");
        return 0;
      }
      pg::Result meta = db.exec("SELECT application, schema_version FROM fsg_meta");
      if (meta.rows() != 1 || meta.text(0, 0) != "fsg")
        throw StoreError(K::NotFsg, "'" + display + "' is a PostgreSQL database but not an fsg database (its fsg_meta does not say fsg)");
      const int version = static_cast<int>(meta.int64(0, 1));
      if (version > pg_schema::latest_version())
        throw StoreError(K::TooNew, "database '" + display + "' has schema version " + std::to_string(version) +
                                        ", newer than this fsg supports (" +
                                        std::to_string(pg_schema::latest_version()) + "); upgrade fsg to open it");
      return version;
    };
    int version = read_version();
    if (version < pg_schema::latest_version() && s->read_only_)
      throw StoreError(K::ReadOnly, "database '" + display + "' has schema version " + std::to_string(version) +
                                        ", older than this fsg's " + std::to_string(pg_schema::latest_version()) +
                                        "; read commands never write: migrate it with `fsg init " + display + "`");
    if (options.verify) {
      const std::string problems = version == 0 ? "ok" : s->check_integrity();
      if (problems != "ok")
        throw StoreError(K::Corrupt, "database '" + display + "' is inconsistent: " + problems +
                                         " (nothing was written; restore it from a backup)");
    }
    if (version < pg_schema::latest_version()) {
      // Under the migration lock, and from the version read under it: another
      // process creating or migrating the same database has finished or waits.
      PgTransaction tx(*s, false);
      db.exec("SELECT pg_advisory_xact_lock(" + std::to_string(pg_schema::kMigrationLock) + ")");
      version = read_version();
      const bool created = version == 0;
      pg_schema::migrate_in_transaction(db, version, pg_schema::latest_version());
      // A new database's spatial index: PostGIS where an administrator installed it (measured faster).
      if (created) pg_spatial_index::convert_in_transaction(db, pg_spatial_index::for_new_database(db));
      tx.commit();
      version = pg_schema::latest_version();
    }
    s->version_ = version;
    s->postgis_ = pg_spatial_index::detect(db) == pg_spatial_index::Layout::Postgis;
  });
  return s;
}

std::unique_ptr<BackendTransaction> PgBackend::begin() {
  return std::make_unique<PgTransaction>(*this, false);
}

std::unique_ptr<BackendTransaction> PgBackend::begin_read() const {
  if (db_->in_transaction()) return nullptr;
  return std::make_unique<PgTransaction>(*this, true);
}

// Nested units: a savepoint inside an open transaction, else a transaction.
void PgBackend::nested_begin(const char* name) {
  guarded([&] {
    const bool own = !db_->in_transaction();
    db_->exec(own ? std::string("BEGIN") : std::string("SAVEPOINT ") + name);
    nested_own_.push_back(own);
  });
}

void PgBackend::nested_commit(const char* name) {
  const bool own = nested_own_.back();
  nested_own_.pop_back();
  guarded([&] { db_->exec(own ? std::string("COMMIT") : std::string("RELEASE ") + name); });
}

void PgBackend::nested_abort(const char* name) noexcept {
  const bool own = nested_own_.empty() ? false : nested_own_.back();
  if (!nested_own_.empty()) nested_own_.pop_back();
  try {
    if (own) {
      db_->exec("ROLLBACK");
    } else {
      db_->exec(std::string("ROLLBACK TO ") + name);
      db_->exec(std::string("RELEASE ") + name);
    }
  } catch (const std::exception&) {
  }
}

std::string PgBackend::check_integrity() const {
  return guarded([&] {
    // Reading every row of every table reads every page (the server checks
    // page checksums when the cluster has them), then what the server's
    // constraints cannot say.
    std::string out;
    const auto problem = [&](const char* sql, const std::string& what) {
      const std::int64_t n = db_->exec(sql).int64(0, 0);
      if (n > 0) out += (out.empty() ? "" : "\n") + std::to_string(n) + " " + what;
    };
    for (const char* table : {"scenes", "nodes", "edges", "candidates", "candidate_history", "node_geometry",
                              "observations", "ingest_runs", "node_merges"})
      db_->exec(std::string("SELECT count(*) FROM (SELECT * FROM ") + table + ") t");
    problem("SELECT count(*) FROM nodes WHERE min_x > max_x OR min_y > max_y OR min_z > max_z",
            "nodes have an empty box");
    problem("SELECT count(*) FROM edges e JOIN nodes c ON c.id = e.child_id JOIN nodes p ON p.id = e.parent_id "
            "WHERE c.scene_id <> e.scene_id OR p.scene_id <> e.scene_id",
            "edges join nodes of another scene");
    problem("SELECT count(*) FROM node_merges m JOIN nodes o ON o.id = m.old_id WHERE o.status <> 1",
            "merged nodes are not retired");
    return out.empty() ? std::string("ok") : out;
  });
}

std::int64_t PgBackend::data_version() const {
  // Migration 5's counter: one more for every committed write transaction on
  // this database, by any connection, and the same for every reader (the
  // viewer's readers compare it across connections). A snapshot's xmax moved
  // with any transaction id the cluster handed out, other databases' too.
  return guarded([&] { return db_->exec("SELECT version FROM fsg_data_version").int64(0, 0); });
}

}  // namespace fsg
