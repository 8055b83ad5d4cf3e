#!/usr/bin/env bash
# Runs kicklab's libFuzzer targets (tests/fuzz/), built with clang + ASan/UBSan in build-san/.
#   bash scripts/fuzz.sh [--seconds N | --runs N] [TARGET...]   each target for N s (default 300)
#                                                               or N executions; all by default
#   bash scripts/fuzz.sh --seeds-only BUILD_DIR TARGET          the seed corpus once (a ctest)
# Seeds come from tests/data, robot_models and tests/fuzz/seeds, plus generated inputs of the sizes
# that once broke the loaders (deep JSON, a 1001-link chain, a 10^6-cycle frame). The corpus grows
# in BUILD/fuzz/corpus/TARGET; a finding is written to BUILD/fuzz/findings/TARGET/ and fails the
# run (exit 1). Prints each target's executions and time.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
TARGETS_ALL="fuzz_urdf fuzz_skill fuzz_table fuzz_cli"

seeds_only=0
budget=(-max_total_time=300)
build=build-san
targets=""
while [ $# -gt 0 ]; do
  case "$1" in
    --seeds-only) seeds_only=1; build=$2; shift 2 ;;
    --seconds) budget=(-max_total_time="$2"); shift 2 ;;
    --runs) budget=(-runs="$2"); shift 2 ;;
    *) targets="$targets $1"; shift ;;
  esac
done
[ -n "$targets" ] || targets=$TARGETS_ALL

# builds the sanitizer tree only when a requested target is missing from it
if [ "$seeds_only" = 0 ]; then
  for t in $targets; do
    [ -x "$build/tests/fuzz/$t" ] || { bash scripts/sanitize.sh --build-only; break; }
  done
fi

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LSAN_OPTIONS="suppressions=$ROOT/tests/lsan.supp:print_suppressions=0"

# the seed corpus of one target, assembled fresh in $1
make_seeds() {
  local target=$1 dir=$2
  rm -rf "$dir"
  mkdir -p "$dir"
  case "$target" in
    fuzz_urdf)
      cp tests/data/urdf/*.urdf robot_models/nao_type4.urdf "$dir/"
      cp tests/fuzz/seeds/urdf/* "$dir/"
      { cat tests/data/urdf/two_link.urdf | sed 's#meshes/tetra.obj#meshes/fuzz.obj#'
        printf '\n#MESH\n'; cat tests/data/urdf/meshes/tetra.obj; } > "$dir/with_mesh.urdf"
      # a chain of 1001 links listed leaf first (once quadratic; now over the link bound)
      awk 'BEGIN { print "<robot name=\"chain\">";
        for (i = 1000; i >= 0; i--) {
          printf "<link name=\"l%d\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\n", i;
          if (i > 0) printf "<joint name=\"j%d\" type=\"revolute\"><parent link=\"l%d\"/><child link=\"l%d\"/><axis xyz=\"1 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n", i, i - 1, i }
        print "</robot>" }' > "$dir/chain_1001.urdf"
      ;;
    fuzz_skill)
      cp tests/data/skills/*.skl robot_models/skills/*.skl "$dir/"
      sed 's/^frame pre-stance 50/frame pre-stance 1000000/' robot_models/skills/ut.skl > "$dir/long_prestance.skl"
      ;;
    fuzz_table)
      cp tests/fuzz/seeds/table/* "$dir/"
      # the first byte picks the reader (fuzz_table.cpp): every JSON seed for each of the eight
      for f in tests/data/golden/*.json tests/fuzz/seeds/table_json/*.json; do
        for r in 0 2 4 6 8 10 12 14; do
          { printf "\\$(printf %o "$r")"; cat "$f"; } > "$dir/$(basename "$f").$r"
        done
      done
      { printf '\0'; head -c 150000 /dev/zero | tr '\0' '['; head -c 150000 /dev/zero | tr '\0' ']'; } > "$dir/deep.json"
      ;;
    fuzz_cli)
      cp tests/fuzz/seeds/cli/* "$dir/"
      ;;
    *) echo "fuzz.sh: unknown target $target (expected one of $TARGETS_ALL)" >&2; exit 2 ;;
  esac
}

max_len() {
  case "$1" in
    fuzz_urdf) echo 400000 ;; fuzz_skill) echo 65536 ;; fuzz_table) echo 400000 ;; *) echo 4096 ;;
  esac
}

dict() {
  case "$1" in
    fuzz_urdf) echo tests/fuzz/urdf.dict ;; fuzz_skill) echo tests/fuzz/skl.dict ;;
    fuzz_table) echo tests/fuzz/table.dict ;; *) echo tests/fuzz/cli.dict ;;
  esac
}

status=0
for t in $targets; do
  bin="$build/tests/fuzz/$t"
  seeds="$build/fuzz/seeds/$t"
  make_seeds "$t" "$seeds"
  if [ "$seeds_only" = 1 ]; then
    "$bin" -runs=0 -timeout=10 -rss_limit_mb=2048 -max_len="$(max_len "$t")" "$seeds"
    continue
  fi
  corpus="$build/fuzz/corpus/$t"
  findings="$build/fuzz/findings/$t"
  mkdir -p "$corpus" "$findings"
  log="$build/fuzz/$t.log"
  start=$(date +%s)
  # -timeout: one input taking 10 s is a hang; -rss_limit_mb: unbounded memory is a finding
  if "$bin" "${budget[@]}" -timeout=10 -rss_limit_mb=2048 -max_len="$(max_len "$t")" \
       -dict="$(dict "$t")" -print_final_stats=1 -artifact_prefix="$findings/" \
       "$corpus" "$seeds" > "$log" 2>&1; then
    result=ok
  else
    result=FINDING
    status=1
  fi
  secs=$(( $(date +%s) - start ))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  echo "fuzz.sh: $t: $result, ${execs:-?} executions in ${secs} s (log $log)"
  [ "$result" = ok ] || tail -40 "$log"
done
exit $status
