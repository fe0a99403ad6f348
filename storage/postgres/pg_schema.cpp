#include "storage/postgres/pg_schema.h"

#include <string>
#include <vector>

namespace fsg::pg_schema {
namespace {

struct Migration {
  int version;
  const char* description;
  const char* sql;
};

// Append only, as the SQLite list: never edit a migration that has shipped.
// Differences from the SQLite schema, all invisible through the Store API:
// boxes and centroids are also kept as 4-D cube values (generated from the
// doubles, so never out of step) under GiST indexes, which replace the R*Tree
// and the k-d tree as prefilters; SQLite's rowid order becomes an explicit
// `seq` column. The cubes' first coordinate is the scene: [scene_id - 1/4,
// scene_id + 1/4] for boxes (a query at exactly scene_id overlaps its own
// scene's only), [scene_id * 1e9 +- 1/4] for centroids (other scenes lie 10^9 m
// away, so a nearest-neighbour scan stays in its scene). The width keeps the
// cubes' volumes non-zero: cube's GiST insert penalty is a volume, and with a
// flat coordinate every penalty is 0 and the tree degenerates (measured on
// 10^5 random boxes: a 1 m box query took 258 ms; with the width 0.4 ms; plain
// 3-D cubes: 4 ms, and inserts 3x slower). A GiST index led by a btree_gist
// scene_id column inserted 50x slower still.
const std::vector<Migration>& migrations() {
  static const std::vector<Migration> list = {
      {1, "scenes, nodes, GiST on node boxes and centroids, edges, candidates, geometry, observations", R"sql(
CREATE EXTENSION IF NOT EXISTS cube;
CREATE TABLE scenes(
  id          bigserial PRIMARY KEY,
  name        text NOT NULL UNIQUE,
  up_x float8 NOT NULL, up_y float8 NOT NULL, up_z float8 NOT NULL,
  ref_view    text,
  source      text NOT NULL DEFAULT '',
  config_json text NOT NULL DEFAULT ''
);
CREATE TABLE nodes(
  id          bigserial PRIMARY KEY,
  scene_id    bigint NOT NULL REFERENCES scenes(id) ON DELETE CASCADE,
  external_id text NOT NULL DEFAULT '',
  role        smallint NOT NULL CHECK (role IN (0, 1, 2)),
  label       text NOT NULL,
  score       float8 NOT NULL,
  cx float8 NOT NULL, cy float8 NOT NULL, cz float8 NOT NULL,
  min_x float8 NOT NULL, min_y float8 NOT NULL, min_z float8 NOT NULL,
  max_x float8 NOT NULL, max_y float8 NOT NULL, max_z float8 NOT NULL,
  obb         bytea,
  point_count       bigint NOT NULL DEFAULT 0,
  observation_count bigint NOT NULL DEFAULT 0,
  first_frame bigint NOT NULL DEFAULT -1,
  last_frame  bigint NOT NULL DEFAULT -1,
  status      smallint NOT NULL DEFAULT 0 CHECK (status IN (0, 1)),
  box      cube GENERATED ALWAYS AS (cube(ARRAY[scene_id::float8 - 0.25::float8, min_x, min_y, min_z],
                                          ARRAY[scene_id::float8 + 0.25::float8, max_x, max_y, max_z])) STORED,
  centroid cube GENERATED ALWAYS AS (cube(ARRAY[scene_id::float8 * 1e9::float8 - 0.25::float8, cx, cy, cz],
                                          ARRAY[scene_id::float8 * 1e9::float8 + 0.25::float8, cx, cy, cz])) STORED
);
CREATE INDEX nodes_by_scene ON nodes(scene_id, id);
CREATE UNIQUE INDEX nodes_by_external_id ON nodes(scene_id, external_id) WHERE external_id <> '';
CREATE INDEX nodes_box_gist ON nodes USING gist (box);
CREATE INDEX nodes_centroid_gist ON nodes USING gist (centroid);

CREATE TABLE edges(
  id        bigserial PRIMARY KEY,
  scene_id  bigint NOT NULL REFERENCES scenes(id) ON DELETE CASCADE,
  child_id  bigint NOT NULL REFERENCES nodes(id) ON DELETE CASCADE,
  parent_id bigint NOT NULL REFERENCES nodes(id) ON DELETE CASCADE,
  kind      smallint NOT NULL CHECK (kind IN (0, 1)),
  level     text NOT NULL,
  relation  text NOT NULL DEFAULT '',
  posterior float8 NOT NULL,
  log_odds  float8 NOT NULL,
  decision  float8 NOT NULL,
  status    smallint NOT NULL CHECK (status IN (0, 1)),
  CHECK (child_id <> parent_id),
  UNIQUE (child_id, parent_id, kind)
);
CREATE INDEX edges_by_parent ON edges(parent_id);
CREATE INDEX edges_by_scene ON edges(scene_id);

CREATE TABLE candidates(
  child_id     bigint NOT NULL REFERENCES nodes(id) ON DELETE CASCADE,
  parent_id    bigint REFERENCES nodes(id) ON DELETE CASCADE,
  probability  float8 NOT NULL,
  log_odds     float8 NOT NULL,
  observations bigint NOT NULL,
  decision     float8 NOT NULL
);
CREATE UNIQUE INDEX candidates_by_child ON candidates(child_id, coalesce(parent_id, 0));
CREATE INDEX candidates_by_parent ON candidates(parent_id);
CREATE TABLE candidate_history(
  seq         bigserial PRIMARY KEY,
  child_id    bigint NOT NULL REFERENCES nodes(id) ON DELETE CASCADE,
  frame       bigint NOT NULL,
  parent_id   bigint REFERENCES nodes(id) ON DELETE CASCADE,
  probability float8 NOT NULL,
  log_odds    float8 NOT NULL
);
CREATE INDEX candidate_history_by_child ON candidate_history(child_id, frame, seq);
CREATE INDEX candidate_history_by_parent ON candidate_history(parent_id);

CREATE TABLE node_geometry(
  node_id     bigint PRIMARY KEY REFERENCES nodes(id) ON DELETE CASCADE,
  point_count bigint NOT NULL,
  points      bytea NOT NULL
);
CREATE TABLE observations(
  node_id bigint NOT NULL REFERENCES nodes(id) ON DELETE CASCADE,
  frame   bigint NOT NULL,
  x0 float8 NOT NULL, y0 float8 NOT NULL, x1 float8 NOT NULL, y1 float8 NOT NULL,
  score   float8 NOT NULL,
  cam_x float8 NOT NULL, cam_y float8 NOT NULL, cam_z float8 NOT NULL,
  dir_x float8 NOT NULL, dir_y float8 NOT NULL, dir_z float8 NOT NULL,
  PRIMARY KEY (node_id, frame)
);
)sql"},
      {2, "ingest progress for --resume", R"sql(
CREATE TABLE ingest_runs(
  scene_id             bigint PRIMARY KEY REFERENCES scenes(id) ON DELETE CASCADE,
  sequence_path        text NOT NULL,
  config_json          text NOT NULL,
  last_committed_frame bigint NOT NULL,
  engine_state         bytea NOT NULL
);
)sql"},
      {3, "the scene frame: rotation from the sequence's world to the stored geometry", R"sql(
ALTER TABLE scenes ADD COLUMN frame_qw float8 NOT NULL DEFAULT 1;
ALTER TABLE scenes ADD COLUMN frame_qx float8 NOT NULL DEFAULT 0;
ALTER TABLE scenes ADD COLUMN frame_qy float8 NOT NULL DEFAULT 0;
ALTER TABLE scenes ADD COLUMN frame_qz float8 NOT NULL DEFAULT 0;
)sql"},
      {4, "node existence and merge provenance", R"sql(
ALTER TABLE nodes ADD COLUMN existence float8 CHECK (existence IS NULL OR (existence >= 0 AND existence <= 1));
ALTER TABLE nodes ADD COLUMN tentative smallint NOT NULL DEFAULT 0 CHECK (tentative IN (0, 1));
CREATE TABLE node_merges(
  old_id      bigint PRIMARY KEY REFERENCES nodes(id) ON DELETE CASCADE,
  survivor_id bigint NOT NULL REFERENCES nodes(id) ON DELETE CASCADE,
  scene_id    bigint NOT NULL REFERENCES scenes(id) ON DELETE CASCADE,
  frame       bigint NOT NULL,
  seq         bigserial NOT NULL,
  CHECK (old_id <> survivor_id)
);
CREATE INDEX node_merges_by_survivor ON node_merges(survivor_id);
CREATE INDEX node_merges_by_scene ON node_merges(scene_id, frame, seq);
)sql"},
      // Version 5 differs by backend: the file moved its points into the node
      // rows (bulk-insert speed); the server, whose COPY streams make a second
      // table free, keeps node_geometry and gets the data version counter the
      // file has built in. Both are at 5 after it, as the numbering requires.
      // Store::data_version() (pg_open.cpp): a counter that every committed
      // write transaction moves on by one, whoever wrote (another process,
      // another connection, psql), and nothing else moves. SQLite has it built
      // in (PRAGMA data_version). The first write statement of a transaction
      // queues one deferred trigger, which bumps the counter at COMMIT: the
      // counter's row lock is held only while committing, so writers of
      // different scenes wait on each other for a commit's length at most, never
      // for a whole batch (a bump per statement would hold it from the first
      // write on, and lock_timeout would fail the others). A rolled-back
      // transaction, or savepoint, takes its bump with it. Every later table a
      // migration adds needs the same statement trigger.
      {5, "the data version counter, moved on by every committed write", R"sql(
CREATE TABLE fsg_data_version(
  only_row boolean PRIMARY KEY DEFAULT true CHECK (only_row),
  version  bigint NOT NULL
);
INSERT INTO fsg_data_version VALUES (true, 0);
-- One row per write transaction until its COMMIT: what the deferred bump hangs on.
CREATE TABLE fsg_data_version_pending(txid bigint PRIMARY KEY);

CREATE FUNCTION fsg_note_write() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  -- A transaction-local setting: reset at the transaction's end, and with a savepoint rolled back.
  IF current_setting('fsg.wrote', true) IS DISTINCT FROM 'on' THEN
    PERFORM set_config('fsg.wrote', 'on', true);
    INSERT INTO fsg_data_version_pending VALUES (txid_current());
  END IF;
  RETURN NULL;
END $$;
CREATE FUNCTION fsg_bump_data_version() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  UPDATE fsg_data_version SET version = version + 1;
  DELETE FROM fsg_data_version_pending WHERE txid = NEW.txid;
  RETURN NULL;
END $$;
CREATE CONSTRAINT TRIGGER fsg_bump_at_commit AFTER INSERT ON fsg_data_version_pending
  DEFERRABLE INITIALLY DEFERRED FOR EACH ROW EXECUTE FUNCTION fsg_bump_data_version();

CREATE TRIGGER fsg_note_write AFTER INSERT OR UPDATE OR DELETE OR TRUNCATE ON scenes FOR EACH STATEMENT EXECUTE FUNCTION fsg_note_write();
CREATE TRIGGER fsg_note_write AFTER INSERT OR UPDATE OR DELETE OR TRUNCATE ON nodes FOR EACH STATEMENT EXECUTE FUNCTION fsg_note_write();
CREATE TRIGGER fsg_note_write AFTER INSERT OR UPDATE OR DELETE OR TRUNCATE ON edges FOR EACH STATEMENT EXECUTE FUNCTION fsg_note_write();
CREATE TRIGGER fsg_note_write AFTER INSERT OR UPDATE OR DELETE OR TRUNCATE ON candidates FOR EACH STATEMENT EXECUTE FUNCTION fsg_note_write();
CREATE TRIGGER fsg_note_write AFTER INSERT OR UPDATE OR DELETE OR TRUNCATE ON candidate_history FOR EACH STATEMENT EXECUTE FUNCTION fsg_note_write();
CREATE TRIGGER fsg_note_write AFTER INSERT OR UPDATE OR DELETE OR TRUNCATE ON node_geometry FOR EACH STATEMENT EXECUTE FUNCTION fsg_note_write();
CREATE TRIGGER fsg_note_write AFTER INSERT OR UPDATE OR DELETE OR TRUNCATE ON observations FOR EACH STATEMENT EXECUTE FUNCTION fsg_note_write();
CREATE TRIGGER fsg_note_write AFTER INSERT OR UPDATE OR DELETE OR TRUNCATE ON ingest_runs FOR EACH STATEMENT EXECUTE FUNCTION fsg_note_write();
CREATE TRIGGER fsg_note_write AFTER INSERT OR UPDATE OR DELETE OR TRUNCATE ON node_merges FOR EACH STATEMENT EXECUTE FUNCTION fsg_note_write();
)sql"},
      {6, "label votes per node", R"sql(
CREATE TABLE node_label_votes(
  node_id bigint NOT NULL REFERENCES nodes(id) ON DELETE CASCADE,
  label   text NOT NULL CHECK (label <> ''),
  votes   float8 NOT NULL CHECK (votes > 0),
  PRIMARY KEY (node_id, label)
);
CREATE TRIGGER fsg_note_write AFTER INSERT OR UPDATE OR DELETE OR TRUNCATE ON node_label_votes FOR EACH STATEMENT EXECUTE FUNCTION fsg_note_write();
)sql"},
      // The file's version 7 rewrites its role check, which SQLite evaluates
      // through a temporary B-tree per row; the server's `role IN (0, 1, 2)`
      // costs nothing of the kind and stays. Nothing changes; the number keeps
      // both backends on one numbering.
      {7, "none (the file's version 7 rewrites its node role check)", R"sql(
SELECT 1;
)sql"},
  };
  return list;
}

}  // namespace

int latest_version() { return migrations().back().version; }

void migrate_in_transaction(pg::Connection& db, int from, int to) {
  if (from >= to) return;
  if (from == 0) {
    db.exec("CREATE TABLE fsg_meta(application text NOT NULL, schema_version integer NOT NULL)");
    db.exec("INSERT INTO fsg_meta VALUES ('fsg', 0)");
  }
  for (const Migration& m : migrations()) {
    if (m.version <= from || m.version > to) continue;
    try {
      db.exec(m.sql);
    } catch (const pg::Error& e) {
      throw pg::Error(e.sqlstate(), "migration " + std::to_string(m.version) + " (" + m.description +
                                        ") failed: " + e.what());
    }
    db.exec("UPDATE fsg_meta SET schema_version = " + std::to_string(m.version));
  }
}

}  // namespace fsg::pg_schema
