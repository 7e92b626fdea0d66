#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# The GNU parallel recipe of docs/cli.md ("Beyond one machine"), run as
# written: shards by `parallel`, `ponyx merge`, and the result must be
# byte for byte one unsharded `ponyx batch`.
#   tests/parallel_recipe.sh PONYX TMPDIR
set -euo pipefail
ponyx=$1 tmp=$2
rm -rf "$tmp" && mkdir -p "$tmp" && cd "$tmp"
"$ponyx" generate --family uniform --random 3000 --seed 11 > sweep.jsonl
printf '{"source": [0, 0]}\n\n' >> sweep.jsonl  # error lines merge too
"$ponyx" generate --family uniform --random 500 --seed 12 >> sweep.jsonl
"$ponyx" batch --threads 1 sweep.jsonl -o expected.jsonl

# --- the recipe ---------------------------------------------------------
N=4
parallel -j 2 "$ponyx" batch --threads 1 --shard {}/$N sweep.jsonl -o shard-{}.jsonl ::: $(seq 0 $((N - 1)))
"$ponyx" merge --lines "$(awk 'END { print NR }' sweep.jsonl)" shard-*.jsonl -o results.jsonl
# -------------------------------------------------------------------------

cmp results.jsonl expected.jsonl
# the pipe form: shards on standard output, merged from process substitutions
"$ponyx" merge <("$ponyx" batch --threads 1 --shard 1/2 sweep.jsonl) \
               <("$ponyx" batch --threads 1 --shard 0/2 sweep.jsonl) | cmp - expected.jsonl
echo "parallel recipe: $(wc -l < results.jsonl) lines, identical to one batch"
