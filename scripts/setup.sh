#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Installs what ponyx needs from Debian 12 packages (only what is missing),
# then configures and builds it in ./build. Run as root (or with sudo) on a
# fresh machine; later runs are incremental and install nothing.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ make cmake libcgal-dev libgmp-dev libmpfr-dev libmpfi-dev libflint-dev libboost-dev libboost-graph-dev
          nlohmann-json3-dev libcli11-dev libgtest-dev libnlopt-cxx-dev libbenchmark-dev libtinyxml2-dev libeigen3-dev
          pkgconf python3 python3-jsonschema
          libcpp-httplib-dev pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
          jupyter-nbconvert python3-ipykernel parallel
          chromium python3-websocket librsvg2-bin python3-cvxopt)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPONYX_WERROR="${PONYX_WERROR:-OFF}" >/dev/null
cmake --build build -j "$(nproc)"
