#!/usr/bin/env bash
# issue 12's figures: kicklab replays the real server's kicks (the `ut` kick at its 100 placements,
# `best` at its 20, the nominal / weak / strong traces) and the goalie dive, and prints every
# figure beside the server's (rcssserver3d 0.7.3 measurements in tests/data/reference/).
#   bash scripts/fidelity.sh            (about a minute on 2 cores)
# Environment: KICKLAB (the binary, default build/tools/kicklab), JOBS (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."
K=${KICKLAB:-build/tools/kicklab}
[ -x "$K" ] || bash scripts/setup.sh
"$K" fidelity --reference tests/data/reference --jobs "${JOBS:-2}"
