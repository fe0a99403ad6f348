#!/usr/bin/env bash
# Configures and builds fsg into ./build (or $FSG_BUILD_DIR). Incremental.
#   scripts/build.sh [TARGET...]     no target: everything (`all` and every benchmark)
#   scripts/build.sh all             what the tests need (scripts/test.sh): not the
#                                    benchmarks no test runs (bench/CMakeLists.txt)
# Compiles through ccache when it is installed (a local speed-up only;
# FSG_NO_CCACHE=1 turns it off).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${FSG_BUILD_DIR:-build}"
launcher=-DCMAKE_CXX_COMPILER_LAUNCHER=
if [ -z "${FSG_NO_CCACHE:-}" ] && command -v ccache >/dev/null; then
  launcher=-DCMAKE_CXX_COMPILER_LAUNCHER=ccache
fi
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="${FSG_BUILD_TYPE:-RelWithDebInfo}" "$launcher" >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
if [ $# -eq 0 ] && grep -q '^FSG_BUILD_BENCH:BOOL=ON' "$BUILD_DIR/CMakeCache.txt"; then
  targets=(--target all --target benchmarks)
fi
cmake --build "$BUILD_DIR" -j"$(nproc)" "${targets[@]}"
