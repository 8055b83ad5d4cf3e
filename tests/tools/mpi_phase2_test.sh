#!/usr/bin/env bash
# Small phase-2 runs, each twice, with --jobs 2 (forked workers) and under `mpirun -np 2` (MPI
# ranks), and the written tables compared byte for byte (issue 7; docs/parallelism.md: rank 0 writes
# the same table as --jobs N): two listed start blocks, and the attacking half of a coarse grid
# trained from the goal outward in the goal frame (issue 16). Registered by tests/CMakeLists.txt
# only when kicklab was built with MPI.
#
#   mpi_phase2_test.sh KICKLAB MPIEXEC STAND_JSON
#
# Both runs get the same command line (same binary path, same arguments, the same relative --out in
# a folder of their own), so the whole policy JSON is compared, created_by.command_line included: a
# policy holds no wall-time or host fields. The Q-table sidecar is compared too, and the two folders
# must hold the same file names (only rank 0 writes; no temporary files left behind).
#
# Works as root and without a network (CI containers): the ob1 PML over shared memory and self only
# (no UCX, no TCP BTL), no ssh agent, no CPU binding; it needs the loopback interface up (as in
# `docker run --network none`). KICKLAB_MPI_FLAGS replaces the mpirun flags.
set -euo pipefail

if [ $# -ne 3 ]; then
  echo "usage: $0 KICKLAB MPIEXEC STAND_JSON" >&2
  exit 2
fi
kicklab=$(realpath "$1")
mpiexec=$2
stand=$(realpath "$3")

work=$(mktemp -d "${TMPDIR:-/tmp}/kicklab_mpi_test.XXXXXX")
trap 'rm -rf "$work"' EXIT

# 8 episodes in rounds of 4 kicks, then 2 greedy check kicks per block: every RunUnits call has
# 2 to 4 units, so both ranks compute units in every round
listed=(phase2 --stand "$stand" --blocks "12,0;12,2" --episodes 8 --batch 4 --goalie standing
        --eval-kicks 2 --seed 7 --jobs 2 --quiet --out policy.json)
# the 12 attacking-half blocks of a 6 x 4 grid, outward, chains continuing into untrained blocks
half=(phase2 --stand "$stand" --grid 6x4 --blocks half --start-order outward --aim goal
      --episodes 8 --batch 4 --goalie diving --eval-kicks 1 --seed 9 --jobs 2 --quiet
      --out policy.json)

default_flags="--oversubscribe --bind-to none --mca pml ob1 --mca btl self,vader"
default_flags+=" --mca btl_vader_single_copy_mechanism none --mca plm_rsh_agent false"
[ "$(id -u)" = 0 ] && default_flags+=" --allow-run-as-root"
read -r -a mpi_flags <<< "${KICKLAB_MPI_FLAGS:-$default_flags}"
export OMPI_MCA_btl_base_warn_component_unused=0

# can mpirun start two processes here at all? If not (a network namespace without even a loopback
# interface that is up: Open MPI 4.1's PMIx server needs one to listen on), that is the machine, not
# kicklab, so the test is skipped (exit 77, SKIP_RETURN_CODE in tests/CMakeLists.txt), loudly
if ! probe=$(timeout 60 "$mpiexec" "${mpi_flags[@]}" -np 2 true 2>&1); then
  echo "SKIPPED: '$mpiexec ${mpi_flags[*]} -np 2 true' fails on this machine:" >&2
  echo "$probe" >&2
  exit 77
fi

# compare NAME ARGS...: run ARGS in $work/NAME/{single,mpi}; 0 when both wrote the same files
compare() {
  local name=$1 dir=$work/$1 status=0
  shift
  mkdir -p "$dir/single" "$dir/mpi"
  echo "[$name] single process: kicklab $*"
  # (set -e does not reach into a function called beside ||: each run's status is checked)
  if ! (cd "$dir/single" && timeout 300 "$kicklab" "$@"); then
    echo "FAIL [$name]: the --jobs 2 run failed" >&2
    return 1
  fi
  echo "[$name] mpi: $mpiexec ${mpi_flags[*]} -np 2 kicklab $*"
  if ! (cd "$dir/mpi" && timeout 300 "$mpiexec" "${mpi_flags[@]}" -np 2 "$kicklab" "$@"); then
    echo "FAIL [$name]: the mpirun -np 2 run failed" >&2
    return 1
  fi
  local single_files mpi_files sidecars
  single_files=$(cd "$dir/single" && ls -A)
  mpi_files=$(cd "$dir/mpi" && ls -A)
  if [ "$single_files" != "$mpi_files" ]; then
    echo "FAIL [$name]: different files written" >&2
    echo "  --jobs 2: $single_files" >&2
    echo "  mpirun:   $mpi_files" >&2
    status=1
  fi
  sidecars=$(cd "$dir/single" && ls -- *.qtab 2>/dev/null || true)
  if [ "$(echo "$sidecars" | grep -c '\.qtab$')" != 1 ]; then
    echo "FAIL [$name]: expected one .qtab sidecar beside policy.json, found: ${sidecars:-none}" >&2
    status=1
  fi
  for f in policy.json $sidecars; do
    if ! cmp "$dir/single/$f" "$dir/mpi/$f"; then
      echo "FAIL [$name]: $f differs between --jobs 2 and mpirun -np 2" >&2
      if [ "$f" = policy.json ]; then diff "$dir/single/$f" "$dir/mpi/$f" | head -40 >&2 || true; fi
      status=1
    fi
  done
  [ "$status" = 0 ] && echo "OK [$name]: policy.json and $sidecars are byte-identical (--jobs 2 vs mpirun -np 2)"
  return "$status"
}

status=0
compare listed "${listed[@]}" || status=1
compare half "${half[@]}" || status=1
exit "$status"
