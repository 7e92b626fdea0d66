#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Regenerates the paper's figures in the paper style: data/paper/NAME.json ->
# docs/figures/NAME.svg and NAME.tikz (and NAME.png, NAME.pdf when rsvg-convert
# is installed), as listed in data/paper/figures.txt, plus the gallery
# docs/figures/README.md.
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
  echo "Each picture is \`ponyx plot\` of the instance in the paper style (240 pt wide, 9 pt text: print it at"
  echo "its size or a little below): S, D, the robots (one colour and one dash pattern each), for two robots the"
  echo "boundary of F (Apollonius circle or Cartesian oval), in the tangent case the ellipse with foci K and D, and"
  echo "the paper's construction (K, L, C, R, β, α; for a slow robot off S the circle (K, v|LS|), Q, C_β and the"
  echo "similitude through S); the trajectories, the handover points M, and the certified delivery time, rounded"
  echo "for display. Thin lines are a second schedule (\`--compare\`). Each figure is here as SVG, PNG, PDF and"
  echo "TikZ (\`NAME.tikz\`, for \\input in LaTeX with \\usetikzlibrary{arrows.meta})."
  echo
} > "$gallery"
while IFS="|" read -r name method extra title; do
  name=$(trim "$name"); method=$(trim "$method"); extra=$(trim "$extra"); title=$(trim "$title")
  case "$name" in ''|'#'*) continue ;; esac
  # shellcheck disable=SC2086
  "$ponyx" plot "data/paper/$name.json" -o "$out/$name.svg" --method "$method" $extra 2>/dev/null || { echo "figures.sh: $name failed" >&2; exit 1; }
  # shellcheck disable=SC2086
  "$ponyx" plot "data/paper/$name.json" -o "$out/$name.tikz" --method "$method" $extra 2>/dev/null || { echo "figures.sh: $name failed" >&2; exit 1; }
  if command -v rsvg-convert >/dev/null; then
    rsvg-convert -z 2 "$out/$name.svg" -o "$out/$name.png"
    rsvg-convert -f pdf "$out/$name.svg" -o "$out/$name.pdf"
  fi
  cmd="ponyx plot data/paper/$name.json --method $method${extra:+ $extra}"
  printf '## %s\n\n`%s`\n\n![%s](%s.svg)\n\n' "$title" "$cmd" "$name" "$name" >> "$gallery"
done < data/paper/figures.txt
echo "figures.sh: wrote $out/*.svg and $gallery"
