#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Runs `ponyx batch` over a JSON Lines file as a Slurm job array, one shard
# per array task, then merges the shards back in input order with
# `ponyx merge` in a job that waits for them all (docs/cli.md "merge").
#
#   scripts/slurm-array.sh INSTANCES.jsonl OUTDIR TASKS [batch options...]
#
# e.g. scripts/slurm-array.sh sweep.jsonl runs/sweep 64 --method two-robot
# writes OUTDIR/shard-I.jsonl (I = 0..TASKS-1) and OUTDIR/results.jsonl,
# which is what one `ponyx batch [options] INSTANCES.jsonl` writes. Prints
# the two job ids. PONYX (default: the ponyx on PATH, else build/ponyx),
# SBATCH_OPTIONS (extra sbatch options, e.g. "--partition=short --time=1:00:00")
# and THREADS (per task, default 1: the array gives the parallelism; it is
# also the --cpus-per-task asked for) adjust it. OUTDIR must be on a file
# system every node sees.
set -euo pipefail
if (($# < 3)); then
  echo "usage: $0 INSTANCES.jsonl OUTDIR TASKS [ponyx batch options...]" >&2
  exit 2
fi
input=$(realpath "$1") out=$2 tasks=$3
shift 3
[[ -f $input ]] || { echo "$0: cannot read $input" >&2; exit 2; }
[[ $tasks =~ ^[1-9][0-9]{0,5}$ ]] || { echo "$0: TASKS must be 1..999999, got '$tasks'" >&2; exit 2; }
ponyx=${PONYX:-$(command -v ponyx || echo "$(dirname "$0")/../build/ponyx")}
ponyx=$(realpath "$ponyx")
threads=${THREADS:-1}
[[ $threads =~ ^[1-9][0-9]{0,3}$ ]] || { echo "$0: THREADS must be 1..9999, got '$threads'" >&2; exit 2; }
# Single-quoted for the job's /bin/sh, a ' inside written as '\''.
quote() {
  local a q=""
  for a in "$@"; do q+="'${a//\'/\'\\\'\'}' "; done
  printf '%s' "${q% }"
}
mkdir -p "$out"
out=$(realpath "$out")
lines=$(awk 'END { print NR }' "$input")  # as batch counts: a last line without a newline too
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_OPTIONS:-} --job-name=ponyx-batch --array="0-$((tasks - 1))" \
  --cpus-per-task="$threads" --output="$out/shard-%a.log" \
  --wrap="exec $(quote "$ponyx") batch --shard \$SLURM_ARRAY_TASK_ID/$tasks --threads $threads $(quote "$@") $(quote "$input") -o $(quote "$out/shard-")\$SLURM_ARRAY_TASK_ID.jsonl")
shards=()
for ((i = 0; i < tasks; ++i)); do shards+=("$out/shard-$i.jsonl"); done
files=$(quote "${shards[@]}")
# (a failed shard cancels the merge instead of leaving it queued forever)
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_OPTIONS:-} --job-name=ponyx-merge --dependency="afterok:${array%%;*}" \
  --kill-on-invalid-dep=yes --output="$out/merge.log" \
  --wrap="exec $(quote "$ponyx") merge --lines $lines $files -o $(quote "$out/results.jsonl")")
echo "array job ${array%%;*} ($tasks tasks), merge job ${merge%%;*}: $out/results.jsonl"
