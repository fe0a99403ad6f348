#!/usr/bin/env bash
# The method-quality benchmark (bench/quality): makes the simulator's suite
# (scripts/make-bench-suite.sh) when SUITE_DIR has none, then prints the
# paper-style tables for the full method and its ablations.
#   scripts/bench-quality.sh [SUITE_DIR] [--misses]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/${FSG_BUILD_DIR:-build}"
suite=${1:-"$build/bench-suite"}
shift || true
for bin in "$build/cli/fsg" "$build/bench/bench_quality"; do
  if [ ! -x "$bin" ]; then
    echo "$0: $bin is missing (run scripts/build.sh first)" >&2
    exit 2
  fi
done
if ! ls "$suite"/*/gt.json >/dev/null 2>&1; then
  "$root/scripts/make-bench-suite.sh" "$suite" "$build/cli/fsg"
fi
exec "$build/bench/bench_quality" "$suite" "$@"
