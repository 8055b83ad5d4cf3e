#!/usr/bin/env bash
# The main job, small but real: set up, phase 1 → kick_stand.json, phase 2 → policy.json,
# Table III at one point → report.json/report.md, and PNG pictures of a kick and the policy.
# Output goes to out/ (or the folder given as $1).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/tools/kicklab ] || bash scripts/setup.sh
K=build/tools/kicklab
OUT=${1:-out}
mkdir -p "$OUT"
"$K" phase1 --iterations 8 --kicks 4 --final-kicks 20 --out "$OUT/kick_stand.json"
"$K" phase2 --stand "$OUT/kick_stand.json" --blocks "12,0;12,2" --episodes 64 --alpha 0.5 \
  --out "$OUT/policy.json"
"$K" evaluate --policy "$OUT/policy.json" --table3 --points "12,0" --set-kicks 2 \
  --test-kicks 10 --out "$OUT/report.json"
"$K" render kick --ball 12,0 --goalie diving --camera side --out "$OUT/kick.png"
"$K" render policy --policy "$OUT/policy.json" --out "$OUT/policy.png"
"$K" render phase1 --trace "$OUT/kick_stand_trace.csv" --out "$OUT/phase1.png"
echo "demo: wrote $OUT/kick_stand.json, $OUT/policy.json, $OUT/report.md, $OUT/kick.png, $OUT/policy.png, $OUT/phase1.png"
