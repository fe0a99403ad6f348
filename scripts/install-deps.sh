#!/usr/bin/env bash
# Installs the Debian 12 packages fsg needs, by what you mean to do with it.
# Idempotent: packages already present are skipped, so a second run does nothing.
#   scripts/install-deps.sh [--run|--test|--full]   (as root, or with sudo available)
#     --run   build fsg and run it (scripts/demo.sh): compilers and libraries only;
#             no chromium, no open3d, no clang
#     --test  (default) also what scripts/test.sh's tests use: Python test tools,
#             open3d, graphviz, sqlite3, chromium, and the viewer's browser-test
#             driver from npm (pinned by its lockfile)
#     --full  also what scripts/test.sh --full adds (CI): clang and libFuzzer for the
#             AddressSanitizer + UBSan build and the fuzz runs, ccache for rebuilding it
set -euo pipefail

mode=${1:---test}
case "$mode" in
  --run | --test | --full) ;;
  *) echo "install-deps: unknown mode '$mode' (use --run, --test or --full)" >&2; exit 2 ;;
esac

# To build and run (also what CMake's configure step looks for: the test and
# Python module sources are configured in every build).
RUN_PACKAGES=(
  build-essential cmake pkg-config
  lld                            # a faster linker: CMake links with it when present (FSG_FAST_LINKER), else gold
  libsqlite3-dev                 # storage
  libpq-dev                      # storage: the PostgreSQL backend (libpq only)
  libeigen3-dev                  # geometry
  libnanoflann-dev               # k-d tree (1.4.3: radius search takes the squared radius)
  libantlr4-runtime-dev          # query grammar runtime (4.9)
  nlohmann-json3-dev             # interchange and sequence files
  libgtest-dev                   # tests (configured in every build)
  libzip-dev                     # NumPy .npz archives (io/npy.cpp: the reference pipeline's outputs)
  libpng-dev libjpeg-dev         # PNG / JPEG decoding with errors captured (ingest/sequence/image_decode.cpp)
  wordnet-base                   # label semantics (WordNet 3.0 dictionary files)
  libedit-dev                    # REPL line editing (BSD licence)
  pybind11-dev python3-dev       # the Python module (python/), for Debian's /usr/bin/python3
  libcpp-httplib-dev             # `fsg view` HTTP server (web/README.md)
  libjs-three                    # three.js for the viewer page, served offline
)
# What the tests of scripts/test.sh use beyond that.
TEST_PACKAGES=(
  python3-numpy python3-pytest   # the Python module's arrays and its tests
  python3-open3d                 # fsg.to_open3d (optional at run time; its test uses it)
  python3-networkx               # fsg.to_networkx (optional at run time; its test uses it)
  chromium                       # the viewer's real-browser test (Debian's build; none is downloaded)
  python3 sqlite3                # the docs test (tests/docs/run_doc_blocks.py) and its SQL examples
  graphviz                       # optional at run time (fsg export --format svg|png); tested
  postgresql-15 postgresql-contrib  # the throwaway test server (scripts/pg-test-cluster.sh); contrib: cube
  postgresql-15-postgis-3        # bench_store --pg-index postgis: PostGIS measured against cube (docs/storage.md)
)
# What scripts/test.sh --full adds: the sanitizer build and the fuzz targets.
FULL_PACKAGES=(
  clang libclang-rt-14-dev       # AddressSanitizer + UBSan build, libFuzzer targets
  ccache                         # rebuilds of that build reuse earlier compiles
  antlr4                         # the grammar tool (4.7.2): scripts/regenerate-grammar.sh
)

PACKAGES=("${RUN_PACKAGES[@]}")
if [ "$mode" != --run ]; then PACKAGES+=("${TEST_PACKAGES[@]}"); fi
if [ "$mode" = --full ]; then PACKAGES+=("${FULL_PACKAGES[@]}"); fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# npm drives the browser test; Debian's nodejs ships it separately.
if [ "$mode" != --run ] && ! command -v npm >/dev/null 2>&1; then missing+=(nodejs npm); fi

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps ($mode): all ${#PACKAGES[@]} packages present"
else
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "install-deps ($mode): installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[ "$mode" = --run ] && exit 0

# puppeteer-core for tests/web/browser, exactly as package-lock.json pins it.
# puppeteer-core never downloads a browser; the test runs Debian's chromium.
# A stamp (a copy of the lockfile) skips the install when nothing changed.
BROWSER_TEST="$(cd "$(dirname "$0")/.." && pwd)/tests/web/browser"
STAMP="$BROWSER_TEST/node_modules/.fsg-lock-stamp"
if cmp -s "$BROWSER_TEST/package-lock.json" "$STAMP" 2>/dev/null; then
  echo "install-deps: browser-test npm packages present"
else
  echo "install-deps: npm ci in tests/web/browser"
  (cd "$BROWSER_TEST" && npm ci --no-audit --no-fund --loglevel=error)
  cp "$BROWSER_TEST/package-lock.json" "$STAMP"
fi
