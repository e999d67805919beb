#!/usr/bin/env bash
# A team must score against the baseline in short matches: at least MIN_GOALS goals in total
# over the seeds, and no more conceded than scored. Cheaper than a full match; it catches a team
# that stopped attacking (e.g. a state machine stuck in one state).
# Usage: scores_against_baseline.sh LIBERO TEAM_FILE HALF_SECONDS MIN_GOALS SEED...
set -euo pipefail
libero=$1 team=$2 half=$3 min_goals=$4
shift 4
scored=0 conceded=0
for seed in "$@"; do
  line=$("$libero" match --quiet --no-watch --seed "$seed" --half "$half" --home "$team" | head -1)
  read -r _ own _ opp _ <<<"$line"   # "LiberoFsm 3 : 1 Baseline   (seed ...)"
  echo "seed $seed: $own : $opp"
  scored=$((scored + own)) conceded=$((conceded + opp))
done
echo "over $# seeds of ${half} s halves: scored $scored, conceded $conceded"
if [ "$scored" -lt "$min_goals" ] || [ "$scored" -lt "$conceded" ]; then
  echo "FAIL: $team must score at least $min_goals and no fewer than it concedes" >&2
  exit 1
fi
