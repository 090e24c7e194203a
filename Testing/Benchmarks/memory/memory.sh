#!/usr/bin/env bash
# Resident memory of the input, the renderer's scene, a render and a k-d tree
# copy in one process (thesis Figure 4.3, section 4.1.3), on the thesis-size
# shuttle at 500x500. Builds scanline-bench with the `benchmark` preset and
# writes Testing/Benchmarks/memory/Memory.md.
# Usage: Testing/Benchmarks/memory/memory.sh
set -euo pipefail
cd "$(dirname "$0")/../../.."
source Testing/Benchmarks/common/provenance.sh
bench_build scanline-bench
out=Testing/Benchmarks/memory/Memory.md
export SCANLINE_BENCH_COMMIT=$(product_commit)
{
  "$(bench_bin)/scanline-bench" memory --size 500
  echo
  provenance "Testing/Benchmarks/memory/memory.sh"
} >"$out.tmp"
mv "$out.tmp" "$out"
cat "$out"
