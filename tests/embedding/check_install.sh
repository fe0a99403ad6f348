#!/usr/bin/env bash
# check_install.sh SOURCE_DIR BUILD_DIR WORK_DIR
# The query library as a user outside the tree gets it: install the build into
# a fresh prefix, then
#   1. build examples/planner on its own with find_package(fsgQuery 0.1) and run it;
#   2. check that a too-new version request (99.0) is refused;
#   3. build the same program with pkg-config alone and run it;
#   4. check that the library exports only the API of <fsg/query.h>.
set -euo pipefail
src="$1"; build="$2"; work="$3"
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$work" && mkdir -p "$work"
prefix="$work/prefix"
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log"; fail "cmake --install"; }
for f in include/fsg/query.h lib/cmake/fsgQuery/fsgQueryConfig.cmake lib/cmake/fsgQuery/fsgQueryConfigVersion.cmake \
         lib/pkgconfig/fsg-query.pc; do
  [ -f "$prefix/$f" ] || fail "the install has no $f"
done
lib="$(ls "$prefix"/lib/libfsg_query.so.0.* | head -1)"

"$build/cli/fsg" import "$work/kitchen.fsg" "$src/examples/kitchen-graph.json" >/dev/null

# 1. CMake, out of tree.
cmake -S "$src/examples/planner" -B "$work/planner" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "configuring examples/planner against the install"; }
cmake --build "$work/planner" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "building examples/planner against the install"; }
"$here/expect_output.sh" "$here/planner_expected.txt" -- "$work/planner/fsg_planner_example" "$work/kitchen.fsg"

# 2. The version file refuses what this version cannot promise.
mkdir -p "$work/too-new"
cat >"$work/too-new/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.18)
project(too_new LANGUAGES CXX)
find_package(fsgQuery 99.0 REQUIRED)
CM
if cmake -S "$work/too-new" -B "$work/too-new/build" -DCMAKE_PREFIX_PATH="$prefix" >"$work/too-new.log" 2>&1; then
  fail "find_package(fsgQuery 99.0) succeeded against version $(grep -o 'PACKAGE_VERSION "[^"]*"' "$prefix/lib/cmake/fsgQuery/fsgQueryConfigVersion.cmake")"
fi
# CMake read the version from fsgQueryConfigVersion.cmake: it names the installed one.
grep -q 'compatible with requested version "99.0"' "$work/too-new.log" && grep -q "version: 0\.1\." "$work/too-new.log" \
  || { cat "$work/too-new.log"; fail "the refusal does not say which version is installed"; }

# 3. pkg-config.
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
flags="$(pkg-config --cflags --libs fsg-query)" || fail "pkg-config fsg-query"
[ "$(pkg-config --modversion fsg-query)" = "$(sed -n 's/^Version: //p' "$prefix/lib/pkgconfig/fsg-query.pc")" ] || fail "pkg-config version"
# shellcheck disable=SC2086
c++ -std=c++17 "$src/examples/planner/main.cpp" $flags -Wl,-rpath,"$prefix/lib" -o "$work/planner-pc" \
  || fail "compiling the planner with \$(pkg-config --cflags --libs fsg-query) = $flags"
"$here/expect_output.sh" "$here/planner_expected.txt" -- "$work/planner-pc" "$work/kitchen.fsg"

# 4. Exported symbols: the public API and nothing else (no ANTLR, Eigen, nlohmann, storage).
nm -D --defined-only "$lib" | c++filt | awk '{ $1 = ""; $2 = ""; sub(/^  /, ""); print }' | sort -u >"$work/symbols.txt"
extra="$(grep -Ev '^fsg::ql::(Database|Connection|Result)::|^fsg::ql::language_keywords(\[abi:cxx11\])?\(\)$' "$work/symbols.txt" || true)"
[ -z "$extra" ] || { echo "$extra" | head -20 >&2; fail "$(echo "$extra" | wc -l) exported symbols outside the API of <fsg/query.h> (first 20 above)"; }
for api in 'fsg::ql::Database::open(' 'fsg::ql::Connection::execute(' 'fsg::ql::Connection::interrupt()' \
           'fsg::ql::Connection::frame(' 'fsg::ql::language_keywords'; do
  grep -qF "$api" "$work/symbols.txt" || fail "the library does not export $api"
done
echo "ok: $(wc -l <"$work/symbols.txt") exported symbols, all of <fsg/query.h>"
