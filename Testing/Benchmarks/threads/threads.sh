#!/usr/bin/env bash
# Scan-line threads: median scan and total render seconds of scanline-render
# for 1 and N threads on the blunt fin at 500x500, runs interleaved
# (1, N, 1, N, ...) so that machine noise hits both alike. Builds
# scanline-render with the `benchmark` preset unless BUILD_DIR is given, and
# writes Testing/Benchmarks/threads/Threads.md. Not a test: timings never
# decide pass or fail.
# Usage: Testing/Benchmarks/threads/threads.sh [RUNS] [N] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../../.."
source Testing/Benchmarks/common/provenance.sh
runs=${1:-7} n=${2:-2} build=${3:-}
if [ -z "$build" ]; then
  bench_build scanline-render
  cli=$(bench_bin)/scanline-render
else
  cli=$build/bin/scanline-render
fi
data=${SCANLINE_DATA_DIR:-../shared/data}/bluntfin
png=$(mktemp --suffix .png)
trap 'rm -f "$png"' EXIT
args=(--xyz "$data/bluntfinxyz.bin" --q "$data/bluntfinq.bin" --plot3d-binary 1 --multigrid 0
  --byte-count 0 --iblanking 0 --byte-order big --function 100 --azimuth 30 --elevation 20
  --size 500x500 --stats -o "$png")
declare -A scan total
for ((r = 0; r < runs; ++r)); do
  for t in 1 "$n"; do
    line=$(x "$cli" "${args[@]}" --threads "$t")
    scan[$t]+="$(sed -E 's/.*"scanSeconds":([0-9.e-]+).*/\1/' <<<"$line") "
    total[$t]+="$(sed -E 's/.*"renderSeconds":([0-9.e-]+).*/\1/' <<<"$line") "
  done
done
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
s1=$(median <<<"${scan[1]}") sn=$(median <<<"${scan[$n]}")
t1=$(median <<<"${total[1]}") tn=$(median <<<"${total[$n]}")
out=Testing/Benchmarks/threads/Threads.md
{
  echo "# Scan-line threads"
  echo
  echo "Blunt fin (231,632 triangles), 500x500, medians of $runs interleaved runs of"
  echo "\`scanline-render --stats\` on $(nproc) cores."
  echo
  echo "| threads | scan s (median) | render s (median, incl. reading the data) |"
  echo "|---|---|---|"
  printf '| 1 | %.4f | %.4f |\n' "$s1" "$t1"
  printf '| %s | %.4f | %.4f |\n' "$n" "$sn" "$tn"
  echo
  echo "Scan speed-up: $(awk -v a="$s1" -v b="$sn" 'BEGIN {printf "%.2f", a / b}')x."
  echo "All runs' scan seconds: 1 thread: ${scan[1]}; $n threads: ${scan[$n]}"
  echo
  provenance "Testing/Benchmarks/threads/threads.sh $runs $n${build:+ $build}"
  echo
  echo "Speed-ups from threads need idle cores: where the load averages exceed the $(nproc) cores,"
  echo "they show how the machine was shared, not how the renderer scales."
} >"$out.tmp"
mv "$out.tmp" "$out"
cat "$out"
