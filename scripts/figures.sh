#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Regenerates the paper's figures: data/paper/NAME.json -> docs/figures/NAME.svg
# (and NAME.png when rsvg-convert is installed), as listed in
# data/paper/figures.txt, plus the gallery docs/figures/README.md.
# Usage: bash scripts/figures.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
ponyx="$build/ponyx"
[ -x "$ponyx" ] || { echo "figures.sh: build first (bash scripts/setup.sh)" >&2; exit 2; }
trim() { local s="$1"; s="${s#"${s%%[![:space:]]*}"}"; printf '%s' "${s%"${s##*[![:space:]]}"}"; }
out=docs/figures
mkdir -p "$out"
gallery="$out/README.md"
{
  echo "# Gallery: the paper's figures, regenerated"
  echo
  echo "Made by \`bash scripts/figures.sh\` from the instances in \`data/paper/\` (list: \`data/paper/figures.txt\`)."
  echo "Each picture is \`ponyx plot\` of the instance: S, D, the robots with their speeds, for two robots the"
  echo "boundary of F (Apollonius circle or Cartesian oval) and in the tangent case the ellipse with foci K and D,"
  echo "the trajectories, the handover points with their times, and the certified delivery time in the caption."
  echo
} > "$gallery"
while IFS="|" read -r name method extra title; do
  name=$(trim "$name"); method=$(trim "$method"); extra=$(trim "$extra"); title=$(trim "$title")
  case "$name" in ''|'#'*) continue ;; esac
  # shellcheck disable=SC2086
  "$ponyx" plot "data/paper/$name.json" -o "$out/$name.svg" --method "$method" $extra --title "$title" 2>/dev/null || { echo "figures.sh: $name failed" >&2; exit 1; }
  if command -v rsvg-convert >/dev/null; then rsvg-convert "$out/$name.svg" -o "$out/$name.png"; fi
  printf '## %s\n\n![%s](%s.svg)\n\n' "$title" "$name" "$name" >> "$gallery"
done < data/paper/figures.txt
echo "figures.sh: wrote $out/*.svg and $gallery"
