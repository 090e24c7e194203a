#!/usr/bin/env bash
# k-d tree culling at zoom 1 to 256, by the camera and by a restrict box
# (thesis Table 4.3), on the thesis-size shuttle at 500x500.
# Builds scanline-bench with the `benchmark` preset (-O3 -g) and writes
# Testing/Benchmarks/culling/Culling.md. Not a test: timings never decide pass or fail.
# Usage: Testing/Benchmarks/culling/culling.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/../../.."
source Testing/Benchmarks/common/provenance.sh
runs=${1:-11}
bench_build scanline-bench
out=Testing/Benchmarks/culling/Culling.md
export SCANLINE_BENCH_COMMIT=$(product_commit)
{
  "$(bench_bin)/scanline-bench" culling --runs "$runs" --size 500
  echo
  provenance "Testing/Benchmarks/culling/culling.sh $runs"
} >"$out.tmp"
mv "$out.tmp" "$out"
cat "$out"
