#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Sets up and builds ponyx, then runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
