#!/usr/bin/env bash
# Instructions per frame with and without the k-d tree (callgrind): counts
# inside slv::Renderer::render repeat exactly from run to run, so they show
# the tree's overhead at zoom 1 and its gain when zoomed or cropped without
# timing noise, even on a busy machine. One thread, a smaller shuttle (scale
# 0.3) and 200x200 pixels keep it short. Builds scanline-render with the
# `benchmark` preset (-O3 -g) and writes Testing/Benchmarks/callgrind/Callgrind.md.
# Usage: Testing/Benchmarks/callgrind/callgrind.sh
set -euo pipefail
cd "$(dirname "$0")/../../.."
source Testing/Benchmarks/common/provenance.sh
command -v valgrind >/dev/null || { echo "callgrind.sh: needs valgrind" >&2; exit 2; }
bench_build scanline-render
cli=$(bench_bin)/scanline-render
out=Testing/Benchmarks/callgrind/Callgrind.md
png=$(mktemp --suffix .png)
trap 'rm -f "$png"' EXIT
count() { # args... -> instructions collected
  x valgrind --tool=callgrind --callgrind-out-file=/dev/null \
    "--toggle-collect=slv::Renderer::render*" \
    "$cli" --demo shuttle --demo-scale 0.3 --size 200x200 --threads 1 -o "$png" "$@" 2>&1 |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
{
  echo "# Instructions per frame with and without the k-d tree (callgrind)"
  echo
  echo "Instructions collected inside \`slv::Renderer::render\` (transform, traversal, Y-buckets,"
  echo "scan-lines) by \`valgrind --tool=callgrind --toggle-collect='slv::Renderer::render*'\`"
  echo "running \`scanline-render --demo shuttle --demo-scale 0.3 --size 200x200 --threads 1\`."
  echo "Ratio: without / with the tree (above 1: the tree saves work). The counts follow the"
  echo "fragments (pixel-face crossings, from \`--stats\`) and the integration method that ran:"
  echo
  for view in "--zoom 1" "--zoom 256"; do
    # shellcheck disable=SC2086
    line=$(x "$cli" --demo shuttle --demo-scale 0.3 --size 200x200 --threads 1 -o "$png" --stats $view)
    f=$(grep -o '"fragments":[0-9]*' <<<"$line" | cut -d: -f2)
    i=$(grep -o '"integration":"[^"]*"' <<<"$line" | cut -d'"' -f4)
    echo "- \`$view\`: $f fragments, $i integration"
  done
  echo
  echo "| view | without tree | with tree (\`--kdtree\`) | ratio |"
  echo "|---|---|---|---|"
  for view in "--zoom 1" "--zoom 256" "--zoom 16 --crop -0.1,0.1,-0.1,0.1,-0.1,0.1"; do
    # shellcheck disable=SC2086
    a=$(count $view) b=$(count $view --kdtree)
    [ -n "$a" ] && [ -n "$b" ] || { echo "callgrind.sh: no count for $view" >&2; exit 1; }
    echo "| \`$view\` | $a | $b | $(awk -v a="$a" -v b="$b" 'BEGIN {printf "%.4f", a / b}') |"
  done
  echo
  provenance "Testing/Benchmarks/callgrind/callgrind.sh"
} >"$out.tmp"
mv "$out.tmp" "$out"
cat "$out"
