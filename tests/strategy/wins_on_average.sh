#!/usr/bin/env bash
# The shipped team must beat the baseline by a margin on average over a handful of seeds, so that
# a regression in strategy fails CI. Usage: wins_on_average.sh LIBERO MIN_TOTAL SEED...
# MIN_TOTAL is the smallest accepted goal difference summed over the seeds (CMakeLists.txt says
# how it was chosen).
set -euo pipefail
libero=$1
min_total=$2
shift 2
total=0
for seed in "$@"; do
  line=$("$libero" match --quiet --seed "$seed" | head -1)   # "Libero 3 : 1 Baseline   (seed ...)"
  read -r _ own _ opp _ <<<"$line"
  echo "seed $seed: $own : $opp"
  total=$((total + own - opp))
done
echo "goal difference over $# seeds: $total (at least $min_total required)"
if [ "$total" -lt "$min_total" ]; then
  echo "FAIL: the shipped team beats the baseline by less than $min_total goals over $# seeds" >&2
  exit 1
fi
