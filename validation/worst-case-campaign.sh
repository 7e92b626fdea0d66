#!/usr/bin/env bash
# The worst-case campaign behind docs/math.md §5.2 and validation/theorem-4-4.md:
# for n = 3..8, every search algorithm of `ponyx worst-case` from random
# starts, and multistart from the relay family, each with the same budget.
# Usage: validation/worst-case-campaign.sh PONYX OUTDIR [TRIALS] [EVALUATIONS]
# Writes OUTDIR/n<N>-<algorithm>-<start>.json (the worst-case output).
set -euo pipefail
ponyx=${1:?usage: worst-case-campaign.sh PONYX OUTDIR [TRIALS] [EVALUATIONS]}
out=${2:?usage: worst-case-campaign.sh PONYX OUTDIR [TRIALS] [EVALUATIONS]}
trials=${3:-5}
evaluations=${4:-2000}
mkdir -p "$out"
for n in 3 4 5 6 7 8; do
  for run in multistart:random crs2:random isres:random mlsl:random multistart:relay-family; do
    alg=${run%%:*} start=${run#*:}
    f="$out/n$n-$alg-$start.json"
    [[ -s $f ]] && continue
    /usr/bin/time -f "n=$n $alg $start: %e s" \
      "$ponyx" worst-case --robots "$n" --algorithm "$alg" --start "$start" \
      --trials "$trials" --evaluations "$evaluations" --seed 1 > "$f.tmp"
    mv "$f.tmp" "$f"
  done
done
