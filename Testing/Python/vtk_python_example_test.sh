#!/usr/bin/env bash
# Runs Examples/vtk_python_render.py (plain Python VTK, wrapped mapper) and
# scanline-render on the same scene, view and transfer function, and checks
# that the two float images agree: the same renderer end to end.
# Usage: vtk_python_example_test.sh SOURCE_DIR CLI PYTHONPATH OUTDIR PYTHON
set -euo pipefail
src=$1 cli=$2 pypath=$3 out=$4 python=$5
mkdir -p "$out"
view=(--camera-position 2.5,1.8,3.2 --focal-point 0,0,0 --view-up 0,1,0 --view-angle 30)
tf=(--color 0:0.23:0.30:0.75,1:0.71:0.02:0.15 --opacity 0:0,1:0.6 --unit-distance 0.1)
PYTHONPATH="$pypath" "$python" "$src/Examples/vtk_python_render.py" --size 120x100 "${view[@]}" "${tf[@]}" \
  -o "$out/python.png" --output-float "$out/python.vti"
"$cli" --demo overlap --array Field --size 120x100 "${view[@]}" "${tf[@]}" --scalar-range 0,1 \
  -o "$out/cli.png" --output-float "$out/cli.vti"
# Same data, mapper and rays; the two programs build their vtkVolumeProperty
# separately, so only float rounding may differ (1.5e-7 seen): 1e-6.
PYTHONPATH="$pypath" "$python" "$src/Testing/Python/compare_float_images.py" \
  "$out/python.vti" "$out/cli.vti" --tolerance 1e-6 --min-alpha-sum 100
