#!/usr/bin/env bash
# The worst-case campaign behind docs/math.md §5.2 and the section "Theorem
# 4.4 revisited" of validation/paper-claims.md: for n = 3..8, every search
# algorithm of `ponyx worst-case` from random starts, and multistart from
# the relay family, seed 1.
# Usage: validation/worst-case-campaign.sh PONYX OUTDIR [TRIALS] [EVALUATIONS]
# Writes OUTDIR/n<N>-<algorithm>-<start>.json (the worst-case output) and
# skips the runs whose file exists. Random starts get TRIALS x EVALUATIONS
# (default 5 x 2000); relay-family starts get 5 x 2000 up to n = 4, 2 x 300
# for n = 5, 6 and 1 x 100 beyond, as the exact method needs up to seconds
# per collinear instance there. Standard error has each run's time: keep it
# (2> CAMPAIGN.log) for worst-case-report.py --log.
set -euo pipefail
ponyx=${1:?usage: worst-case-campaign.sh PONYX OUTDIR [TRIALS] [EVALUATIONS]}
out=${2:?usage: worst-case-campaign.sh PONYX OUTDIR [TRIALS] [EVALUATIONS]}
trials=${3:-5}
evaluations=${4:-2000}
mkdir -p "$out"
for n in 3 4 5 6 7 8; do
  for run in multistart:random crs2:random isres:random mlsl:random multistart:relay-family; do
    alg=${run%%:*} start=${run#*:}
    t=$trials e=$evaluations
    if [[ $start == relay-family && ( $n -eq 5 || $n -eq 6 ) ]]; then t=2 e=300; fi
    if [[ $start == relay-family && $n -gt 6 ]]; then t=1 e=100; fi
    f="$out/n$n-$alg-$start.json"
    [[ -s $f ]] && continue
    /usr/bin/time -f "n=$n $alg $start: %e s" \
      "$ponyx" worst-case --robots "$n" --algorithm "$alg" --start "$start" \
      --trials "$t" --evaluations "$e" --seed 1 > "$f.tmp"
    mv "$f.tmp" "$f"
  done
done
# A deep run: CRS2 from random starts for n = 3 with 10 x 10000 evaluations
# (seed 7), to see where a global method ends without the family's help.
f="$out/n3-crs2-random-deep.json"
if [[ ! -s $f ]]; then
  /usr/bin/time -f "n=3 crs2 random (deep): %e s" \
    "$ponyx" worst-case --robots 3 --algorithm crs2 --trials 10 --evaluations 10000 --seed 7 > "$f.tmp"
  mv "$f.tmp" "$f"
fi
