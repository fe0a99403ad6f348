// The store's schema as an ordered list of migrations. Version N of the schema
// is what migrations 1..N build; PRAGMA user_version records N.
#pragma once

#include "storage/internal/sqlite.h"

namespace fsg::schema {

// 'FSG1' in PRAGMA application_id marks a file as an fsg store.
constexpr int kApplicationId = 0x46534731;

int latest_version();

// Applies migrations (from, to] inside one transaction. Tests use a smaller
// `to` to build an old-version database.
void migrate(sql::Database& db, int from, int to);
// The same inside the caller's write transaction (BEGIN IMMEDIATE), which
// has read the version it migrates from under that lock.
void migrate_in_transaction(sql::Database& db, int from, int to);

}  // namespace fsg::schema
