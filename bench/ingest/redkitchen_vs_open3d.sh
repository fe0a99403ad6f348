#!/usr/bin/env bash
# Whole-process ingest of the 100 real RedKitchen frames beside the Open3D
# anchor, in one run (docs/ingest.md, "Whole process: RedKitchen vs Open3D").
#   bench/ingest/redkitchen_vs_open3d.sh [BUILD_DIR] [SHARED_DIR]
# BUILD_DIR defaults to build, SHARED_DIR to ../shared. `fsg synth project`
# makes the fsg-sequence once (not timed); then `fsg ingest` of it and
# /usr/bin/python3 ../shared/bench/open3d_tsdf_whole.py of the raw frames are
# timed as whole processes (wall and CPU, best of RUNS=3 each, alternating),
# and the wall ratio is printed. Without python3-open3d the anchor is skipped
# with a message; without the shared data the whole run is.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
shared=${2:-../shared}
runs=${RUNS:-3}
fsg="$build/cli/fsg"
rk="$shared/data/redkitchen"
[ -x "$fsg" ] || { echo "redkitchen_vs_open3d: $fsg is not built (scripts/build.sh fsg)" >&2; exit 1; }
if [ ! -d "$rk" ]; then echo "SKIP: no RedKitchen frames at $rk"; exit 0; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$fsg" synth project "$rk" --annotations examples/redkitchen-annotations.json --out "$work/rk" >/dev/null
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"

# Runs "$@" once; prints "WALL CPU" seconds (CPU = user + sys of the process tree).
timed() {
  local t0 t1 c0 c1 me=$BASHPID  # this subshell: its children's CPU time lands in its cutime/cstime
  c0=$(awk '{print $14+$15+$16+$17}' "/proc/$me/stat")
  t0=$(date +%s.%N)
  "$@" >/dev/null
  t1=$(date +%s.%N)
  c1=$(awk '{print $14+$15+$16+$17}' "/proc/$me/stat")
  awk -v a="$t0" -v b="$t1" -v c="$c0" -v d="$c1" -v hz="$(getconf CLK_TCK)" 'BEGIN{printf "%.2f %.2f\n", b-a, (d-c)/hz}'
}
have_o3d=0
if /usr/bin/python3 -c 'import open3d' 2>/dev/null; then have_o3d=1; fi
best_fsg="" best_o3d=""
for r in $(seq "$runs"); do
  rm -f "$work/rk.fsg"*
  read -r w c < <(timed "$fsg" ingest "$work/rk.fsg" "$work/rk" --quiet)
  echo "run $r: fsg ingest ${w} s wall, ${c} s CPU"
  if [ -z "$best_fsg" ] || awk -v a="$w" -v b="${best_fsg% *}" 'BEGIN{exit !(a<b)}'; then best_fsg="$w $c"; fi
  if [ $have_o3d -eq 1 ]; then
    read -r w c < <(timed /usr/bin/python3 "$shared/bench/open3d_tsdf_whole.py" "$rk")
    echo "run $r: Open3D TSDF ${w} s wall, ${c} s CPU"
    if [ -z "$best_o3d" ] || awk -v a="$w" -v b="${best_o3d% *}" 'BEGIN{exit !(a<b)}'; then best_o3d="$w $c"; fi
  fi
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "fsg ingest (whole process, 100 RedKitchen frames): best ${best_fsg% *} s wall, ${best_fsg#* } s CPU"
if [ $have_o3d -eq 0 ]; then
  echo "SKIP anchor: /usr/bin/python3 has no open3d (scripts/install-deps.sh installs python3-open3d)"
  exit 0
fi
echo "Open3D TSDF (whole process, same frames): best ${best_o3d% *} s wall, ${best_o3d#* } s CPU"
awk -v f="${best_fsg% *}" -v o="${best_o3d% *}" 'BEGIN{printf "fsg is %.2fx faster (wall) than Open3D\n", o/f}'
