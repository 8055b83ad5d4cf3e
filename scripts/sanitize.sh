#!/usr/bin/env bash
# The sanitizer build: everything built with clang, ASan + UBSan (-fno-sanitize-recover, and
# float-cast-overflow), into build-san/ (KICKLAB_FUZZ=ON, so the fuzz targets are built there too),
# then the whole ctest suite run under it. LeakSanitizer reports are errors except the OSMesa and
# OpenMPI ones listed in tests/lsan.supp.
#   bash scripts/sanitize.sh [--build-only] [ctest arguments, e.g. -R Skill]
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
build_only=0
if [ "${1:-}" = --build-only ]; then build_only=1; shift; fi
command -v clang++-14 >/dev/null || bash scripts/setup.sh --no-build
CC=clang-14 CXX=clang++-14 cmake -S . -B build-san -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKICKLAB_FUZZ=ON >/dev/null
cmake --build build-san -j"$(nproc)"
[ "$build_only" = 1 ] && exit 0
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$ROOT/tests/lsan.supp:print_suppressions=0"
# the whole suite (SANITIZE_SKIP_LONG=1 leaves out the two longest tests, evaluate over many kicks).
# OpenMPI unloads its components at MPI_Finalize, so with the fast unwinder their leaks end at an
# "<unknown module>" frame no suppression can name; the MPI test runs with full unwinding instead.
exclude='MpiTest'
[ "${SANITIZE_SKIP_LONG:-0}" = 1 ] && exclude='MpiTest|EvaluateCli\.(AngleBoundReportsTheBestFixedAngle|ReportHoldsTheTable3Contract)'
ctest --test-dir build-san --output-on-failure -j"$(nproc)" -E "$exclude" "$@"
ASAN_OPTIONS="$ASAN_OPTIONS:fast_unwind_on_malloc=0" \
  ctest --test-dir build-san --output-on-failure -R MpiTest "$@"
