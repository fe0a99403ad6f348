-- The fsg role set on a PostgreSQL server (docs/storage.md, "Roles").
-- Run by the database's owner (who ran `fsg init`), in that database, after
-- `fsg init` and again after an upgrade that migrated the schema:
--   psql "postgresql://owner@host/fleet" -v ON_ERROR_STOP=1 -f scripts/pg-roles.sql
-- fsg_writer (robots): read, create and extend scenes (insert, update, delete
--   rows; ids from the sequences). Not: change the schema (only the owner migrates).
-- fsg_reader (planners, the viewer): read only. Every write is refused with
--   "permission denied", which fsg reports as StoreError ReadOnly.
-- Login roles join one of them: CREATE ROLE robot7 LOGIN PASSWORD '...' IN ROLE fsg_writer;
-- Authenticate with passwords (scram-sha-256) or certificates: never `trust`.
DO $$
BEGIN
  IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = 'fsg_writer') THEN CREATE ROLE fsg_writer NOLOGIN; END IF;
  IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = 'fsg_reader') THEN CREATE ROLE fsg_reader NOLOGIN; END IF;
  EXECUTE format('GRANT CONNECT ON DATABASE %I TO fsg_writer, fsg_reader', current_database());
  EXECUTE format('GRANT USAGE ON SCHEMA %I TO fsg_writer, fsg_reader', current_schema());
  EXECUTE format('GRANT SELECT ON ALL TABLES IN SCHEMA %I TO fsg_reader', current_schema());
  EXECUTE format('GRANT SELECT, INSERT, UPDATE, DELETE ON ALL TABLES IN SCHEMA %I TO fsg_writer', current_schema());
  EXECUTE format('GRANT USAGE, SELECT, UPDATE ON ALL SEQUENCES IN SCHEMA %I TO fsg_writer', current_schema());
END
$$;
