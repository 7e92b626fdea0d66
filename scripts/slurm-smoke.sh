#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Smoke test of scripts/slurm-array.sh on a real Slurm: installs slurm-wlm and
# munge if missing (Debian 12, as root), starts a throw-away single-node
# cluster (private munged, slurmctld and slurmd under a temporary directory,
# on their own ports; stopped again at exit) unless `sinfo` already answers,
# in which case that cluster is used and left alone, then runs 2000 generated
# instances as a 4-task array plus merge job and compares OUTDIR/results.jsonl
# with one unsharded `ponyx batch`. Not part of the default CI/test suite: it
# installs packages and starts daemons. Needs build/ponyx (scripts/setup.sh).
# With an existing multi-node cluster, set TMPDIR to a shared file system.
# SLURM_SMOKE_TIMEOUT (seconds, default 300) bounds the wait for the jobs;
# SLURM_SMOKE_KEEP=1 keeps the temporary directory with all the logs.
set -euo pipefail
cd "$(dirname "$0")/.."
ponyx=$PWD/build/ponyx
[[ -x $ponyx ]] || { echo "slurm-smoke: $ponyx missing: run scripts/setup.sh first" >&2; exit 2; }
timeout=${SLURM_SMOKE_TIMEOUT:-300}  # seconds for the jobs to finish
keep=${SLURM_SMOKE_KEEP:-0}           # 1: keep the temporary directory (logs)

# 1. Packages.
packages=(slurm-wlm munge)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "slurm-smoke: installing ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/slurm-smoke.XXXXXX")
chmod 711 "$tmp"  # munged wants o+x on the directories above its socket
pids=()        # daemons this script started, stopped in reverse order at exit
jobs_ids=()    # jobs submitted, cancelled at exit if still there

dump_logs() {
  local f
  for f in "$tmp"/out/*.log "$tmp"/munged.out "$tmp"/slurmctld.log "$tmp"/slurmd.log \
           "$tmp"/slurmctld.out "$tmp"/slurmd.out; do
    [[ -f $f ]] || continue
    [[ $f == *.out && -f ${f%.out}.log ]] && continue  # the same lines (-D: stderr and log file)
    echo "===== $f" >&2
    tail -n 100 "$f" >&2
  done
}

cleanup() {
  local rc=$? i pid
  trap - EXIT INT TERM
  if ((rc != 0)); then
    echo "slurm-smoke: FAILED (exit $rc)" >&2
    dump_logs
  fi
  if ((${#jobs_ids[@]})); then
    scancel "${jobs_ids[@]}" 2>/dev/null || true
    for _ in $(seq 20); do  # let the steps end before their slurmd does
      [[ -z $(squeue -h -j "$(IFS=,; echo "${jobs_ids[*]}")" -t PD,R,CG -o %i 2>/dev/null) ]] && break
      sleep 0.5
    done
  fi
  for _ in $(seq 20); do  # until every slurmstepd (a socket each in the spool) is done
    [[ -n $(find "$tmp/spool" -maxdepth 1 -type s 2>/dev/null) ]] || break
    sleep 0.5
  done
  for ((i = ${#pids[@]} - 1; i >= 0; --i)); do
    pid=${pids[i]}
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
    kill -9 "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  if [[ $keep == 1 ]]; then echo "slurm-smoke: kept $tmp" >&2; else rm -rf "$tmp"; fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

port_in_use() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

# 2. A cluster: the one answering, else a throw-away one.
if sinfo -h >/dev/null 2>&1; then
  echo "slurm-smoke: using the running Slurm cluster ($(scontrol show config 2>/dev/null | awk '$1 == "ClusterName" { print $3 }'))"
else
  node=$(hostname -s)
  cpus=$(nproc)
  ctld_port='' slurmd_port=''
  for p in $(seq 16817 2 16899); do
    if ! port_in_use "$p" && ! port_in_use $((p + 1)); then ctld_port=$p slurmd_port=$((p + 1)); break; fi
  done
  [[ -n $ctld_port ]] || { echo "slurm-smoke: no free port pair in 16817..16900" >&2; exit 1; }
  mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool"
  chmod 711 "$tmp/munge"

  # munged with its own key and socket: the system's munge (if any) is untouched.
  if command -v mungekey >/dev/null; then
    mungekey --create --keyfile="$tmp/munge/munge.key"
  else
    dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
  fi
  chmod 600 "$tmp/munge/munge.key"
  socket=$tmp/munge/munge.socket
  munged --foreground --force --key-file="$tmp/munge/munge.key" --socket="$socket" \
    --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" \
    >"$tmp/munged.out" 2>&1 &
  pids+=($!)
  for _ in $(seq 50); do [[ -S $socket ]] && break; sleep 0.2; done
  munge -n -S "$socket" | unmunge -S "$socket" >/dev/null

  export SLURM_CONF=$tmp/slurm.conf
  cat >"$SLURM_CONF" <<EOF
ClusterName=ponyx-smoke
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
SwitchType=switch/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
MailProg=/bin/true
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=smoke Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
  slurmctld -D -i -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
  pids+=($!)
  slurmd -D -N "$node" -f "$SLURM_CONF" >"$tmp/slurmd.out" 2>&1 &
  pids+=($!)
  state=''
  for _ in $(seq 120); do
    state=$(sinfo -h -n "$node" -o %T 2>/dev/null || true)
    [[ $state == idle ]] && break
    sleep 0.5
  done
  [[ $state == idle ]] || { echo "slurm-smoke: node $node not idle after 60 s (state '$state')" >&2; exit 1; }
  echo "slurm-smoke: started a single-node cluster ($node, $cpus CPUs, ports $ctld_port/$slurmd_port)"
fi

# 3. The run: 4 shards + merge against one unsharded batch.
start=$SECONDS
"$ponyx" generate --family uniform --random 2000 --seed 5 >"$tmp/in.jsonl"
"$ponyx" batch --threads 1 "$tmp/in.jsonl" -o "$tmp/expected.jsonl"
submitted=$(PONYX=$ponyx bash scripts/slurm-array.sh "$tmp/in.jsonl" "$tmp/out" 4 --method auto "--algebraic" none)
echo "slurm-smoke: $submitted"
read -r array_id merge_id < <(sed -E 's/^array job ([0-9]+) .*merge job ([0-9]+):.*/\1 \2/' <<<"$submitted")
[[ $array_id =~ ^[0-9]+$ && $merge_id =~ ^[0-9]+$ ]] || { echo "slurm-smoke: no job ids in '$submitted'" >&2; exit 1; }
jobs_ids=("$array_id" "$merge_id")

active_states=PENDING,CONFIGURING,RUNNING,COMPLETING,SUSPENDED,REQUEUED,REQUEUE_HOLD,REQUEUE_FED,RESIZING,SIGNALING,STAGE_OUT
deadline=$((SECONDS + timeout))
while :; do
  if ! active=$(squeue -h -j "$array_id,$merge_id" -t "$active_states" -o '%i %T %r' 2>"$tmp/squeue.err"); then
    grep -qi 'invalid job id' "$tmp/squeue.err" || { cat "$tmp/squeue.err" >&2; exit 1; }
    active=''  # both jobs already purged from the controller
  fi
  [[ -z $active ]] && break
  if grep -q DependencyNeverSatisfied <<<"$active"; then
    echo "slurm-smoke: a shard failed, the merge job will never run:" >&2
    echo "$active" >&2
    exit 1
  fi
  ((SECONDS < deadline)) || { echo "slurm-smoke: jobs still queued after $timeout s:" >&2; echo "$active" >&2; exit 1; }
  sleep 1
done
jobs_ids=()
# Final states (while the controller still remembers the jobs: MinJobAge).
states=$(scontrol -o show job "$array_id" 2>/dev/null; scontrol -o show job "$merge_id" 2>/dev/null) || true
if grep -o 'JobState=[A-Z_]*' <<<"$states" | grep -vq 'JobState=COMPLETED'; then
  echo "slurm-smoke: a job did not complete:" >&2
  grep -o 'JobId=[0-9]* \|ArrayTaskId=[0-9]* \|JobState=[A-Z_]*' <<<"$states" | paste -sd ' ' >&2
  exit 1
fi
[[ -f $tmp/out/results.jsonl ]] || { echo "slurm-smoke: no $tmp/out/results.jsonl" >&2; exit 1; }
cmp "$tmp/out/results.jsonl" "$tmp/expected.jsonl"
echo "slurm-smoke: ok ($(awk 'END { print NR }' "$tmp/expected.jsonl") results, 4 shards + merge = one batch; jobs took $((SECONDS - start)) s)"
