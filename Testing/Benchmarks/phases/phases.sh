#!/usr/bin/env bash
# The scan-line phases on 1 and 2 threads and a 16-core model (thesis Figure
# 4.2), on the thesis-size shuttle at 500x500, zoom 3.58.
# Builds scanline-bench with the `benchmark` preset (-O3 -g) and writes
# Testing/Benchmarks/phases/Phases.md. Not a test: timings never decide pass or fail.
# Usage: Testing/Benchmarks/phases/phases.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/../../.."
source Testing/Benchmarks/common/provenance.sh
runs=${1:-7}
bench_build scanline-bench
out=Testing/Benchmarks/phases/Phases.md
export SCANLINE_BENCH_COMMIT=$(product_commit)
{
  "$(bench_bin)/scanline-bench" phases --runs "$runs" --size 500 --zoom 3.58
  echo
  provenance "Testing/Benchmarks/phases/phases.sh $runs"
  echo
  echo "Speed-ups from threads need idle cores: where the load averages exceed the $(nproc) cores,"
  echo "they show how the machine was shared, not how the renderer scales."
} >"$out.tmp"
mv "$out.tmp" "$out"
cat "$out"
