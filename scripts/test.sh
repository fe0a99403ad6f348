#!/usr/bin/env bash
# The whole test suite from a fresh machine: dependencies, build, ctest.
# Tests that need ../shared/ (real data) skip with a message when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
if [ ! -d ../shared/data ]; then
  echo "NOTE: ../shared/data is not beside this checkout: tests that read the real"
  echo "      SceneFun3D / RedKitchen data will be reported as skipped."
fi
cd "${FSG_BUILD_DIR:-build}"
ctest --output-on-failure -j"$(nproc)" "$@"
