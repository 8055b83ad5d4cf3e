#!/usr/bin/env bash
# The test command: every GoogleTest suite through ctest, on all cores; then the Python package:
# installed from this tree (pip, into build-python/ incrementally), and its pytest suite run from
# a folder outside the source tree, so the tests use the installed package and its data.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
[ -x build/tools/kicklab ] || bash scripts/setup.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
PY=$(bash scripts/python.sh)
if command -v ccache >/dev/null; then
  export CMAKE_ARGS="${CMAKE_ARGS:-} -DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
fi
"$PY" -m pip install -q --no-build-isolation "$ROOT"
RUN=$(mktemp -d)
trap 'rm -rf "$RUN"' EXIT
(cd "$RUN" && KICKLAB_BINARY="$ROOT/build/tools/kicklab" "$PY" -m pytest -q -p no:cacheprovider \
  --rootdir "$ROOT" "$ROOT/tests/python")
