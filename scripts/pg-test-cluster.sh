#!/usr/bin/env bash
# A throwaway PostgreSQL 15 cluster for the tests (docs/storage.md, "Running the
# tests on a server"). PostgreSQL refuses to run as root, so as root the cluster
# belongs to `nobody` (runuser); as anyone else, to that user.
#   scripts/pg-test-cluster.sh start STATE_DIR   initdb in a fresh folder under $TMPDIR, start it
#   scripts/pg-test-cluster.sh env STATE_DIR     print the shell exports the tests read
#   scripts/pg-test-cluster.sh stop STATE_DIR    stop it and remove its folder (in the background)
# STATE_DIR keeps only `env` (and `unavailable` with the reason when it could
# not start: the tests then skip, naming it). The server listens on a Unix
# socket in its folder, never on TCP; every role logs in with a password
# (scram-sha-256, from a pgpass file): no `trust`.
# Extensions in template1: cube, and PostGIS when it is installed.
# Roles: fsg_admin (superuser, owns the test databases), fsg_writer and
# fsg_reader (the group roles of scripts/pg-roles.sql), fsg_robot (a writer)
# and fsg_planner (a reader).
set -euo pipefail

cmd=${1:-}
state=${2:-}
if [ -z "$cmd" ] || [ -z "$state" ]; then
  echo "usage: pg-test-cluster.sh start|stop|env STATE_DIR" >&2
  exit 2
fi
mkdir -p "$state"
state=$(cd "$state" && pwd)

bindir=""
for d in /usr/lib/postgresql/15/bin "$(pg_config --bindir 2>/dev/null || true)"; do
  if [ -n "$d" ] && [ -x "$d/initdb" ]; then bindir=$d; break; fi
done

as_owner() {
  if [ "$(id -u)" -eq 0 ]; then runuser -u nobody -- "$@"; else "$@"; fi
}

unavailable() {
  echo "$1" > "$state/unavailable"
  echo "pg-test-cluster: cannot start a PostgreSQL server: $1 (tests that need one skip)" >&2
  exit 0  # not a failure: the tests that need the server skip with this reason
}

case "$cmd" in
  start)
    rm -f "$state/unavailable"
    if [ -f "$state/env" ]; then
      . "$state/env"
      if as_owner "$bindir/pg_ctl" -D "$FSG_PG_DIR/data" status >/dev/null 2>&1; then exit 0; fi
      rm -rf "$FSG_PG_DIR" "$state/env"
    fi
    [ -n "$bindir" ] || unavailable "initdb of PostgreSQL 15 not found (scripts/install-deps.sh --test installs postgresql-15)"
    [ -f "$("$bindir/pg_config" --sharedir 2>/dev/null || echo /usr/share/postgresql/15)/extension/cube.control" ] ||
      unavailable "the cube extension is missing (install postgresql-contrib)"
    dir=$(mktemp -d "${TMPDIR:-/tmp}/fsg-pg.XXXXXX")
    chmod 755 "$dir"  # the server's user must reach its data folder and socket
    mkdir "$dir/data" "$dir/socket" "$dir/log"
    pw() { od -An -N12 -tx1 /dev/urandom | tr -d ' \n'; }
    admin_pw=$(pw) robot_pw=$(pw) planner_pw=$(pw)
    printf '%s\n' "$admin_pw" > "$dir/admin.pw"
    if [ "$(id -u)" -eq 0 ]; then
      id nobody >/dev/null 2>&1 || unavailable "running as root and there is no user 'nobody' to own the cluster"
      chown nobody "$dir/data" "$dir/socket" "$dir/log" "$dir/admin.pw"
    fi
    chmod 700 "$dir/data"
    if ! as_owner "$bindir/initdb" -D "$dir/data" -U fsg_admin --pwfile="$dir/admin.pw" -A scram-sha-256 \
         -E UTF8 --no-locale > "$dir/initdb.log" 2>&1; then
      unavailable "initdb failed: $(tail -n 3 "$dir/initdb.log" | tr '\n' ' ')"
    fi
    rm -f "$dir/admin.pw"
    cat >> "$dir/data/postgresql.conf" <<CONF
listen_addresses = ''
unix_socket_directories = '$dir/socket'
max_connections = 120
fsync = off
synchronous_commit = off
full_page_writes = off
CONF
    # Only the socket, only passwords.
    printf 'local all all scram-sha-256\n' > "$dir/data/pg_hba.conf"
    [ "$(id -u)" -eq 0 ] && chown nobody "$dir/data/pg_hba.conf"
    if ! as_owner "$bindir/pg_ctl" -D "$dir/data" -l "$dir/log/server.log" -w -t 30 start > /dev/null 2>&1; then
      unavailable "the server did not start: $(tail -n 3 "$dir/log/server.log" 2>/dev/null | tr '\n' ' ')"
    fi
    umask 077
    cat > "$dir/pgpass" <<PASS
*:*:*:fsg_admin:$admin_pw
*:*:*:fsg_robot:$robot_pw
*:*:*:fsg_planner:$planner_pw
PASS
    export PGPASSFILE="$dir/pgpass"
    if ! "$bindir/psql" -X -q -v ON_ERROR_STOP=1 "postgresql://fsg_admin@/template1?host=$dir/socket" > "$dir/setup.log" 2>&1 <<SQL
CREATE EXTENSION cube;
CREATE ROLE fsg_writer NOLOGIN;
CREATE ROLE fsg_reader NOLOGIN;
CREATE ROLE fsg_robot LOGIN PASSWORD '$robot_pw' IN ROLE fsg_writer;
CREATE ROLE fsg_planner LOGIN PASSWORD '$planner_pw' IN ROLE fsg_reader;
SQL
    then
      as_owner "$bindir/pg_ctl" -D "$dir/data" -m immediate stop > /dev/null 2>&1 || true
      unavailable "setting up roles failed: $(tail -n 3 "$dir/setup.log" | tr '\n' ' ')"
    fi
    # PostGIS where installed (postgresql-15-postgis-3): new databases then get its spatial index, as
    # `fsg init` gives it where an administrator created the extension (docs/storage.md).
    if [ -f "$("$bindir/pg_config" --sharedir 2>/dev/null || echo /usr/share/postgresql/15)/extension/postgis.control" ]; then
      "$bindir/psql" -X -q -v ON_ERROR_STOP=1 "postgresql://fsg_admin@/template1?host=$dir/socket" \
        -c "CREATE EXTENSION postgis" >> "$dir/setup.log" 2>&1 ||
        echo "pg-test-cluster: CREATE EXTENSION postgis failed; the tests use cube ($(tail -n 1 "$dir/setup.log"))" >&2
    fi
    cat > "$state/env" <<ENV
export FSG_PG_DIR='$dir'
export FSG_PG_BIN='$bindir'
export FSG_PG_SOCKET='$dir/socket'
export PGPASSFILE='$dir/pgpass'
ENV
    echo "pg-test-cluster: PostgreSQL running on $dir/socket"
    ;;
  env)
    if [ -f "$state/env" ]; then cat "$state/env"; else
      echo "pg-test-cluster: no cluster in $state${state:+ }($(cat "$state/unavailable" 2>/dev/null || echo 'not started'))" >&2
      exit 1
    fi
    ;;
  stop)
    if [ -f "$state/env" ]; then
      . "$state/env"
      # Immediate: the cluster is thrown away, so no shutdown checkpoint (which wrote out
      # every test database's dirty pages and outlasted ctest's timeout on a loaded machine).
      as_owner "$bindir/pg_ctl" -D "$FSG_PG_DIR/data" -m immediate -w -t 60 stop > /dev/null 2>&1 || true
      rm -f "$state/env"
      # The folder holds every test database (1-2 GB after the fast mode): removing
      # it took 96-123 s on a loaded disk, the last test of the run and a serial
      # tail. The server is down (pg_ctl -w waited for it); the folder is renamed
      # at once, so nothing can use it, and removed in the background, detached
      # from ctest's pipes so ctest does not wait for it.
      if [ -d "$FSG_PG_DIR" ] && ! as_owner "$bindir/pg_ctl" -D "$FSG_PG_DIR/data" status > /dev/null 2>&1; then
        trash="$FSG_PG_DIR.removing"
        if mv "$FSG_PG_DIR" "$trash" 2>/dev/null; then
          setsid rm -rf "$trash" < /dev/null > /dev/null 2>&1 &
        else
          rm -rf "$FSG_PG_DIR"
        fi
      else
        rm -rf "$FSG_PG_DIR"
      fi
    fi
    rm -f "$state/unavailable"
    ;;
  *)
    echo "pg-test-cluster: unknown command '$cmd' (start, stop or env)" >&2
    exit 2
    ;;
esac
