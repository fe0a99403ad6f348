#!/usr/bin/env bash
# Runs one libFuzzer target of the sanitizer build (scripts/sanitize-build.sh)
# for SECONDS seconds over a copy of its checked-in seed corpus.
#   fuzz/run_fuzz.sh ASAN_BUILD_DIR TARGET [SECONDS]     TARGET: query, graph_json, ...
# The verdict is the fuzzer's exit status: a crash, an AddressSanitizer or
# UBSan report (every sanitizer aborts: -fno-sanitize-recover), a timeout or
# running out of memory makes it non-zero, and so this script's. As a second
# check the WHOLE log (not a tail) is searched for a sanitizer report.
set -euo pipefail
build=$1
target=$2
secs=${3:-60}
src=$(cd "$(dirname "$0")/.." && pwd)
bin="$build/fuzz/fuzz_$target"
work="$build/fuzz/run-$target"
[ -x "$bin" ] || { echo "run_fuzz: $bin is not built (scripts/sanitize-build.sh $build)" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work/corpus"
cp "$src/fuzz/corpus/$target"/* "$work/corpus/"
args=("$work/corpus" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
      -artifact_prefix="$work/")
[ -f "$src/fuzz/$target.dict" ] && args+=(-dict="$src/fuzz/$target.dict")
log="$work/fuzz.log"
status=0
"$bin" "${args[@]}" >"$log" 2>&1 || status=$?
tail -n 20 "$log"  # for the reader only; the verdict below does not depend on it
if [ "$status" -ne 0 ]; then
  echo "FUZZ FAILED: fuzz_$target exited with status $status; reproducer in $work/, full log $log"
  exit 1
fi
if grep -qE '(^|==[0-9]+== *)ERROR: |^SUMMARY: |runtime error: ' "$log"; then
  echo "FUZZ FAILED: fuzz_$target exited 0 but its log has a sanitizer report ($log)"
  exit 1
fi
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
echo "fuzz_$target: ${runs:-?} runs in ${secs} s, no finding"
