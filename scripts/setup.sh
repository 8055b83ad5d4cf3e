#!/usr/bin/env bash
# Installs the Debian 12 packages kicklab builds and tests with (as root, or with sudo), then the
# Python packages the Python package builds and tests with (pip; into .venv/ when the system
# Python is externally managed, as Debian's is), then builds into build/ (skipped with --no-build).
# clang-14 and its sanitizer/libFuzzer runtime are for the sanitizer build and the fuzz targets
# (scripts/sanitize.sh, scripts/fuzz.sh). Everything already present is skipped.
set -euo pipefail
cd "$(dirname "$0")/.."
PACKAGES="build-essential cmake pkg-config libode-dev liburdfdom-dev libtinyxml2-dev libassimp-dev
  libosmesa6-dev libpng-dev zlib1g-dev libeigen3-dev nlohmann-json3-dev libcli11-dev libgtest-dev
  libopenmpi-dev openmpi-bin clang-14 libclang-rt-14-dev python3-dev python3-venv python3-pip"
SUDO=""
[ "$(id -u)" = 0 ] || SUDO=sudo
missing=""
for p in $PACKAGES; do dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"; done
if [ -n "$missing" ]; then
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q $missing
fi
PY=$(bash scripts/python.sh)
# torch first and pinned: a CPU build (an unpinned torch would pull a multi-GB CUDA build)
"$PY" -c "import torch" 2>/dev/null || "$PY" -m pip install -q torch==2.13.0
"$PY" - <<'PYEOF' 2>/dev/null || "$PY" -m pip install -q numpy pytest "scikit-build-core>=0.10" \
  "pybind11>=2.12" "gymnasium>=1.0" "stable-baselines3>=2.3"
import numpy, pytest, scikit_build_core, pybind11, gymnasium, stable_baselines3
PYEOF
[ "${1:-}" = --no-build ] && exit 0
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
