#!/usr/bin/env bash
# The whole test suite from a fresh machine: dependencies, build, ctest.
# Tests that need ../shared/ (real data) skip with a message when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
cd "${FSG_BUILD_DIR:-build}"
ctest --output-on-failure -j"$(nproc)" "$@"
