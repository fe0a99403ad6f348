// The server's spatial index on node boxes and centroids, in one of two
// layouts (docs/storage.md, "PostgreSQL: measured", where both are measured):
//   cube     the schema's (migration 1): 4-D `cube` values under GiST, `&&`
//            for overlap, `<->` for k-nearest;
//   postgis  PostGIS 3: XYZM geometries (M is the scene coordinate, as the
//            cube's first one) under n-D GiST (gist_geometry_ops_nd), `&&&`
//            for overlap, `<<->>` for k-nearest.
// Either way the index only finds candidates and the answer is decided on
// the stored doubles (pg_spatial.cpp), so both give the same answers. The
// layout is a property of the database, chosen when it is created and found
// at open; bench_store --pg-index switches it to measure both.
#pragma once

#include <string>

namespace fsg {
namespace pg {
class Connection;
}

namespace pg_spatial_index {

enum class Layout { Cube, Postgis };

// The layout of an fsg database of the latest schema version.
Layout detect(pg::Connection& db);

// Rebuilds the nodes table's spatial columns and indexes as `layout` (no-op
// when it has it already) inside the caller's transaction. Throws pg::Error.
void convert_in_transaction(pg::Connection& db, Layout layout);
// The same in a transaction of its own. Throws StoreError.
void convert(const std::string& address, Layout layout);

// The layout `fsg init` gives a new database: PostGIS when an administrator
// has created the extension in it (`CREATE EXTENSION postgis`: it is not a
// trusted extension), else cube (docs/storage.md, "PostgreSQL: measured").
Layout for_new_database(pg::Connection& db);

}  // namespace pg_spatial_index
}  // namespace fsg
