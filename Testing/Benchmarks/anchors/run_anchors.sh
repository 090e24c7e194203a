#!/usr/bin/env bash
# Regenerates Testing/Benchmarks/anchors/Anchors.md: this mapper against
# VTK's ZSweep, Bunyk and projected-tetrahedra mappers, and ParaView's stock
# 'Volume' and 'Resample To Image' (anchors_paraview.py), on the report scenes
# and the synthetic shuttle, frame times side by side (`anchors --time`),
# peak memory per renderer (`anchors --memory`, one process each), the
# frame time against triangles and image size (growth, fitted; plotted in
# Anchors-growth.png), and the thesis's 1996 figures beside them. Not a
# test: nothing here decides pass or fail on a time.
#
# Usage: Testing/Benchmarks/anchors/run_anchors.sh [--smoke] [--runs N]
#            [--scenes a,b,...] [--sizes 500,1024] [--no-shuttle]
#   --smoke       the tiny scene, one frame per renderer, report to
#                 $ANCHORS_OUT (default: a temporary file): ctest runs this.
#   --scenes      the real-data and demo scenes (default all six)
#   --sizes       image sides (default 500,1024; ZSweep at 500 only)
#   --no-shuttle  leave out the shuttle rows (the longest part)
# ANCHORS_TOOL: an already built `anchors` (default: build the benchmark preset).
set -euo pipefail
cd "$(dirname "$0")/../../.."
source Testing/Benchmarks/common/provenance.sh
smoke=0 runs=5 shuttle=1
scenes=bluntfin,combustor,loxpost,can,posttets,overlap
sizes=500,1024
args="$*"
while [ $# -gt 0 ]; do
  case "$1" in
    --smoke) smoke=1 ;;
    --runs) runs=$2; shift ;;
    --scenes) scenes=$2; shift ;;
    --sizes) sizes=$2; shift ;;
    --no-shuttle) shuttle=0 ;;
    *) echo "run_anchors.sh: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
tool=${ANCHORS_TOOL:-}
if [ -z "$tool" ]; then
  bench_build anchors
  tool=$(bench_bin)/anchors
fi
export SCANLINE_DATA_DIR=${SCANLINE_DATA_DIR:-$(cd ../shared/data 2>/dev/null && pwd || true)}
export OMP_WAIT_POLICY=passive
if [ $smoke = 1 ]; then
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
else
  # A full run's rows stay in build/anchors-run, so that a run stopped
  # before its end (it takes about an hour) keeps what it measured.
  tmp=build/anchors-run
  rm -rf "$tmp"
  mkdir -p "$tmp"
fi
start=$SECONDS
started=$(date -u "+%Y-%m-%d %H:%M UTC")
commit=$(product_commit)
# ParaView's stock 'Volume' (merged blocks) and 'Resample To Image' rows,
# where pvpython is installed: the scene and its view exported by the tool.
paraview_rows() { # scene zoom size runs
  command -v pvpython >/dev/null || return 0
  x "$tool" --describe "$1" --zoom "$2" --out "$tmp" &&
    x pvpython Testing/Benchmarks/anchors/anchors_paraview.py "$tmp" "$1" --zoom "$2" --size "$3" \
      --runs "$4" 2>"$tmp/pvpython.err" | grep "^$1," >> "$tmp/times.csv" ||
    { echo "run_anchors.sh: the ParaView rows of $1 failed:" >&2; cat "$tmp/pvpython.err" >&2; }
}
# Their errors: each row's screenshot at N x N (RGB on black, the
# premultiplied colour) against the ground truth's RGB (`anchors --compare-png`).
paraview_errors() { # scene zoom n
  command -v pvpython >/dev/null || return 0
  x pvpython Testing/Benchmarks/anchors/anchors_paraview.py "$tmp" "$1" --zoom "$2" --size "$3" \
    --runs 1 --screenshots "$tmp/pv-$1" >/dev/null 2>"$tmp/pvpython.err" || return 0
  for r in pv-volume pv-resample; do
    e=$(x "$tool" --compare-png "$tmp/pv-$1-$r.png" --scene "$1" --zoom "$2" --size "$3" |
      tail -n 1) && echo "$1,$2,$3,$r,$e" >> "$tmp/pv-errors.csv"
  done
}
if [ $smoke = 1 ]; then
  out=${ANCHORS_OUT:-$tmp/Anchors.md}
  x "$tool" --smoke > "$tmp/times.csv"
  # The growth section's code path, on two sizes of the tiny scene.
  x "$tool" --time --runs 1 --sizes 32,48 --scenes tiny --renderers scanline2 > "$tmp/growth.csv"
  paraview_rows tiny 1 48 1
  paraview_errors tiny 1 16
  x "$tool" --memory scanline2 --scene tiny --size 48 > "$tmp/memory.csv"
  x "$tool" --memory pt --scene tiny --size 48 | tail -n +2 >> "$tmp/memory.csv"
else
  out=Testing/Benchmarks/anchors/Anchors.md
  for size in ${sizes//,/ }; do
    renderers=scanline1,scanline2,zsweep,bunyk,pt
    [ "$size" -gt 500 ] && renderers=scanline1,scanline2,bunyk,pt # ZSweep: minutes per frame
    gt=""
    [ "$size" = 500 ] && gt="--gt-size 128" # errors once per scene, at 128x128
    x "$tool" --time --runs "$runs" --sizes "$size" --scenes "$scenes" \
      --renderers "$renderers" $gt >> "$tmp/times.csv"
    for s in ${scenes//,/ }; do
      paraview_rows "$s" 1 "$size" "$runs"
      if [ "$size" = 500 ]; then paraview_errors "$s" 1 128; fi
    done
  done
  memscenes=$scenes
  if [ $shuttle = 1 ]; then
    x "$tool" --time --runs "$runs" --sizes 500 --scenes shuttle --zooms 1 \
      --renderers scanline1,scanline2,bunyk,pt --gt-size 128 >> "$tmp/times.csv"
    paraview_rows shuttle 1 500 "$runs"
    paraview_errors shuttle 1 128
    x "$tool" --time --runs "$runs" --sizes 500 --scenes shuttle --zooms 1.73,2.99,5.16 \
      --renderers scanline1,scanline2,bunyk,pt >> "$tmp/times.csv"
    # 1024x1024 at scale 1, as the other scenes (no errors at this size).
    x "$tool" --time --runs "$runs" --sizes 1024 --scenes shuttle --zooms 1 \
      --renderers scanline1,scanline2,bunyk,pt >> "$tmp/times.csv"
    # About 10x the points.
    x "$tool" --time --runs 3 --sizes 500,1024 --scenes shuttle10 \
      --renderers scanline1,scanline2 >> "$tmp/times.csv"
    # Projected tetrahedra on it, at 500x500: tried by hand, 54 s to
    # tetrahedralise, 141 s for the first frame (over the 60 s --budget, so
    # that frame is its only one) and a 4.5 GiB peak. Bunyk's ray caster
    # peaked at 1.8 GiB on the 1x shuttle: ten times that is most of this
    # machine's 23 GiB, so it is not run there.
    x "$tool" --time --runs 1 --sizes 500 --scenes shuttle10 --renderers pt \
      --max-tets 1e9 >> "$tmp/times.csv"
    memscenes=$memscenes,shuttle
    # Growth (the thesis's Figures 4.8 and 4.9): this mapper's frame time
    # against the triangle count, the shuttle refined to about 1, 2, 4, 6 and
    # 10 times its points at 500x500, and against the image size on the
    # shuttle.
    x "$tool" --time --runs 3 --sizes 500 --scenes shuttle,shuttle2,shuttle4,shuttle6,shuttle10 \
      --renderers scanline2 >> "$tmp/growth.csv"
    x "$tool" --time --runs 3 --sizes 250,500,750,1000,1500 --scenes shuttle \
      --renderers scanline2 >> "$tmp/growth.csv"
  fi
  echo "scene,renderer,rss_before_mib,peak_mib,tetrahedra,note" > "$tmp/memory.csv"
  for s in ${memscenes//,/ }; do
    for r in scanline2 zsweep bunyk pt; do
      # ZSweep's one frame of the shuttle would take tens of minutes (not timed either).
      [ "$s" = shuttle ] && [ "$r" = zsweep ] && continue
      x "$tool" --memory "$r" --scene "$s" --size 500 | tail -n +2 >> "$tmp/memory.csv" || true
    done
  done
fi
minutes=$(( (SECONDS - start + 30) / 60 ))
python3 Testing/Benchmarks/anchors/anchors_report.py "$tmp/times.csv" "$tmp/memory.csv" \
  --command "Testing/Benchmarks/anchors/run_anchors.sh${args:+ $args}" --minutes "$minutes" \
  --started "$started" --commit "$commit" --preset "$(basename "$(dirname "$(dirname "$tool")")")" \
  $([ $smoke = 1 ] && echo --smoke) $([ -s "$tmp/growth.csv" ] && echo --growth "$tmp/growth.csv") \
  $([ -s "$tmp/pv-errors.csv" ] && echo --paraview-errors "$tmp/pv-errors.csv") \
  $([ $smoke = 0 ] && echo --plot Testing/Benchmarks/anchors/Anchors-growth.png) \
  > "$out"
[ -s "$tmp/growth.csv" ] && cp "$tmp/growth.csv" "${out%.md}-growth.csv"
[ -s "$tmp/pv-errors.csv" ] && cp "$tmp/pv-errors.csv" "${out%.md}-paraview-errors.csv"
cp "$tmp/times.csv" "${out%.md}.csv"
cp "$tmp/memory.csv" "${out%.md}-memory.csv"
echo "wrote $out"
