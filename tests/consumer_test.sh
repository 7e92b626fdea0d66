#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Installs ponyx into a scratch (non-system) prefix, then checks what a user
# of the installed copy relies on:
#  - the installed `ponyx` runs from that prefix without LD_LIBRARY_PATH;
#  - examples/consumer builds with find_package(ponyx) (CMake) and runs;
#  - the same program builds with pkg-config (ponyx.pc) and runs;
#  - the Python module (when built) imports from the prefix and solves.
set -euo pipefail
build_dir=$1 src_dir=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
unset LD_LIBRARY_PATH  # the RPATHs must do
libdir=$(find "$work/prefix" -name 'libponyx.so*' -printf '%h\n' | head -1)
libdir=${libdir#"$work/prefix/"}
[[ -n "$libdir" ]] || { echo "no libponyx under $work/prefix"; exit 1; }

cli=$("$work/prefix/bin/ponyx" solve "$src_dir/data/instances/example-4-2.json" --algebraic none)
echo "installed ponyx printed: ${cli:0:80}..."
[[ "$cli" == *'"case": "tangent"'* ]]

cmake -S "$src_dir/examples/consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" -j 2 >/dev/null
out=$("$work/build/consumer")
echo "CMake consumer printed: $out"
[[ "$out" == "tangent 1.5857864376269049511983"* ]]

export PKG_CONFIG_PATH="$work/prefix/$libdir/pkgconfig"
pkg-config --exists ponyx
# shellcheck disable=SC2046
${CXX:-c++} -std=c++17 "$src_dir/examples/consumer/main.cpp" -o "$work/pc-consumer" \
  $(pkg-config --cflags --libs ponyx) -Wl,-rpath,"$work/prefix/$libdir"
out=$("$work/pc-consumer")
echo "pkg-config consumer printed: $out (ponyx $(pkg-config --modversion ponyx))"
[[ "$out" == "tangent 1.5857864376269049511983"* ]]

py_init=$(find "$work/prefix" -path '*/ponyx/__init__.py' | head -1)
if [[ -n "$py_init" ]]; then
  site=$(dirname "$(dirname "$py_init")")
  out=$(cd "$work" && PYTHONPATH="$site" "${PYTHON:-/usr/bin/python3}" -c \
        "import ponyx; print(ponyx.__file__); print(ponyx.solve('$src_dir/data/instances/example-4-2.json').delivery_time)")
  echo "installed Python module printed: $out"
  [[ "$out" == "$site/ponyx/__init__.py"*"[1.58578643762690495119831, 1.58578643762690495119832]" ]]
fi
