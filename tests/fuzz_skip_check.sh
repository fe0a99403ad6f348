#!/bin/sh
# Configures fsg where clang++ cannot build libFuzzer targets (FSG_CLANGXX=/bin/false)
# and checks that the sanitizer and fuzz tests are still there, reported as
# skipped with the reason, not silently missing.
#   tests/fuzz_skip_check.sh SRC_DIR SCRATCH_BUILD_DIR
set -eu
src=$1
out=$2
rm -rf "$out"
# No Python module and no benchmarks: neither has a fuzz or sanitizer test,
# and finding Python's development files is a third of a configure.
cmake -S "$src" -B "$out" -DFSG_CLANGXX=/bin/false -DFSG_BUILD_BENCH=OFF -DFSG_BUILD_PYTHON=OFF >/dev/null
log=$(ctest --test-dir "$out" -R '^(Fuzz\.|Sanitize)' -V 2>&1) || { echo "$log"; exit 1; }
echo "$log"
for t in Fuzz.query Fuzz.graph_json Fuzz.scenefun3d Fuzz.detections Fuzz.manifest Fuzz.image Fuzz.npz Fuzz.mcp SanitizerBuild SanitizedSuite; do
  echo "$log" | grep -q "$t .*Skipped" || { echo "fuzz_skip_check: $t is not reported as skipped"; exit 1; }
done
echo "$log" | grep -q "SKIPPED: /bin/false cannot link -fsanitize=fuzzer,address,undefined (install libclang-rt-14-dev)" ||
  { echo "fuzz_skip_check: the reason is not printed"; exit 1; }
rm -rf "$out"
