#!/usr/bin/env bash
# Refits the calibration map of the stored probabilities (docs/evaluation.md,
# "Calibration map") after a change of the method:
#   scripts/fit-calibration.sh [WORK_DIR]
# 1. makes the held-out suite (scripts/make-bench-suite.sh --profile heldout:
#    seeds and layouts in neither the v1 nor the hard suite) in WORK_DIR
#    (default: a temporary folder);
# 2. ingests it with the full method and no calibration, and fits the
#    isotonic map of P(exists) and candidate z against its ground truth;
#    then ingests it again under that map and fits the isotonic map of the
#    answer probabilities of the rows of queries formed from the ground
#    truth's labels (bench_quality --fit-calibration, both passes);
# 3. writes all three to data/calibration.json, the compiled-in default, named
#    with the commit and the suite, and prints how long it took. Rebuild, then
#    measure the hard and v1 suites (bench_quality ... --reliability) and
#    update docs/evaluation.md.
# FSG_BUILD_DIR (default build) holds fsg and bench_quality. About 10 minutes
# on 2 shared cores (the suite 5, each pass 2-3).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/${FSG_BUILD_DIR:-build}"
for tool in "$build/cli/fsg" "$build/bench/bench_quality"; do
  if [ ! -x "$tool" ]; then
    echo "$0: no $tool (build the fsg and bench_quality targets first)" >&2
    exit 2
  fi
done
start=$(date +%s)
work=${1:-}
if [ -z "$work" ]; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi
"$root/scripts/make-bench-suite.sh" --profile heldout "$work/heldout" "$build/cli/fsg"
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
name="sim-heldout fit at $commit: procedural seeds 21-25 (realistic and v1 front ends), layouts 11-20 (realistic)"
"$build/bench/bench_quality" "$work/heldout" --fit-calibration "$root/data/calibration.json" "$name"
echo "refitted in $(( $(date +%s) - start )) s"
echo "now rebuild (data/calibration.json is compiled in) and measure: see docs/evaluation.md, \"Calibration map\""
