#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# A larger validation run (not part of the test suite): every float solver on
# every family, N instances each (default 1000), reports in validation/reports/.
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-1000}
bash scripts/setup.sh >/dev/null
mkdir -p validation/reports
for family in uniform fast-solo-boundary slow-solo-boundary tangency v-near-1 v-large \
              large-offset tiny-scale near-coincident near-line; do
  for solver in float-closed-form float-sampling float-nlopt; do
    ./build/ponyx validate --solver "$solver" --random "$n" --seed 1 --family "$family" \
      --output "validation/reports/$family-$solver"
  done
done
