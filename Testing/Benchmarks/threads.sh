#!/usr/bin/env bash
# Scan-line threads: median scan and total render seconds of scanline-render
# for 1 and N threads, runs interleaved (1, N, 1, N, ...) so that machine
# noise hits both alike. Writes Testing/Benchmarks/Threads.md.
# Usage: Testing/Benchmarks/threads.sh [BUILD_DIR] [RUNS] [N]
# Not a test: timings never decide pass or fail.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/release} runs=${2:-7} n=${3:-2}
cli="$build/bin/scanline-render"
data=../shared/data/bluntfin
args=(--xyz "$data/bluntfinxyz.bin" --q "$data/bluntfinq.bin" --plot3d-binary 1 --multigrid 0
  --byte-count 0 --iblanking 0 --byte-order big --function 100 --azimuth 30 --elevation 20
  --size 500x500 --stats -o /tmp/scanline-bench.png)
declare -A scan total
for ((r = 0; r < runs; ++r)); do
  for t in 1 "$n"; do
    line=$(xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$cli" "${args[@]}" --threads "$t")
    scan[$t]+="$(sed -E 's/.*"scanSeconds":([0-9.e-]+).*/\1/' <<<"$line") "
    total[$t]+="$(sed -E 's/.*"renderSeconds":([0-9.e-]+).*/\1/' <<<"$line") "
  done
done
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
s1=$(median <<<"${scan[1]}") sn=$(median <<<"${scan[$n]}")
t1=$(median <<<"${total[1]}") tn=$(median <<<"${total[$n]}")
{
  echo "# Scan-line threads"
  echo
  echo "Blunt fin (231,632 triangles), 500x500, medians of $runs interleaved runs on $(nproc) cores."
  echo "Made by \`Testing/Benchmarks/threads.sh $build $runs $n\` on $(date -u +%Y-%m-%d)."
  echo
  echo "| threads | scan s (median) | render s (median, incl. reading the data) |"
  echo "|---|---|---|"
  echo "| 1 | $s1 | $t1 |"
  echo "| $n | $sn | $tn |"
  echo
  echo "Scan speed-up: $(awk -v a="$s1" -v b="$sn" 'BEGIN {printf "%.2f", a / b}')x."
  echo "All runs: scan 1 thread: ${scan[1]}; $n threads: ${scan[$n]}"
} > Testing/Benchmarks/Threads.md
cat Testing/Benchmarks/Threads.md
