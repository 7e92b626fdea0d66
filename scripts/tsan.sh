#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# ThreadSanitizer run of the parallel batch mode and of the exact method's
# workers (not part of CI: ~5 min to build): test_batch (1, 2 and 3
# threads, many chunks), then `ponyx batch` on 3 threads over 20 000
# generated instances, compared with one thread, then `ponyx solve --method
# exact` of the 12-robot relay family on 3 threads, compared with one.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null  # dependencies (and the normal build)
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPONYX_SANITIZE=thread \
  -DPONYX_BUILD_BENCH=OFF >/dev/null
cmake --build build-tsan -j "$(nproc)" --target test_batch ponyx_cli
export TSAN_OPTIONS=halt_on_error=1
./build-tsan/tests/test_batch
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
./build/ponyx generate --random 20000 --seed 5 > "$tmp/in.jsonl"
./build-tsan/ponyx batch --method two-robot --threads 3 < "$tmp/in.jsonl" > "$tmp/three.jsonl"
./build/ponyx batch --method two-robot --threads 1 < "$tmp/in.jsonl" > "$tmp/one.jsonl"
cmp "$tmp/one.jsonl" "$tmp/three.jsonl"
relay=data/paper/online/relay-family-n12.json
./build-tsan/ponyx solve "$relay" --method exact --algebraic none --threads 3 > "$tmp/exact-three.json"
./build/ponyx solve "$relay" --method exact --algebraic none --threads 1 > "$tmp/exact-one.json"
cmp "$tmp/exact-one.json" "$tmp/exact-three.json"
echo "tsan: clean; 3 threads = 1 thread on 20000 lines and on the exact relay family"
