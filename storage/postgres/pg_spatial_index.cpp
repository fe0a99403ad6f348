// The two spatial index layouts (pg_spatial_index.h) and the switch between them.
#include "storage/postgres/pg_spatial_index.h"

#include "storage/postgres/pg_connection.h"
#include "storage/store.h"

namespace fsg::pg_spatial_index {
namespace {

// Migration 1's columns and indexes, as it creates them (pg_schema.cpp).
constexpr const char* kCube = R"sql(
ALTER TABLE nodes
  ADD COLUMN box cube GENERATED ALWAYS AS (cube(ARRAY[scene_id::float8 - 0.25::float8, min_x, min_y, min_z],
                                                ARRAY[scene_id::float8 + 0.25::float8, max_x, max_y, max_z])) STORED,
  ADD COLUMN centroid cube GENERATED ALWAYS AS (cube(ARRAY[scene_id::float8 * 1e9::float8 - 0.25::float8, cx, cy, cz],
                                                     ARRAY[scene_id::float8 * 1e9::float8 + 0.25::float8, cx, cy, cz])) STORED;
CREATE INDEX nodes_box_gist ON nodes USING gist (box);
CREATE INDEX nodes_centroid_gist ON nodes USING gist (centroid);
)sql";

// The same shape in PostGIS: a box is the line between its corners (its n-D
// bounding box is the box), M the scene coordinate with the cube's widths.
constexpr const char* kPostgis = R"sql(
CREATE EXTENSION IF NOT EXISTS postgis;
ALTER TABLE nodes
  ADD COLUMN box_nd geometry GENERATED ALWAYS AS (ST_MakeLine(
      ST_MakePoint(min_x, min_y, min_z, scene_id::float8 - 0.25::float8),
      ST_MakePoint(max_x, max_y, max_z, scene_id::float8 + 0.25::float8))) STORED,
  ADD COLUMN centroid_nd geometry GENERATED ALWAYS AS (ST_MakePoint(cx, cy, cz, scene_id::float8 * 1e9::float8)) STORED;
CREATE INDEX nodes_box_nd_gist ON nodes USING gist (box_nd gist_geometry_ops_nd);
CREATE INDEX nodes_centroid_nd_gist ON nodes USING gist (centroid_nd gist_geometry_ops_nd);
)sql";

bool has_column(pg::Connection& db, const char* name) {
  return db
             .query("SELECT count(*) FROM pg_attribute WHERE attrelid = to_regclass('nodes') AND attname = $1 "
                    "AND NOT attisdropped",
                    pg::Params().add(name))
             .int64(0, 0) > 0;
}

}  // namespace

Layout detect(pg::Connection& db) { return has_column(db, "box_nd") ? Layout::Postgis : Layout::Cube; }

Layout for_new_database(pg::Connection& db) {
  return db.exec("SELECT count(*) FROM pg_extension WHERE extname = 'postgis'").int64(0, 0) > 0 ? Layout::Postgis
                                                                                                 : Layout::Cube;
}

void convert_in_transaction(pg::Connection& db, Layout layout) {
  if (layout == Layout::Postgis && !has_column(db, "box_nd")) {
    db.exec(kPostgis);
    db.exec("ALTER TABLE nodes DROP COLUMN IF EXISTS box, DROP COLUMN IF EXISTS centroid");
  } else if (layout == Layout::Cube && !has_column(db, "box")) {
    db.exec(kCube);
    db.exec("ALTER TABLE nodes DROP COLUMN IF EXISTS box_nd, DROP COLUMN IF EXISTS centroid_nd");
  }
}

void convert(const std::string& address, Layout layout) {
  const std::string display = pg::redact_address(address);
  try {
    pg::Connection db(address, display);
    db.exec("BEGIN");
    if (db.exec("SELECT to_regclass('nodes')").is_null(0, 0))
      throw StoreError(StoreError::Kind::NotFsg, "'" + display + "' has no fsg nodes table (create it with `fsg init`)");
    convert_in_transaction(db, layout);
    db.exec("COMMIT");
  } catch (const pg::Error& e) {
    throw StoreError(StoreError::Kind::Io, std::string("spatial index of '") + display + "': " + e.what());
  }
}

}  // namespace fsg::pg_spatial_index
