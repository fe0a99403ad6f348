#!/usr/bin/env bash
# The main job on the bundled example: dependencies, build, then import the
# hand-made kitchen graph into a fresh database and print what it holds.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
FSG=build/cli/fsg
DB="${FSG_DEMO_DB:-build/demo.fsg}"
rm -f "$DB" "$DB-wal" "$DB-shm"
echo "== fsg import $DB examples/kitchen-graph.json"
"$FSG" import "$DB" examples/kitchen-graph.json
echo "== fsg stats $DB"
"$FSG" stats "$DB"
echo "== fsg show $DB oven-1-panel"
"$FSG" show "$DB" oven-1-panel
