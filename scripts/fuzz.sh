#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Builds the libFuzzer harnesses and the CLI with clang-14 (+ASan/UBSan) in
# build-fuzz and runs each harness for SECONDS (default 60) on its corpus in
# tests/fuzz/corpus (parse: instance bytes; solve: small instances; batch:
# JSON Lines bytes), then the command-line fuzzer scripts/fuzz_cli.py on the
# sanitized CLI for SECONDS. Crashes, leaks and hangs are written to
# build-fuzz/artifacts/; every one found becomes a regression test.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
packages=(clang-14 libfuzzer-14-dev)
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
    { apt-get update -qq && apt-get install -y -qq "${packages[@]}" >/dev/null; break; }
done
bash scripts/setup.sh >/dev/null  # the other dependencies
CXX=clang++-14 CC=clang-14 cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPONYX_FUZZ=ON -DPONYX_BUILD_TESTS=OFF -DPONYX_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target fuzz_parse fuzz_solve fuzz_batch ponyx_cli
mkdir -p build-fuzz/artifacts
status=0
for name in parse solve batch; do
  work=build-fuzz/corpus-$name
  mkdir -p "$work"
  echo "fuzz_$name: ${seconds}s"
  ./build-fuzz/tests/fuzz/fuzz_$name "$work" "tests/fuzz/corpus/$name" \
    -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 -max_len=4096 \
    -artifact_prefix=build-fuzz/artifacts/$name- -print_final_stats=1 2>&1 | tail -n 12 || status=1
done
echo "fuzz_cli: ${seconds}s"
python3 scripts/fuzz_cli.py build-fuzz/ponyx "$seconds" 1 build-fuzz/artifacts || status=1
exit $status
