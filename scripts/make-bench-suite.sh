#!/usr/bin/env bash
# Generates the fixed simulated benchmark suite (docs/simulator.md, "Benchmark
# suite") and checks every sequence with `fsg validate`.
#   scripts/make-bench-suite.sh [--clean] OUT_DIR [FSG_BINARY]
# --clean: the clean-detection suite of docs/ingest.md instead (kitchen,
# bedroom and tabletop seed 1, 20 frames, `--noise clean`).
# Same binary, same suite: byte-identical sequences. About a minute on 2 cores.
set -euo pipefail
clean=0
if [ "${1:-}" = "--clean" ]; then
  clean=1
  shift
fi
if [ $# -lt 1 ]; then
  echo "usage: $0 [--clean] OUT_DIR [FSG_BINARY]" >&2
  exit 2
fi
out=$1
fsg=${2:-"$(dirname "$0")/../${FSG_BUILD_DIR:-build}/cli/fsg"}
if [ ! -x "$fsg" ]; then
  echo "$0: no fsg binary at $fsg (build first, or pass it as the second argument)" >&2
  exit 2
fi
# kind seed frames: the suite. Change it only together with docs/simulator.md.
suite="
kitchen 1 40
kitchen 2 40
kitchen 3 40
bedroom 1 40
bedroom 2 40
tabletop 1 30
tabletop 2 30
"
noise=""
if [ $clean = 1 ]; then
  suite="
kitchen 1 20
bedroom 1 20
tabletop 1 20
"
  noise="--noise clean"
fi
mkdir -p "$out"
start=$(date +%s)
echo "$suite" | while read -r kind seed frames; do
  [ -z "$kind" ] && continue
  dir="$out/$kind-s$seed"
  rm -rf "$dir"
  # shellcheck disable=SC2086  # $noise is one option or none
  "$fsg" synth "$dir" --scene "$kind" --seed "$seed" --frames "$frames" --width 320 --height 240 $noise
  "$fsg" validate "$dir"
done
echo "suite written to $out in $(( $(date +%s) - start )) s"
