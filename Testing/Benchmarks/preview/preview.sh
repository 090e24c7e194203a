#!/usr/bin/env bash
# The k-d tree's approximate preview at each depth against the exact render
# (thesis 3.4.3), on the thesis-size shuttle at 500x500.
# Builds scanline-bench with the `benchmark` preset (-O3 -g) and writes
# Testing/Benchmarks/preview/Preview.md. Not a test: timings never decide pass or fail.
# Usage: Testing/Benchmarks/preview/preview.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/../../.."
source Testing/Benchmarks/common/provenance.sh
runs=${1:-7}
bench_build scanline-bench
out=Testing/Benchmarks/preview/Preview.md
export SCANLINE_BENCH_COMMIT=$(product_commit)
{
  "$(bench_bin)/scanline-bench" preview --runs "$runs" --size 500
  echo
  provenance "Testing/Benchmarks/preview/preview.sh $runs"
} >"$out.tmp"
mv "$out.tmp" "$out"
cat "$out"
