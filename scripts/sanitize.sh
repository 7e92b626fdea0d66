#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Builds everything with AddressSanitizer + UndefinedBehaviorSanitizer in
# build-asan and runs the whole test suite there.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null  # dependencies (and the normal build)
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPONYX_SANITIZE=address,undefined -DPONYX_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j "$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-asan --output-on-failure -j "$(nproc)"
