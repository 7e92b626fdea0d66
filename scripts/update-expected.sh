#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Rewrites data/expected/NAME.json as `ponyx solve data/instances/NAME.json`
# prints it, after an intended change of output (review the diff: the tests
# compare these files byte for byte).
set -euo pipefail
cd "$(dirname "$0")/.."
ponyx=${PONYX:-build/ponyx}
for f in data/instances/*.json; do
  "$ponyx" solve "$f" > "data/expected/$(basename "$f")"
done
git --no-pager diff --stat -- data/expected || true
