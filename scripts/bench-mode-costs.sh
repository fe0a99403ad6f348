#!/usr/bin/env bash
# What each failure mode of the realistic front-end profile costs the full
# method (docs/ingest.md, "What each failure mode costs"): the hard suite's
# procedural scenes (the real parts left out, to keep it to minutes on 2
# shared cores; FSG_MODE_COSTS_REAL=1 keeps the real layouts) made once as
# they are and once per mode with that mode set back to its v1 value, each
# scored by `bench_quality --variant full`.
#   scripts/bench-mode-costs.sh [WORK_DIR]      (default build/mode-costs)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/${FSG_BUILD_DIR:-build}"
work=${1:-"$build/mode-costs"}
for bin in "$build/cli/fsg" "$build/bench/bench_quality"; do
  if [ ! -x "$bin" ]; then
    echo "$0: $bin is missing (build fsg and bench_quality first)" >&2
    exit 2
  fi
done
# name | the --set that turns the mode off (its v1 values)
modes="
none|
piecewise|camera_distance=1
segmenter|bleed_prob=0.08,merge_prob=0.06,partial_occluded=0,unit_holes=0,mask_small_gain=0,mask_grazing_gain=0,mask_frames=0
labels|label_frames=0,label_hypernym=0,label_flicker=0,label_confusion=0.03
part-object|part_object_confusion=0,view_degrees=0
grandparent|edge_ancestor_mean=0.55
persistent-fp|fp_persistent=0
"
mkdir -p "$work"
echo "$modes" | while IFS='|' read -r name set; do
  [ -z "$name" ] && continue
  dir="$work/$name"
  shared=/nonexistent
  if [ -n "${FSG_MODE_COSTS_REAL:-}" ]; then shared=${FSG_SHARED_DIR:-"$root/../shared"}; fi
  FSG_SHARED_DIR="$shared" FSG_SUITE_NO_REDKITCHEN=1 FSG_SYNTH_SET="$set" "$root/scripts/make-bench-suite.sh" --profile realistic "$dir" "$build/cli/fsg" \
    >/dev/null 2>&1
  echo "== mode off: $name ${set:+(--set $set)}"
  "$build/bench/bench_quality" "$dir" --variant full ${FSG_MODE_COSTS_CONFIG:+--config "$FSG_MODE_COSTS_CONFIG"} | grep -E '^full |^method'
done
