#!/usr/bin/env bash
# The seed paper's Table III in kicklab: phase 2 learning at the 14 points, then the evaluation
# (successful parameter sets over 10 test kicks, learned and hand-coded success over 100 kicks), for
# the diving goalie and the standing one. Writes OUT/{policy,report}_{diving,standing}.{json,md}.
#   bash scripts/table3.sh [OUT]        (default out/table3)
# Environment: EPISODES (phase-2 episodes per goalie, default 15000), STAND (a phase-1 table; by
# default `kicklab phase1` is run into OUT/kick_stand.json), GOALIES (default "diving standing"),
# KICKLAB (the binary, default build/tools/kicklab), ANGLE_BOUND (K > 0: evaluate also reports the
# best single fixed angle's one-kick rate over K kicks per candidate angle, `evaluate --angle-bound`;
# default 0, off: K = 40 adds about 3 minutes per goalie), AIM (field | goal: phase2 --aim, default
# field, the paper's), GAP (1: phase2 --gap-action, the hand-coded gap kick as one more action;
# default 0, the paper's actions), PHI (phase2 --phi, Eq. 4's reward per metre of |ballY|, default
# 10, the paper's), CONFIRM (N > 0: phase2 --confirm N, a Monte Carlo check of each block's greedy
# choice after training; default 0, off).
set -euo pipefail
cd "$(dirname "$0")/.."
learner=(--phi "${PHI:-10}" --confirm "${CONFIRM:-0}")
[ "${GAP:-0}" = 1 ] && learner+=(--gap-action)
K=${KICKLAB:-build/tools/kicklab}
[ -x "$K" ] || bash scripts/setup.sh
OUT=${1:-out/table3}
EPISODES=${EPISODES:-15000}
STAND=${STAND:-$OUT/kick_stand.json}
mkdir -p "$OUT"
[ -f "$STAND" ] || "$K" phase1 --out "$STAND"
for g in ${GOALIES:-diving standing}; do
  t0=$(date +%s)
  # the sample-average rate and optimism over the goal mouth: see README, "The MDP, as built"
  "$K" phase2 --stand "$STAND" --blocks table3 --episodes "$EPISODES" --goalie "$g" \
    --aim "${AIM:-field}" "${learner[@]}" --alpha visits --start-mouth-q 110.5 --quiet --out "$OUT/policy_$g.json"
  t1=$(date +%s)
  "$K" evaluate --policy "$OUT/policy_$g.json" --table3 --angle-bound "${ANGLE_BOUND:-0}" --quiet \
    --out "$OUT/report_$g.json" > /dev/null
  t2=$(date +%s)
  echo "table3 ($g goalie): phase2 $((t1 - t0)) s, evaluate $((t2 - t1)) s; $OUT/report_$g.md"
done
