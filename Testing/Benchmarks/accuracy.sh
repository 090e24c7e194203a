#!/usr/bin/env bash
# Regenerates Testing/Benchmarks/AccuracyVsTime.{md,png,csv} and
# Figure410.png (issue 5): every integration method, face triangulation and
# ImageSampleDistance of this mapper, and VTK's ZSweep (four ray
# integrators) and Bunyk mappers, against the ground truth on six scenes,
# two image sizes and two transfer functions. Not a test: timings never
# decide pass or fail. Needs the data in ../shared/data (or
# SCANLINE_DATA_DIR) and Debian's python3-matplotlib.
# Usage: Testing/Benchmarks/accuracy.sh [RUNS]   (the report says how long it took)
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-5}
if ! /usr/bin/python3 -c 'import matplotlib, numpy' 2>/dev/null; then
  sudo_=""; [ "$(id -u)" = 0 ] || sudo_=sudo
  $sudo_ apt-get install -y python3-matplotlib python3-numpy
fi
cmake --preset vtk-only >/dev/null
cmake --build --preset vtk-only --target accuracy-vs-time
tool=build/vtk-only/bin/accuracy-vs-time
out=Testing/Benchmarks
export SCANLINE_DATA_DIR=${SCANLINE_DATA_DIR:-$(cd ../shared/data && pwd)}
# The ground truth parallelises with vtkSMPTools, whose default backend in
# Debian's VTK is sequential.
export VTK_SMP_BACKEND_IN_USE=STDThread
fig=$(mktemp -d)
trap 'rm -rf "$fig"' EXIT
x() { xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$@"; }
start=$SECONDS
x "$tool" --figure-4-10 --dump "$fig" --runs "$runs" --sizes 256
x "$tool" --runs "$runs" --csv "$out/AccuracyVsTime.csv"
ACCURACY_SECONDS=$((SECONDS - start)) /usr/bin/python3 "$out/accuracy_vs_time.py" "$out/AccuracyVsTime.csv" "$out" \
  "Testing/Benchmarks/accuracy.sh $runs" "$fig"
echo "wrote $out/AccuracyVsTime.md, $out/AccuracyVsTime.png and $out/Figure410.png"
