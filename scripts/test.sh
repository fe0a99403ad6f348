#!/usr/bin/env bash
# The test suite from a fresh machine: dependencies, build, ctest.
#   scripts/test.sh [--full] [CTEST_ARGS...]
# Default (fast) mode: the unit, integration, docs, Python and browser tests,
# i.e. every ctest test without the label `slow` (ctest -LE slow).
# --full (what CI runs, .ci/run): also the `slow` ones, i.e. the AddressSanitizer
# + UBSan build (scripts/sanitize-build.sh, incremental in build/asan), its
# sanitized suite and a short run of every fuzz target (fuzz/README.md).
# Tests that need ../shared/ (real data) skip with a message when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
full=0
if [ "${1:-}" = --full ]; then full=1; shift; fi
if [ $full -eq 1 ]; then scripts/install-deps.sh --full; else scripts/install-deps.sh --test; fi
# The fast mode builds what its tests run (`all`: not the four benchmarks no
# test runs); --full builds everything.
if [ $full -eq 1 ]; then scripts/build.sh; else scripts/build.sh all; fi
if [ ! -d ../shared/data ]; then
  echo "NOTE: ../shared/data is not beside this checkout: tests that read the real"
  echo "      SceneFun3D / RedKitchen data will be reported as skipped."
fi
cd "${FSG_BUILD_DIR:-build}"
if [ $full -eq 1 ]; then
  ctest --output-on-failure -j"$(nproc)" "$@"
else
  ctest --output-on-failure -j"$(nproc)" -LE slow "$@"
fi
