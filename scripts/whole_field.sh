#!/usr/bin/env bash
# Issue 16's experiment: phase 2 from every block of the attacking half (or the whole field), in one
# sweep from the goal outward, then the whole-field evaluation against the hand-coded chain and its
# map. Writes OUT/{policy,report}.json, OUT/report.md, OUT/map.png and prints each step's seconds.
#   bash scripts/whole_field.sh [OUT]        (default out/whole_field)
# Environment: BLOCKS (half | all, default half), GRID (default 60x30), EPISODES (default 27000),
# GOALIE (default diving), AIM (field | goal: phase2 --aim, default field), GAMMA (phase2 --gamma,
# default 0.9, the paper's), GAP (1: phase2 --gap-action, default 0), PHI
# (phase2 --phi, default 10, the paper's), CONFIRM and CONFIRM_WITHIN (phase2 --confirm N
# --confirm-within M: after training, a Monte Carlo check of the greedy choice in the start blocks
# within M m of the goal centre; default 0, off, and 0, every start block), STARTS (starts per block in the evaluation, default 4),
# STAND (a phase-1 table; by default `kicklab phase1` is run into OUT/kick_stand.json), JOBS
# (default 0: all cores), KICKLAB (the binary, default build/tools/kicklab).
set -euo pipefail
cd "$(dirname "$0")/.."
K=${KICKLAB:-build/tools/kicklab}
[ -x "$K" ] || bash scripts/setup.sh
OUT=${1:-out/whole_field}
BLOCKS=${BLOCKS:-half}
STAND=${STAND:-$OUT/kick_stand.json}
JOBS=${JOBS:-0}
learner=(--phi "${PHI:-10}" --confirm "${CONFIRM:-0}" --confirm-within "${CONFIRM_WITHIN:-0}")
[ "${GAP:-0}" = 1 ] && learner+=(--gap-action)
mkdir -p "$OUT"
[ -f "$STAND" ] || "$K" phase1 --jobs "$JOBS" --quiet --out "$STAND"
region=0,15,-10,10
[ "$BLOCKS" = all ] && region=-15,15,-10,10
t0=$(date +%s)
# optimism over the goal mouth in every start block, the sample-average rate (README, "The MDP, as built")
"$K" phase2 --stand "$STAND" --blocks "$BLOCKS" --grid "${GRID:-60x30}" --start-order outward \
  --episodes "${EPISODES:-27000}" --goalie "${GOALIE:-diving}" --aim "${AIM:-field}" "${learner[@]}" \
  --gamma "${GAMMA:-0.9}" --alpha visits --start-mouth-q 110.5 --jobs "$JOBS" --checkpoint-every 3000 \
  --quiet --out "$OUT/policy.json"
t1=$(date +%s)
"$K" evaluate --policy "$OUT/policy.json" --field --region "$region" --starts-per-block "${STARTS:-4}" \
  --jobs "$JOBS" --quiet --out "$OUT/report.json" > /dev/null
t2=$(date +%s)
"$K" render field --report "$OUT/report.json" --out "$OUT/map.png" > /dev/null
echo "whole field ($BLOCKS, ${GRID:-60x30}, aim ${AIM:-field}, gap action ${GAP:-0}, phi ${PHI:-10}, gamma ${GAMMA:-0.9}): phase2 $((t1 - t0)) s, evaluate $((t2 - t1)) s; $OUT/report.md, $OUT/map.png"
