#include "storage/internal/schema.h"

#include <string>
#include <vector>

namespace fsg::schema {
namespace {

struct Migration {
  int version;
  const char* description;
  const char* sql;
  // The migration rewrites the text of a table's definition in sqlite_master
  // (under PRAGMA writable_schema), SQLite's documented way to change a CHECK
  // constraint that every stored row satisfies either way: the schema cookie
  // is then moved on, so that every connection, this one too, reads the new
  // text before its next statement.
  bool edits_schema_text{false};
};

// Append only: never edit a migration that has shipped; add a new one.
// Every column and code (role 0 object / 1 carrier / 2 unit; edge kind 0 part /
// 1 remote; edge status 0 provisional / 1 confirmed; node status 0 active /
// 1 retired) is listed in docs/storage.md; keep it in step with a new migration.
const std::vector<Migration>& migrations() {
  static const std::vector<Migration> list = {
      {1, "scenes, nodes, R*Tree on node boxes, edges, candidates, geometry, observations", R"sql(
CREATE TABLE scenes(
  id          INTEGER PRIMARY KEY,
  name        TEXT NOT NULL UNIQUE,
  up_x REAL NOT NULL, up_y REAL NOT NULL, up_z REAL NOT NULL,
  ref_view    TEXT,                       -- JSON ReferenceView, NULL when none
  source      TEXT NOT NULL DEFAULT '',
  config_json TEXT NOT NULL DEFAULT ''
);
CREATE TABLE nodes(
  id          INTEGER PRIMARY KEY,
  scene_id    INTEGER NOT NULL REFERENCES scenes(id) ON DELETE CASCADE,
  external_id TEXT NOT NULL DEFAULT '',
  role        INTEGER NOT NULL CHECK (role IN (0, 1, 2)),   -- object, carrier, unit
  label       TEXT NOT NULL,
  score       REAL NOT NULL,
  cx REAL NOT NULL, cy REAL NOT NULL, cz REAL NOT NULL,
  min_x REAL NOT NULL, min_y REAL NOT NULL, min_z REAL NOT NULL,
  max_x REAL NOT NULL, max_y REAL NOT NULL, max_z REAL NOT NULL,
  obb         BLOB,                       -- 10 little-endian doubles, NULL when none
  point_count       INTEGER NOT NULL DEFAULT 0,
  observation_count INTEGER NOT NULL DEFAULT 0,
  first_frame INTEGER NOT NULL DEFAULT -1,
  last_frame  INTEGER NOT NULL DEFAULT -1,
  status      INTEGER NOT NULL DEFAULT 0 CHECK (status IN (0, 1))
);
CREATE INDEX nodes_by_scene ON nodes(scene_id);
CREATE UNIQUE INDEX nodes_by_external_id ON nodes(scene_id, external_id) WHERE external_id <> '';

-- float32 boxes, rounded outwards by SQLite: a conservative prefilter only;
-- exact tests run on the doubles in nodes. Kept in step by triggers.
CREATE VIRTUAL TABLE node_boxes USING rtree(id, min_x, max_x, min_y, max_y, min_z, max_z, +scene_id);
CREATE TRIGGER nodes_box_insert AFTER INSERT ON nodes BEGIN
  INSERT INTO node_boxes VALUES (new.id, new.min_x, new.max_x, new.min_y, new.max_y, new.min_z, new.max_z, new.scene_id);
END;
CREATE TRIGGER nodes_box_update AFTER UPDATE OF min_x, max_x, min_y, max_y, min_z, max_z ON nodes BEGIN
  UPDATE node_boxes SET min_x = new.min_x, max_x = new.max_x, min_y = new.min_y, max_y = new.max_y,
                        min_z = new.min_z, max_z = new.max_z WHERE id = new.id;
END;
CREATE TRIGGER nodes_box_delete AFTER DELETE ON nodes BEGIN
  DELETE FROM node_boxes WHERE id = old.id;
END;

CREATE TABLE edges(
  id        INTEGER PRIMARY KEY,
  scene_id  INTEGER NOT NULL REFERENCES scenes(id) ON DELETE CASCADE,
  child_id  INTEGER NOT NULL REFERENCES nodes(id) ON DELETE CASCADE,
  parent_id INTEGER NOT NULL REFERENCES nodes(id) ON DELETE CASCADE,
  kind      INTEGER NOT NULL CHECK (kind IN (0, 1)),       -- part, remote
  level     TEXT NOT NULL,                                 -- O-C, O-U, C-U, ...
  relation  TEXT NOT NULL DEFAULT '',
  posterior REAL NOT NULL,
  log_odds  REAL NOT NULL,
  decision  REAL NOT NULL,
  status    INTEGER NOT NULL CHECK (status IN (0, 1)),     -- provisional, confirmed
  CHECK (child_id <> parent_id),
  UNIQUE (child_id, parent_id, kind)
);
CREATE INDEX edges_by_parent ON edges(parent_id);
CREATE INDEX edges_by_scene ON edges(scene_id);

-- The full candidate-parent distribution of each child; parent_id NULL is the null parent.
CREATE TABLE candidates(
  child_id     INTEGER NOT NULL REFERENCES nodes(id) ON DELETE CASCADE,
  parent_id    INTEGER REFERENCES nodes(id) ON DELETE CASCADE,
  probability  REAL NOT NULL,
  log_odds     REAL NOT NULL,
  observations INTEGER NOT NULL,
  decision     REAL NOT NULL
);
CREATE UNIQUE INDEX candidates_by_child ON candidates(child_id, ifnull(parent_id, 0));
CREATE TABLE candidate_history(
  child_id    INTEGER NOT NULL REFERENCES nodes(id) ON DELETE CASCADE,
  frame       INTEGER NOT NULL,
  parent_id   INTEGER REFERENCES nodes(id) ON DELETE CASCADE,
  probability REAL NOT NULL,
  log_odds    REAL NOT NULL
);
CREATE INDEX candidate_history_by_child ON candidate_history(child_id, frame);

-- Points as one blob per node (see storage/internal/point_codec.h).
CREATE TABLE node_geometry(
  node_id     INTEGER PRIMARY KEY REFERENCES nodes(id) ON DELETE CASCADE,
  point_count INTEGER NOT NULL,
  points      BLOB NOT NULL
);
CREATE TABLE observations(
  node_id INTEGER NOT NULL REFERENCES nodes(id) ON DELETE CASCADE,
  frame   INTEGER NOT NULL,
  x0 REAL NOT NULL, y0 REAL NOT NULL, x1 REAL NOT NULL, y1 REAL NOT NULL,
  score   REAL NOT NULL,
  cam_x REAL NOT NULL, cam_y REAL NOT NULL, cam_z REAL NOT NULL,
  dir_x REAL NOT NULL, dir_y REAL NOT NULL, dir_z REAL NOT NULL,
  PRIMARY KEY (node_id, frame)
) WITHOUT ROWID;
)sql"},
      {2, "ingest progress for --resume", R"sql(
CREATE TABLE ingest_runs(
  scene_id             INTEGER PRIMARY KEY REFERENCES scenes(id) ON DELETE CASCADE,
  sequence_path        TEXT NOT NULL,
  config_json          TEXT NOT NULL,
  last_committed_frame INTEGER NOT NULL,
  engine_state         BLOB NOT NULL
);
)sql"},
      {3, "the scene frame: rotation from the sequence's world to the stored geometry", R"sql(
-- A unit quaternion (w, x, y, z). Scenes stored before it keep their
-- geometry as it was: the identity.
ALTER TABLE scenes ADD COLUMN frame_qw REAL NOT NULL DEFAULT 1;
ALTER TABLE scenes ADD COLUMN frame_qx REAL NOT NULL DEFAULT 0;
ALTER TABLE scenes ADD COLUMN frame_qy REAL NOT NULL DEFAULT 0;
ALTER TABLE scenes ADD COLUMN frame_qz REAL NOT NULL DEFAULT 0;
)sql"},
      {4, "node existence and merge provenance", R"sql(
-- P(exists) of ingested nodes (NULL: unknown, e.g. imported) and whether it
-- is below the ingest's threshold (tentative nodes are left out of answers).
ALTER TABLE nodes ADD COLUMN existence REAL CHECK (existence IS NULL OR (existence >= 0 AND existence <= 1));
ALTER TABLE nodes ADD COLUMN tentative INTEGER NOT NULL DEFAULT 0 CHECK (tentative IN (0, 1));
-- Reconciliation: node old_id (kept, status retired) was merged into survivor_id after `frame`.
CREATE TABLE node_merges(
  old_id      INTEGER PRIMARY KEY REFERENCES nodes(id) ON DELETE CASCADE,
  survivor_id INTEGER NOT NULL REFERENCES nodes(id) ON DELETE CASCADE,
  scene_id    INTEGER NOT NULL REFERENCES scenes(id) ON DELETE CASCADE,
  frame       INTEGER NOT NULL,
  CHECK (old_id <> survivor_id)
);
CREATE INDEX node_merges_by_survivor ON node_merges(survivor_id);
CREATE INDEX node_merges_by_scene ON node_merges(scene_id);
)sql"},
      // The server's version 5 is its data version counter instead (PRAGMA
      // data_version is built into a file): storage/postgres/pg_schema.cpp.
      {5, "the points in the node row (node_geometry folded into nodes)", R"sql(
-- A bulk insert then writes one row per node, as raw SQLite's shape does,
-- instead of a second row in a second B-tree behind a second foreign-key
-- check (docs/storage.md, "Bulk insert"). `geometry`: the point_codec blob,
-- NULL when the node has none; `geometry_points`: its point count (not
-- point_count, the fused points the engine counted), before the blob so that
-- reading it never walks the blob's overflow pages.
ALTER TABLE nodes ADD COLUMN geometry_points INTEGER NOT NULL DEFAULT 0;
ALTER TABLE nodes ADD COLUMN geometry BLOB;
UPDATE nodes SET geometry = (SELECT g.points FROM node_geometry g WHERE g.node_id = nodes.id),
                 geometry_points = (SELECT g.point_count FROM node_geometry g WHERE g.node_id = nodes.id)
  WHERE id IN (SELECT node_id FROM node_geometry);
DROP TABLE node_geometry;
)sql"},
      {6, "label votes per node", R"sql(
-- The score-weighted labels of the detections matched to a node (its label is
-- the top one); nodes without rows have only their label (imported graphs,
-- scenes stored before this migration).
CREATE TABLE node_label_votes(
  node_id INTEGER NOT NULL REFERENCES nodes(id) ON DELETE CASCADE,
  label   TEXT NOT NULL CHECK (label <> ''),
  votes   REAL NOT NULL CHECK (votes > 0),
  PRIMARY KEY (node_id, label)
) WITHOUT ROWID;
)sql"},
      {7, "the node role check as three comparisons", R"sql(
-- `role IN (0, 1, 2)` and `role = 0 OR role = 1 OR role = 2` pass the same
-- rows, but SQLite codes a CHECK's IN list of more than two values as a
-- temporary B-tree that it builds, fills and clears again for every row
-- inserted (no once-only build inside a constraint): at 10^5 nodes 100 001
-- table clears, about 6% of a bulk insert's instructions (docs/storage.md,
-- "Bulk insert"). A CHECK cannot be altered in place; the table's stored text
-- is rewritten instead, as SQLite's ALTER TABLE documentation describes for
-- a constraint every row already satisfies.
PRAGMA writable_schema = ON;
UPDATE sqlite_master SET sql = replace(sql, 'CHECK (role IN (0, 1, 2))', 'CHECK (role = 0 OR role = 1 OR role = 2)')
  WHERE type = 'table' AND name = 'nodes';
)sql", true},
  };
  return list;
}

}  // namespace

int latest_version() { return migrations().back().version; }

void migrate(sql::Database& db, int from, int to) {
  if (from >= to) return;
  sql::Transaction tx(db);
  migrate_in_transaction(db, from, to);
  tx.commit();
}

void migrate_in_transaction(sql::Database& db, int from, int to) {
  if (from >= to) return;
  if (from == 0) db.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
  for (const Migration& m : migrations()) {
    if (m.version <= from || m.version > to) continue;
    try {
      db.exec(m.sql);
      if (m.edits_schema_text) {
        const std::int64_t cookie = db.query_int64("PRAGMA schema_version");
        db.exec("PRAGMA schema_version = " + std::to_string(cookie + 1));
        // Off, and this connection reads the schema again (an SQLite without
        // RESET takes it as OFF: the connection then checks the old, equivalent
        // text until it is reopened; every other connection sees the cookie move).
        db.exec("PRAGMA writable_schema = RESET");
      }
    } catch (const sql::Error& e) {
      throw sql::Error(e.code(), "migration " + std::to_string(m.version) + " (" + m.description +
                                     ") failed: " + e.what());
    }
    db.exec("PRAGMA user_version = " + std::to_string(m.version));
  }
}

}  // namespace fsg::schema
