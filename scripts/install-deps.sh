#!/usr/bin/env bash
# Installs the Debian 12 packages fsg needs to build, test and fuzz. Idempotent:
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
  libpng-dev libjpeg-dev         # PNG / JPEG decoding with errors captured (ingest/sequence/image_decode.cpp)
  wordnet-base                   # label semantics (WordNet 3.0 dictionary files)
  libedit-dev                    # REPL line editing (BSD licence)
  clang libclang-rt-14-dev       # libFuzzer target
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
