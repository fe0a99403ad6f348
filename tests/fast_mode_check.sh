#!/bin/sh
# Checks scripts/test.sh's test selection in a configured build: the fast mode
# (ctest -LE slow) lists none of the sanitizer-build and fuzz tests, not even
# as a fixture setup a selected test requires (ctest -N lists those too), and
# the full mode's extra label (-L slow) lists every one of them.
#   tests/fast_mode_check.sh CTEST BUILD_DIR
set -eu
ctest=$1
build=$2
fast=$("$ctest" --test-dir "$build" -N -LE slow)
slow=$("$ctest" --test-dir "$build" -N -L slow)
bad=$(echo "$fast" | grep -E 'Test +#[0-9]+: (SanitizerBuild|SanitizedSuite|Fuzz\.[a-z_0-9]+|FuzzGate\.[A-Za-z_0-9]+)$' || true)
if [ -n "$bad" ]; then
  echo "fast_mode_check: ctest -LE slow still runs:"; echo "$bad"; exit 1
fi
for t in SanitizerBuild SanitizedSuite Fuzz.query Fuzz.graph_json Fuzz.scenefun3d Fuzz.detections Fuzz.manifest Fuzz.image; do
  echo "$slow" | grep -qE "Test +#[0-9]+: $t\$" || { echo "fast_mode_check: $t is not labelled slow"; exit 1; }
done
echo "$fast" | grep -qE 'Test +#[0-9]+: FastModeLeavesOutSlowTests$' ||
  { echo "fast_mode_check: the fast mode lost the ordinary tests"; exit 1; }
echo "fast_mode_check: $(echo "$fast" | grep -c 'Test  *#') tests in the fast mode, $(echo "$slow" | grep -c 'Test  *#') slow ones in the full mode"
