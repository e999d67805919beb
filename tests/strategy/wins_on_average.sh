#!/usr/bin/env bash
# The shipped team must beat the baseline on average over a handful of seeds, so that a
# regression in strategy fails CI. Usage: wins_on_average.sh LIBERO SEED...
set -euo pipefail
libero=$1
shift
total=0
for seed in "$@"; do
  line=$("$libero" match --quiet --seed "$seed" | head -1)   # "Libero 3 : 1 Baseline   (seed ...)"
  read -r _ own _ opp _ <<<"$line"
  echo "seed $seed: $own : $opp"
  total=$((total + own - opp))
done
echo "goal difference over $# seeds: $total"
if [ "$total" -le 0 ]; then
  echo "FAIL: the shipped team does not beat the baseline on average" >&2
  exit 1
fi
