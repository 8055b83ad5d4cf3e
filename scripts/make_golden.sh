#!/usr/bin/env bash
# Regenerates the golden tables in tests/data/golden/ that CI regresses (tests/tools/regress_test.cpp).
# Review the diff of their payloads like code: a change means the physics moved results.
set -euo pipefail
cd "$(dirname "$0")/.."
K=build/tools/kicklab
D=tests/data/golden
mkdir -p "$D"
rm -f "$D"/policy.*.qtab
"$K" phase1 --iterations 2 --kicks 2 --final-kicks 4 --seed 7 --jobs 2 --quiet --out "$D/kick_stand.json"
"$K" phase2 --stand "$D/kick_stand.json" --blocks "12,0;12,2" --episodes 8 --batch 4 \
  --goalie standing --eval-kicks 4 --seed 7 --jobs 2 --quiet --out "$D/policy.json"
