#!/usr/bin/env bash
# The test command: every GoogleTest suite through ctest, on all cores.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/tools/kicklab ] || bash scripts/setup.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
