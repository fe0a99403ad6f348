// The server's spatial index on node boxes and centroids, in one of two
// layouts (docs/storage.md, "PostgreSQL: measured", where both are measured):
//   cube     the schema's (migration 1): 4-D `cube` values under GiST, `&&`
//            for overlap, `<->` for k-nearest;
//   postgis  PostGIS 3: XYZM geometries (M is the scene coordinate, as the
//            cube's first one) under n-D GiST (gist_geometry_ops_nd), `&&&`
//            for overlap, `<<->>` for k-nearest.
// Either way the index only finds candidates and the answer is decided on
// the stored doubles (pg_spatial.cpp), so both give the same answers. The
// layout is a property of the database, found at open; only bench_store
// --pg-index switches it (PostGIS is not a trusted extension: a superuser).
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
// when it has it already), in one transaction. Throws StoreError.
void convert(const std::string& address, Layout layout);

}  // namespace pg_spatial_index
}  // namespace fsg
