#!/bin/sh
# bench_store --server on the test cluster at 10^4 nodes (ctest
# PgBenchStoreBothBackendsGiveTheSameAnswers, bench/store.cmake): the SQLite
# file and the server (both spatial index layouts where PostGIS is installed,
# else cube) in one run, in a database of its own that is dropped after; it
# must exit 0 ("same answers" for the three look-ups) and print the
# server/SQLite ratios. Exit 77 (ctest: skipped) without a cluster.
#   bench_store_on_server.sh STATE_DIR BENCH_STORE
set -u
state=$1
bench=$2
if [ ! -f "$state/env" ]; then
  echo "no PostgreSQL test server ($(cat "$state/unavailable" 2>/dev/null || echo 'the cluster was not started')); skipping"
  exit 77
fi
. "$state/env"
db=fsg_bench_store_$$
admin() { "$FSG_PG_BIN/psql" -X -q -At -v ON_ERROR_STOP=1 "postgresql://fsg_admin@/$1?host=$FSG_PG_SOCKET" -c "$2"; }
admin postgres "CREATE DATABASE $db" || exit 1
index=cube
[ "$(admin "$db" "SELECT count(*) FROM pg_extension WHERE extname = 'postgis'")" = 1 ] && index=both
dir=$(mktemp -d)
out=$(timeout 240 "$bench" --max 10000 --min 10000 --points 2 --queries 50 --dir "$dir" \
  --server "postgresql://fsg_admin@/$db?host=$FSG_PG_SOCKET" --pg-index "$index" --sqlite side 2>&1)
rc=$?
rm -rf "$dir"
admin postgres "DROP DATABASE $db"
printf '%s\n' "$out"
[ "$rc" -eq 0 ] || { echo "bench_store exited $rc"; exit 1; }
for what in "box overlap" "radius" "10-nearest"; do
  printf '%s\n' "$out" | grep "$what" | grep "cube/SQLite .* same answers" | grep -qv "(0 hits)" ||
    { echo "no ratio and 'same answers' line with hits for $what"; exit 1; }
done
printf '%s\n' "$out" | grep -q "^N=10000: bulk insert SQLite .*, cube .* cube/SQLite [0-9.]*x" ||
  { echo "no bulk insert line with the cube/SQLite ratio"; exit 1; }
if [ "$index" = both ]; then
  printf '%s\n' "$out" | grep -q "postgis/SQLite" || { echo "no postgis/SQLite ratio"; exit 1; }
fi
echo "bench_store --server: same answers on SQLite and $index"
