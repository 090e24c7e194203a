#!/usr/bin/env bash
# The issue-4 benchmarks on the thesis-size shuttle (941,159 points): scan-line
# phases for 1 and 2 threads with a 16-core model, memory, k-d tree culling
# at zoom 1..256, and the approximate preview. Builds scanline-bench with the
# `benchmark` preset (-O3 -g) and writes Testing/Benchmarks/{Phases,Memory,
# Culling,Preview}.md. Not a test: timings never decide pass or fail.
# Usage: Testing/Benchmarks/kdtree.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-7}
cmake --preset benchmark >/dev/null
cmake --build --preset benchmark --target scanline-bench
bench=build/benchmark/bin/scanline-bench
out=Testing/Benchmarks
machine="$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
run() { # file mode args...
  local file=$1
  shift
  {
    "$bench" "$@"
    echo
    echo "Machine: $machine. Script: \`Testing/Benchmarks/kdtree.sh $runs\`."
  } >"$out/$file"
  cat "$out/$file"
}
run Phases.md phases --runs "$runs" --size 500 --zoom 3.58
run Memory.md memory --size 500
run Culling.md culling --runs "$((runs + 4))" --size 500
run Preview.md preview --runs "$runs" --size 500

# Instruction counts (callgrind) inside slv::Renderer::render: they repeat
# from run to run, so they show the tree's overhead at zoom 1 without noise.
# One thread, a smaller shuttle (scale 0.3) and 200x200 pixels keep it short.
cli=build/benchmark/bin/scanline-render
cmake --build --preset benchmark --target scanline-render
count() { # args... -> instructions collected
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" valgrind --tool=callgrind \
    --callgrind-out-file=/dev/null "--toggle-collect=slv::Renderer::render*" \
    "$cli" --demo shuttle --demo-scale 0.3 --size 200x200 --threads 1 -o /tmp/scanline-cg.png "$@" \
    2>&1 | sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
{
  echo "# Instructions per frame with and without the k-d tree (callgrind)"
  echo
  echo "Made by \`Testing/Benchmarks/kdtree.sh $runs\` on $(date -u '+%Y-%m-%d %H:%M UTC'): instructions"
  echo "collected inside \`slv::Renderer::render\` (transform, traversal, Y-buckets, scan-lines) by"
  echo "\`valgrind --tool=callgrind --toggle-collect='slv::Renderer::render*'\` running"
  echo "\`scanline-render --demo shuttle --demo-scale 0.3 --size 200x200 --threads 1\`."
  echo
  echo "| view | without tree | with tree (\`--kdtree\`) | ratio |"
  echo "|---|---|---|---|"
  for view in "--zoom 1" "--zoom 256" "--zoom 16 --crop -0.1,0.1,-0.1,0.1,-0.1,0.1"; do
    # shellcheck disable=SC2086
    a=$(count $view) b=$(count $view --kdtree)
    echo "| \`$view\` | $a | $b | $(awk -v a="$a" -v b="$b" 'BEGIN {printf "%.4f", a / b}') |"
  done
} >"$out/Callgrind.md"
cat "$out/Callgrind.md"
