#!/usr/bin/env bash
# Builds the AddressSanitizer + UBSan build (clang++; every library, the fsg
# executable, the sanitized tests and the libFuzzer targets) into BUILD_DIR
# (default build-asan). Incremental. ctest runs it as the SanitizerBuild
# fixture (tests/fuzz.cmake); by hand:
#   scripts/sanitize-build.sh build-asan && ctest --test-dir build-asan -L sanitized
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build-asan}
cxx=${FSG_CLANGXX:-clang++}
cc=${FSG_CLANG:-clang}
launcher=()
if command -v ccache >/dev/null; then  # a local speed-up only
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
if [ ! -f "$dir/CMakeCache.txt" ]; then
  # -O1 -g1: fast enough to test, line numbers in reports, half the compile
  # time of full debug information.
  cmake -S . -B "$dir" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_COMPILER="$cc" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DFSG_SANITIZE=address,undefined -DFSG_FUZZ=ON \
    -DFSG_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null
fi
cmake --build "$dir" -j"$(nproc)" --target fsg sanitized_tests fuzz_targets
