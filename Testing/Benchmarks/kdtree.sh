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
run Culling.md culling --runs "$runs" --size 500
run Preview.md preview --runs "$runs" --size 500
