#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Sets up and builds ponyx, then solves the bundled paper Example 4.2.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
./build/ponyx solve data/instances/example-4-2.json
