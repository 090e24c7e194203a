#!/usr/bin/env bash
# Scan-line Volume on 1 and 2 MPI ranks against ParaView's stock 'Volume' on
# the same distributed blocks, the synthetic shuttle at 500x500, and a model
# of the 10x shuttle at 16 and 256 ranks; writes
# Testing/Benchmarks/parallel/Parallel.md (and its CSV files). About 15
# minutes here. Not a test.
#
#   Testing/Benchmarks/parallel/parallel.sh [--runs N] [--size N] [--scene S]
#
# Needs `anchors` (the scene, its camera and the ground truth; ANCHORS_TOOL,
# default the benchmark preset's), the plugin (PLUGIN, default the benchmark
# preset's, which builds it against ParaView) and pvbatch and mpirun. Runs:
# 1 rank with 2 threads, 1 rank with 1 thread, 2 ranks with 1 thread each
# (the machine has 2 cores); both renderers' screenshots at 128x128 on 2
# ranks, compared with the ground truth; and the 1x and 10x shuttle on one
# process with 2 threads (`anchors --time`), whose frame ratio the model uses.
set -euo pipefail
cd "$(dirname "$0")/../../.."
source Testing/Benchmarks/common/provenance.sh
runs=5 size=500 scene=shuttle
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    --scene) scene=$2; shift 2 ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
bench=build/${SCANLINE_BUILD_TAG:-}benchmark
if [ -z "${ANCHORS_TOOL:-}" ] || [ -z "${PLUGIN:-}" ]; then
  bench_build anchors ScanlineVolume
fi
tool=${ANCHORS_TOOL:-$bench/bin/anchors}
plugin=${PLUGIN:-$(ls "$bench"/lib/paraview-*/plugins/ScanlineVolume/ScanlineVolume.so 2>/dev/null | head -n 1)}
[ -x "$tool" ] || { echo "parallel.sh: no $tool" >&2; exit 2; }
[ -f "$plugin" ] || { echo "parallel.sh: no plugin in $bench (set PLUGIN)" >&2; exit 2; }
export SCANLINE_DATA_DIR=${SCANLINE_DATA_DIR:-$(cd ../shared/data 2>/dev/null && pwd || true)}
export OMP_WAIT_POLICY=passive
# Open MPI as root (CI containers), and no cross-memory attach.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
start=$SECONDS
started=$(date -u "+%Y-%m-%d %H:%M UTC") load0=$(load)
commit=$(product_commit)
x "$tool" --describe "$scene" --zoom 1 --out "$tmp" > /dev/null
# The shuttle's blocks by size over two ranks (greedy, largest first).
balanced=1,1,0,0,0,1,1,0,0
bench() { # threads launcher... [--pieces-balanced]; appends CSV rows: threads, spread
  local threads=$1 spread=reader extra=()
  shift
  if [ "${*: -1}" = --pieces-balanced ]; then
    set -- "${@:1:$#-1}"
    spread=balanced extra=(--pieces "$balanced")
  fi
  OMP_NUM_THREADS=$threads x "$@" Testing/Benchmarks/parallel/parallel_paraview.py "$tmp" "$scene" \
    --plugin "$plugin" --size "$size" --runs "$runs" "${extra[@]}" |
    awk -v t="$threads" -v s="$spread" -F, '/^scene,/ {next} /^[a-z]/ && NF > 6 {print $0 "," t "," s}' \
      >> "$tmp/times.csv"
}
bench 2 pvbatch
bench 1 pvbatch
bench 1 mpirun -np 2 pvbatch
# The reader spreads the blocks by their count, not their size; the source
# can balance them by size (475,832 and 465,327 points).
[ "$scene" = shuttle ] && bench 1 mpirun -np 2 pvbatch --pieces-balanced
# Errors against the ground truth, both renderers on 2 ranks, at 128x128.
OMP_NUM_THREADS=1 x mpirun -np 2 pvbatch Testing/Benchmarks/parallel/parallel_paraview.py "$tmp" "$scene" \
  --plugin "$plugin" --size 128 --runs 1 --screenshots "$tmp/shot" > /dev/null
: > "$tmp/errors.csv"
for r in scanline pv-volume; do
  e=$(x "$tool" --compare-png "$tmp/shot-$r.png" --scene "$scene" --zoom 1 --size 128 | tail -n 1)
  echo "$r,$e" >> "$tmp/errors.csv"
done
# The model's growth: the 1x and 10x shuttle on one process, 2 threads.
x "$tool" --time --runs 3 --sizes "$size" --scenes shuttle,shuttle10 --renderers scanline2 \
  --gt-size 0 > "$tmp/growth.csv"
minutes=$(( (SECONDS - start + 30) / 60 ))
out=Testing/Benchmarks/parallel
cp "$tmp/times.csv" $out/Parallel.csv
cp "$tmp/errors.csv" $out/Parallel-errors.csv
cp "$tmp/growth.csv" $out/Parallel-growth.csv
/usr/bin/python3 $out/parallel_report.py $out/Parallel.csv $out/Parallel-errors.csv \
  --growth $out/Parallel-growth.csv \
  --command "Testing/Benchmarks/parallel/parallel.sh --runs $runs" \
  --started "$started" --commit "$commit" --minutes "$minutes" \
  --load "load averages $load0 at the start, $(load) at the end" > $out/Parallel.md
echo "wrote $out/Parallel.md"
