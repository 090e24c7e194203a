#!/usr/bin/env bash
# Regenerates Testing/Benchmarks/accuracy/AccuracyVsTime.{md,png,csv} and
# Figure410.png: every integration method, face triangulation and
# ImageSampleDistance of this mapper, and VTK's ZSweep (four ray
# integrators) and Bunyk mappers, against the ground truth on six scenes,
# two image sizes and two transfer functions; and the thesis's Figure 4.10
# (the quads' diagonal choice) on the blunt fin. Not a test: timings never
# decide pass or fail. Needs the data in ../shared/data (or
# SCANLINE_DATA_DIR) and Debian's python3-matplotlib. About 90 minutes.
# Usage: Testing/Benchmarks/accuracy/accuracy.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/../../.."
source Testing/Benchmarks/common/provenance.sh
runs=${1:-5}
/usr/bin/python3 -c 'import matplotlib, numpy' 2>/dev/null ||
  { echo "accuracy.sh: needs python3-matplotlib and python3-numpy" >&2; exit 2; }
bench_build accuracy-vs-time
tool=$(bench_bin)/accuracy-vs-time
out=Testing/Benchmarks/accuracy
export SCANLINE_DATA_DIR=${SCANLINE_DATA_DIR:-$(cd ../shared/data && pwd)}
# The ground truth parallelises with vtkSMPTools, whose default backend in
# Debian's VTK is sequential.
export VTK_SMP_BACKEND_IN_USE=STDThread
export ACCURACY_COMMIT=$(product_commit) ACCURACY_STARTED=$(date -u '+%Y-%m-%d %H:%M UTC')
fig=$(mktemp -d)
trap 'rm -rf "$fig"' EXIT
start=$SECONDS
x "$tool" --figure-4-10 --dump "$fig" --runs "$runs" --sizes 256
x "$tool" --runs "$runs" --csv "$out/AccuracyVsTime.csv"
ACCURACY_SECONDS=$((SECONDS - start)) /usr/bin/python3 "$out/accuracy_vs_time.py" \
  "$out/AccuracyVsTime.csv" "$out" "Testing/Benchmarks/accuracy/accuracy.sh $runs" "$fig"
echo "wrote $out/AccuracyVsTime.md, $out/AccuracyVsTime.png and $out/Figure410.png"
