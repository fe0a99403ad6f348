#!/usr/bin/env bash
# Installs the Debian 12 packages fsg needs to build, test and fuzz, and the
# viewer's browser-test driver from npm (pinned by its lockfile). Idempotent:
# packages already present are skipped, so a second run does nothing.
# Usage: scripts/install-deps.sh        (as root, or with sudo available)
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config
  libsqlite3-dev                 # storage
  libeigen3-dev                  # geometry
  libnanoflann-dev               # k-d tree (1.4.3: radius search takes the squared radius)
  libantlr4-runtime-dev antlr4   # query grammar runtime (4.9) and tool (4.7.2, regeneration only)
  nlohmann-json3-dev             # interchange and sequence files
  libgtest-dev                   # tests
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev  # images, masks
  libzip-dev                     # NumPy .npz archives (io/npy.cpp: the reference pipeline's outputs)
  libpng-dev libjpeg-dev         # PNG / JPEG decoding with errors captured (ingest/sequence/image_decode.cpp)
  wordnet-base                   # label semantics (WordNet 3.0 dictionary files)
  libedit-dev                    # REPL line editing (BSD licence)
  clang libclang-rt-14-dev       # libFuzzer target
  pybind11-dev python3-dev       # the Python module (python/), for Debian's /usr/bin/python3
  python3-numpy python3-pytest   # its arrays and its tests
  python3-open3d                 # fsg.to_open3d (optional at run time; its test uses it)
  libcpp-httplib-dev             # `fsg view` HTTP server (web/README.md)
  libjs-three                    # three.js for the viewer page, served offline
  chromium                       # the viewer's real-browser test (Debian's build; none is downloaded)
  python3 sqlite3                # the docs test (tests/docs/run_doc_blocks.py) and its SQL examples
  graphviz                       # optional at run time (fsg export --format svg|png); tested in CI
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# npm drives the browser test; Debian's nodejs ships it separately.
if ! command -v npm >/dev/null 2>&1; then missing+=(nodejs npm); fi

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
else
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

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
