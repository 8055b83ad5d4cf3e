#!/usr/bin/env bash
# Installs the Debian 12 packages kicklab builds and tests with (as root, or with sudo), then builds
# into build/ (skipped with --no-build). clang-14 and its sanitizer/libFuzzer runtime are for the
# sanitizer build and the fuzz targets (scripts/sanitize.sh, scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
PACKAGES="build-essential cmake pkg-config libode-dev liburdfdom-dev libtinyxml2-dev libassimp-dev
  libosmesa6-dev libpng-dev zlib1g-dev libeigen3-dev nlohmann-json3-dev libcli11-dev libgtest-dev
  libopenmpi-dev openmpi-bin clang-14 libclang-rt-14-dev"
SUDO=""
[ "$(id -u)" = 0 ] || SUDO=sudo
missing=""
for p in $PACKAGES; do dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"; done
if [ -n "$missing" ]; then
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q $missing
fi
[ "${1:-}" = --no-build ] && exit 0
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
