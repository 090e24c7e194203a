#!/usr/bin/env bash
# Exact empty-space skipping (slv::EmptySpace) off and on, side by side in
# one process, on each report scene and the thesis-size shuttle, at 500x500
# and 1024x1024 on 2 threads: the scene's full ("smooth") transfer function
# and a feature function that shows about 5% of the cells (opacity zero up
# to a threshold found by bisection, then a ramp).
# Builds empty-space with the `benchmark` preset and writes
# Testing/Benchmarks/empty-space/EmptySpace.md. Not a test: timings never
# decide pass or fail; the tool fails when skipping changes a pixel.
# Usage: Testing/Benchmarks/empty-space/empty_space.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/../../.."
source Testing/Benchmarks/common/provenance.sh
runs=${1:-5}
bench_build empty-space
out=Testing/Benchmarks/empty-space/EmptySpace.md
{
  echo "# Exact empty-space skipping"
  echo
  echo "Each scene renders with the mapper's \`RenderToImage\` (no window), 2 threads, its"
  echo "report camera; four frames a round in turn (the order reversed every other round),"
  echo "median of $runs rounds after a warm-up round. Columns: *cells shown*, the cells"
  echo "whose range has some opacity under the feature function; *cells empty and alone*,"
  echo "those the classification may skip (transparent, and no other block's cells meet"
  echo "them); *triangles left out*, of all the scene's triangles; *active triangles*, those"
  echo "that entered a Y-bucket with skipping on and off; frame seconds of the full and"
  echo "the feature function with skipping off and on; *speed-up*, the feature frame off"
  echo "over on; *feature on / full off*, what the feature frame costs against the full"
  echo "frame without skipping; *classification*, the seconds of the feature function's"
  echo "classification (once per dataset and function, not per frame); *same bits*, the"
  echo "feature frames off and on compared pixel for pixel; *kernel*, the one the frames ran"
  echo "(\`GetLastKernel\`)."
  echo
  echo "A cell that another block's cells meet keeps its faces under every overlap policy"
  echo "(\`Core/include/slv/EmptySpace.h\` says why), so where blocks overlap (the overlap demo,"
  echo "the shuttle) the frame can shrink only by the *cells empty and alone*."
  echo
  x "$(bench_bin)/empty-space" --runs "$runs"
  echo
  provenance "Testing/Benchmarks/empty-space/empty_space.sh $runs"
} >"$out.tmp"
mv "$out.tmp" "$out"
cat "$out"
