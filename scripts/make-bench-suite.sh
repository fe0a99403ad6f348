#!/usr/bin/env bash
# Generates the fixed simulated benchmark suite (docs/simulator.md, "Benchmark
# suite") and checks every sequence with `fsg validate`.
#   scripts/make-bench-suite.sh [--clean | --profile v1|realistic] OUT_DIR [FSG_BINARY]
# Default (and --profile v1): the issue-4 suite with the v1 front end.
# --clean: the clean-detection suite of docs/ingest.md instead (kitchen,
# bedroom and tabletop seed 1, 20 frames, `--noise clean`).
# --profile realistic: the hard suite of issue 19 (docs/simulator.md, "Hard
# suite"): procedural scenes, 10 real SceneFun3D layouts and RedKitchen over
# detector seeds 1-10 with the run-level annotation; the real data is read
# from FSG_SHARED_DIR (default: ../shared beside the checkout) and its part
# is left out, with a message, without it. FSG_SYNTH_SET=K=V,... is passed
# to every `fsg synth` as --set (scripts/bench-mode-costs.sh uses it), and
# FSG_SUITE_NO_REDKITCHEN=1 leaves RedKitchen out.
# --profile heldout: the calibration fit's suite (scripts/fit-calibration.sh):
# seeds and layouts in neither the v1 nor the hard suite: procedural seeds
# 21-25 under the realistic and the v1 front end, layouts 11-20 of
# FSG_SHARED_DIR under the realistic one; no RedKitchen.
# Same binary, same suite: byte-identical sequences. About a minute on 2 cores
# (the hard suite: a few minutes).
set -euo pipefail
clean=0
profile=v1
if [ "${1:-}" = "--clean" ]; then
  clean=1
  shift
elif [ "${1:-}" = "--profile" ]; then
  profile=${2:-}
  shift 2 || true
  if [ "$profile" != v1 ] && [ "$profile" != realistic ] && [ "$profile" != heldout ]; then
    echo "$0: --profile must be v1, realistic or heldout, not '$profile'" >&2
    exit 2
  fi
fi
if [ $# -lt 1 ]; then
  echo "usage: $0 [--clean | --profile v1|realistic|heldout] OUT_DIR [FSG_BINARY]" >&2
  exit 2
fi
root="$(cd "$(dirname "$0")/.." && pwd)"
shared=${FSG_SHARED_DIR:-"$root/../shared"}
set_opt=()
if [ -n "${FSG_SYNTH_SET:-}" ]; then set_opt=(--set "$FSG_SYNTH_SET"); fi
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
noise="--profile v1"
if [ "$profile" = realistic ]; then
  # New seeds, never used while the method was developed.
  suite="
kitchen 11 40
kitchen 12 40
kitchen 13 40
bedroom 11 40
bedroom 12 40
tabletop 11 30
tabletop 12 30
"
  noise="--profile realistic"
fi
if [ "$profile" = heldout ]; then
  # Seeds of neither the v1 (1-3) nor the hard suite (11-13): calibration only.
  suite="
kitchen 21 40
kitchen 22 40
kitchen 23 40
kitchen 24 40
kitchen 25 40
bedroom 21 40
bedroom 22 40
bedroom 23 40
tabletop 21 30
tabletop 22 30
tabletop 23 30
"
  noise="--profile realistic"
fi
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
  "$fsg" synth "$dir" --scene "$kind" --seed "$seed" --frames "$frames" --width 320 --height 240 $noise ${set_opt[@]+"${set_opt[@]}"}
  "$fsg" validate "$dir" >/dev/null
  if [ "$profile" = heldout ]; then
    # ... and with the v1 front end, so that one map serves both front ends.
    dir="$out/$kind-s$seed-v1"
    rm -rf "$dir"
    "$fsg" synth "$dir" --scene "$kind" --seed "$seed" --frames "$frames" --width 320 --height 240 --profile v1 ${set_opt[@]+"${set_opt[@]}"}
    "$fsg" validate "$dir" >/dev/null
  fi
done
if [ "$profile" = realistic ] || [ "$profile" = heldout ]; then
  graphs="$shared/data/scenefun3d-graphs"
  if [ -d "$graphs" ]; then
    # The first 10 SceneFun3D scenes (by id), detector seed 1, 40 frames
    # (heldout: the next 10).
    layouts=$(ls "$graphs" | grep -E '^[0-9]+\.json$' | sort | head -10)
    if [ "$profile" = heldout ]; then layouts=$(ls "$graphs" | grep -E '^[0-9]+\.json$' | sort | sed -n 11,20p); fi
    for g in $layouts; do
      dir="$out/layout-${g%.json}"
      rm -rf "$dir"
      "$fsg" synth "$dir" --from-graph "$graphs/$g" --seed 1 --frames 40 --width 320 --height 240 $noise ${set_opt[@]+"${set_opt[@]}"} >/dev/null
      "$fsg" validate "$dir" >/dev/null
    done
  else
    echo "$0: no $graphs: the real layouts are left out" >&2
  fi
  rk="$shared/data/redkitchen"
  if [ "$profile" = heldout ]; then
    :  # RedKitchen is one room: the hard suite's
  elif [ -n "${FSG_SUITE_NO_REDKITCHEN:-}" ]; then
    echo "$0: FSG_SUITE_NO_REDKITCHEN is set: RedKitchen is left out" >&2
  elif [ -d "$rk" ]; then
    # RedKitchen, run-level annotation, detector seeds 1-10, every frame.
    for seed in 1 2 3 4 5 6 7 8 9 10; do
      dir="$out/redkitchen-s$seed"
      rm -rf "$dir"
      "$fsg" synth project "$rk" --annotations "$root/examples/redkitchen-runs-annotations.json" --out "$dir" \
        --seed "$seed" $noise ${set_opt[@]+"${set_opt[@]}"} >/dev/null
      "$fsg" validate "$dir" >/dev/null
    done
  else
    echo "$0: no $rk: RedKitchen is left out" >&2
  fi
fi
echo "suite written to $out in $(( $(date +%s) - start )) s"
