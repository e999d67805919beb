#!/usr/bin/env bash
# The shipped team must beat the baseline on average over a handful of seeds, so that a
# regression in strategy fails CI. Usage: wins_on_average.sh LIBERO SEED...
# Environment (optional): MATCH_ARGS, more `libero match` options (another team, a shorter
# half); MIN_GOAL_DIFFERENCE, the total goal difference must exceed it (default 0).
set -euo pipefail
libero=$1
shift
read -r -a extra <<<"${MATCH_ARGS:-}"
min=${MIN_GOAL_DIFFERENCE:-0}
total=0
for seed in "$@"; do
  line=$("$libero" match --quiet --seed "$seed" "${extra[@]}" | head -1)   # "Libero 3 : 1 Baseline   (seed ...)"
  read -r own opp <<<"$(sed -E 's/.* ([0-9]+) : ([0-9]+) .*/\1 \2/' <<<"$line")"
  echo "seed $seed: $own : $opp"
  total=$((total + own - opp))
done
echo "goal difference over $# seeds: $total"
if [ "$total" -le "$min" ]; then
  echo "FAIL: the team does not beat the baseline by more than $min goals over $# seeds" >&2
  exit 1
fi
