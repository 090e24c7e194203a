#!/usr/bin/env bash
# Runs Examples/pvpython_overlap_vs_volume.py, renders its left half's view
# and transfer function with scanline-render, and checks the picture.
# Usage: overlap_vs_volume_test.sh PVPYTHON SOURCE_DIR PLUGIN CLI PYTHON OUTDIR
set -euo pipefail
pvpython=$1 src=$2 plugin=$3 cli=$4 python=$5 out=$6
mkdir -p "$out"
"$pvpython" "$src/Examples/pvpython_overlap_vs_volume.py" --plugin "$plugin" -o "$out/overlap_vs_volume.png"
# The example's view and transfer function (see its show() and main()).
"$cli" --demo overlap --array Field --size 320x320 --camera-position 2.6,1.9,3.3 \
  --focal-point 0,0,0 --view-up 0,1,0 --view-angle 30 \
  --color 0:0.23:0.30:0.75,0.5:0.87:0.87:0.87,1:0.71:0.02:0.15 --opacity 0:0,1:0.7 \
  --scalar-range 0,1 --unit-distance 0.1 --output-float "$out/scanline.vti" -o "$out/scanline.png"
"$python" "$src/Testing/Python/check_side_by_side.py" "$out/overlap_vs_volume.png" "$out/scanline.vti"
