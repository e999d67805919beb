#!/usr/bin/env bash
# A team must beat the baseline by a margin over a handful of seeds, so that a regression in
# strategy fails CI. Usage: wins_on_average.sh LIBERO MIN_TOTAL SEED...
# MIN_TOTAL is the smallest accepted goal difference summed over the seeds (CMakeLists.txt says
# how each was chosen). MATCH_ARGS (optional) adds `libero match` options: another home team, a
# shorter half.
set -euo pipefail
libero=$1
min_total=$2
shift 2
read -r -a extra <<<"${MATCH_ARGS:-}"
total=0
for seed in "$@"; do
  line=$("$libero" match --quiet --no-watch --seed "$seed" "${extra[@]}" | head -1)   # "Libero 3 : 1 Baseline   (seed ...)"
  read -r own opp <<<"$(sed -E 's/.* ([0-9]+) : ([0-9]+) .*/\1 \2/' <<<"$line")"
  echo "seed $seed: $own : $opp"
  total=$((total + own - opp))
done
echo "goal difference over $# seeds: $total (at least $min_total required)"
if [ "$total" -lt "$min_total" ]; then
  echo "FAIL: the team beats the baseline by less than $min_total goals over $# seeds" >&2
  exit 1
fi
