#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Installs ponyx into a scratch prefix and builds examples/consumer against it
# with find_package(ponyx): the library is usable as a CMake package.
set -euo pipefail
build_dir=$1 src_dir=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$src_dir/examples/consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" -j 2 >/dev/null
out=$(LD_LIBRARY_PATH="$work/prefix/lib:${LD_LIBRARY_PATH:-}" "$work/build/consumer")
echo "consumer printed: $out"
[[ "$out" == "tangent 1.5857864376269049511983"* ]]
