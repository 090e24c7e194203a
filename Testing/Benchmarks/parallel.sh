#!/usr/bin/env bash
# Issue 9's benchmark: Scan-line Volume on 1 and 2 MPI ranks against
# ParaView's stock 'Volume' on the same distributed blocks, the synthetic
# shuttle at 500x500; writes Testing/Benchmarks/Parallel.md (and
# Parallel.csv). About 15 minutes here. Not a test.
#
#   Testing/Benchmarks/parallel.sh [--runs N] [--size N] [--scene S]
#
# Needs build/vtk-only/bin/anchors (the scene, its camera and the ground
# truth), the plugin (PLUGIN, default the release preset's) and pvbatch and
# mpirun. Runs: 1 rank with 2 threads, 1 rank with 1 thread, 2 ranks with 1
# thread each (the machine has 2 cores); then both renderers' screenshots
# at 128x128 on 2 ranks, compared with the ground truth.
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=5 size=500 scene=shuttle
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    --scene) scene=$2; shift 2 ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
tool=${ANCHORS_TOOL:-build/vtk-only/bin/anchors}
plugin=${PLUGIN:-$(ls build/release/lib/paraview-*/plugins/ScanlineVolume/ScanlineVolume.so 2>/dev/null | head -n 1)}
[ -x "$tool" ] || { echo "build $tool first (cmake --preset vtk-only)" >&2; exit 2; }
[ -f "$plugin" ] || { echo "build the plugin first (cmake --preset release), or set PLUGIN" >&2; exit 2; }
export SCANLINE_DATA_DIR=${SCANLINE_DATA_DIR:-$(cd ../shared/data 2>/dev/null && pwd || true)}
export OMP_WAIT_POLICY=passive
# Open MPI as root (CI containers), and no cross-memory attach.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none
x() { # an X server for the offscreen windows, unless there is one already
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$@"; fi
}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
start=$SECONDS
started=$(date -u "+%Y-%m-%d %H:%M UTC")
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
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
  OMP_NUM_THREADS=$threads x "$@" Testing/Benchmarks/parallel_paraview.py "$tmp" "$scene" \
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
OMP_NUM_THREADS=1 x mpirun -np 2 pvbatch Testing/Benchmarks/parallel_paraview.py "$tmp" "$scene" \
  --plugin "$plugin" --size 128 --runs 1 --screenshots "$tmp/shot" > /dev/null
: > "$tmp/errors.csv"
for r in scanline pv-volume; do
  e=$(x "$tool" --compare-png "$tmp/shot-$r.png" --scene "$scene" --zoom 1 --size 128 | tail -n 1)
  echo "$r,$e" >> "$tmp/errors.csv"
done
minutes=$(( (SECONDS - start + 30) / 60 ))
cp "$tmp/times.csv" Testing/Benchmarks/Parallel.csv
cp "$tmp/errors.csv" Testing/Benchmarks/Parallel-errors.csv
/usr/bin/python3 Testing/Benchmarks/parallel_report.py Testing/Benchmarks/Parallel.csv \
  Testing/Benchmarks/Parallel-errors.csv --command "Testing/Benchmarks/parallel.sh --runs $runs" \
  --started "$started" --commit "$commit" --minutes "$minutes" > Testing/Benchmarks/Parallel.md
echo "wrote Testing/Benchmarks/Parallel.md"
