#!/usr/bin/env bash
# Writes examples/kitchen-sequence/: the bundled example, a simulated kitchen
# from `fsg synth` (seed 3, 24 frames at 256x192, the v1 front-end profile),
# with its ground truth re-exported without the per-node point clouds to keep
# the folder small (boxes are all `fsg eval` needs). Deterministic.
#   examples/make-kitchen-sequence.sh [FSG_BINARY]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
fsg=${1:-"$root/${FSG_BUILD_DIR:-build}/cli/fsg"}
out="$root/examples/kitchen-sequence"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rm -rf "$out"
"$fsg" synth "$out" --scene kitchen --seed 3 --frames 24 --width 256 --height 192 --profile v1
"$fsg" import "$tmp/gt.fsg" "$out/gt.json" >/dev/null
"$fsg" export "$tmp/gt.fsg" -o "$out/gt.json"
"$fsg" validate "$out"
du -sh "$out"
