#!/usr/bin/env bash
# The main job on bundled data: what running needs (install-deps.sh --run),
# the one executable the demo runs (build.sh fsg), then
#  1. ingest the bundled simulated kitchen sequence (RGB-D frames + front-end
#     detections) into a fresh database, score it against the sequence's
#     ground truth, and ask it questions;
#  2. import the hand-made kitchen graph and ask it the manipulation questions
#     the query language was made for.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --run
scripts/build.sh fsg
FSG=build/cli/fsg
DB="${FSG_DEMO_DB:-build/demo.fsg}"
rm -f "$DB" "$DB-wal" "$DB-shm"
run() { echo; echo "\$ fsg $*"; "$FSG" "$@"; }

run ingest "$DB" examples/kitchen-sequence --scene kitchen_sim --quiet
run stats "$DB" --scene kitchen_sim
run eval "$DB" --scene kitchen_sim --gt examples/kitchen-sequence/gt.json
run query "$DB" --scene kitchen_sim 'count handle <- drawer <- cabinet'
run query "$DB" --scene kitchen_sim 'handle <- drawer[top] <- cabinet'
run query "$DB" --scene kitchen_sim 'cap <- bottle' --limit 3
run query "$DB" --scene kitchen_sim 'knob <<- cabinet' --limit 3

run import "$DB" examples/kitchen-graph.json
run query "$DB" --scene demo_kitchen 'handle <- drawer[top] <- ="cabinet" near kettle'
run query "$DB" --scene demo_kitchen 'switch <-[remote] "ceiling light"'
run query "$DB" --scene demo_kitchen 'knob[2 from left] <- "control panel" <- oven'
run query "$DB" --scene demo_kitchen 'explain handle <- "cabinet door" <- "kitchen cabinet"'
