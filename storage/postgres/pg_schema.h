// The server's schema as an ordered list of migrations, numbered as the
// SQLite file's (storage/internal/schema.cpp): version N here holds what
// version N holds there. Table fsg_meta records the application and version.
#pragma once

#include "storage/postgres/pg_connection.h"

namespace fsg::pg_schema {

int latest_version();

// Applies migrations (from, to] inside the caller's transaction, which holds
// the migration lock (kMigrationLock) and read `from` under it.
void migrate_in_transaction(pg::Connection& db, int from, int to);

// pg_advisory_xact_lock key: two processes creating or migrating one database
// at once take turns ('FSG1').
constexpr long long kMigrationLock = 0x46534731;

}  // namespace fsg::pg_schema
