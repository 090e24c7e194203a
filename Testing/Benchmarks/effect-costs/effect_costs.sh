#!/usr/bin/env bash
# Regenerates Testing/Benchmarks/effect-costs/EffectCosts.md: the frame time of
# the plain volume, of each effect alone and of all together, side by side
# in one run (medians of interleaved window frames), with fragment counts
# and the kernel each row ran; and callgrind instruction counts of one
# frame: the mapper's plain frame against the core renderer called directly
# on the same triangles, and against the generic kernel forced on the same
# scene. Not a test: nothing here decides pass or fail.
# Usage: Testing/Benchmarks/effect-costs/effect_costs.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/../../.."
source Testing/Benchmarks/common/provenance.sh
runs=${1:-7}
command -v valgrind >/dev/null || {
  sudo_=""; [ "$(id -u)" = 0 ] || sudo_=sudo
  $sudo_ apt-get install -y valgrind
}
bench_build effect-costs
tool=$(bench_bin)/effect-costs
out=Testing/Benchmarks/effect-costs/EffectCosts.md
export SCANLINE_DATA_DIR=${SCANLINE_DATA_DIR:-$(cd ../shared/data && pwd)}
export OMP_WAIT_POLICY=passive
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
start=$SECONDS
started=$(date -u '+%Y-%m-%d %H:%M UTC')
x "$tool" --time --runs "$runs" --size 256 > "$tmp/times.csv"
count() { # scene row -> instructions of one frame
  x valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file=/dev/null \
    "$tool" --count "$2" --scene "$1" --size 256 > "$tmp/count.out" 2> "$tmp/count.err" || {
    cat "$tmp/count.out" "$tmp/count.err" >&2; exit 1; }
  grep -o 'Collected : [0-9]*' "$tmp/count.err" | grep -o '[0-9]*$'
}
for scene in bluntfin overlap; do
  for row in plain "generic kernel" core; do
    echo "$scene,$row,$(count "$scene" "$row")" >> "$tmp/counts.csv"
  done
done
took=$((SECONDS - start))
{
  echo "# What each effect costs"
  echo
  echo "Made by \`Testing/Benchmarks/effect-costs/effect_costs.sh $runs\` at product commit"
  echo "$(product_commit), started $started ($((took / 60)) minutes), on this project's shared"
  echo "$(nproc)-core machine (load averages at the end: $(load)), Debian's"
  echo "ParaView 5.11 VTK, the \`benchmark\` preset (-O3 -g), 256x256 offscreen windows"
  echo "(Mesa llvmpipe), the smooth transfer function and camera of the accuracy report."
  echo
  echo "## Frame time of each effect, side by side"
  echo
  echo "Each row renders in its own window; run k renders every row in turn, in"
  echo "reverse order every other run, $runs runs. Median seconds of a whole window"
  echo "frame (the volume image's drawing included), the ratio to the same scene's"
  echo "plain row, the fragments (pixel-face crossings) of the last frame, and the"
  echo "kernel the frame ran (\`GetLastKernel\`)."
  echo
  for scene in bluntfin overlap; do
    echo "### $scene"
    echo
    echo "| row | median ms | ratio to plain | fragments | kernel |"
    echo "|---|---|---|---|---|"
    grep "^$scene," "$tmp/times.csv" | while IFS=, read -r sc row med ratio frags rest; do
      kernel=${rest%,*}
      awk -v r="$row" -v m="$med" -v q="$ratio" -v f="$frags" -v k="$kernel" \
        'BEGIN { printf "| %s | %.2f | %s | %s | %s |\n", r, 1000 * m, q, f, k }'
    done
    echo
  done
  echo "Rows: *plain*, the volume alone; *generic kernel*, the same scene with"
  echo "\`ForceGenericKernel\` (one kernel checking every effect at run time); *restrict"
  echo "box*, a cropping box over the lower three quarters of the longest axis;"
  echo "*clipping plane*, one oblique plane through the centre; *opaque geometry*, a"
  echo "sphere actor at the centre whose depth ends the rays; *embedded surface*, a"
  echo "translucent lit sphere (opacity 0.5, 64x32 segments, on the mapper's second input)"
  echo "crossing the volume off its centre, composited among the volume segments (this row"
  echo "on the overlap scene is the overlapping demo grids with an embedded surface); *shading*, gradient"
  echo "Phong shading (ambient 0.2, diffuse 0.7, specular 0.3, power 20, the renderer's"
  echo "headlight; the per-point gradients are computed before the timed frames, once);"
  echo "*gradient opacity*, opacity scaled from 0.2 where the field is flat to 1 where it"
  echo "changes by its range over a twentieth of the scene's diagonal; the four blend"
  echo "modes; *all together*, box, plane, opaque sphere, embedded surface, shading and"
  echo "gradient opacity at once. The overlap scene's three grids overlap, so even its"
  echo "plain row needs the per-grid bookkeeping of the generic kernel."
  echo
  echo "## Instructions per frame (callgrind)"
  echo
  echo "\`valgrind --tool=callgrind --instr-atstart=no\` running \`effect-costs --count ROW"
  echo "--scene S --size 256\`, one thread: two warm-up frames, then instructions"
  echo "collected for exactly one frame. The mapper's frame is \`RenderToImage\` (its"
  echo "whole per-frame work without drawing the image, which is the display's cost);"
  echo "*core* is \`slv::Renderer::render\` called directly on grids built by the core"
  echo "builders from the same blocks, with the same sampled transfer function,"
  echo "pre-integration table and camera; the tool checks that its image equals the"
  echo "mapper's bit for bit. Counts repeat from run to run (checked on the blunt"
  echo "fin's plain row of an earlier version: the same count in two further runs)."
  echo
  echo "| scene | mapper, plain | core called directly | mapper / core | generic kernel forced | generic / plain |"
  echo "|---|---|---|---|---|---|"
  for scene in bluntfin overlap; do
    p=$(grep "^$scene,plain," "$tmp/counts.csv" | cut -d, -f3)
    g=$(grep "^$scene,generic kernel," "$tmp/counts.csv" | cut -d, -f3)
    c=$(grep "^$scene,core," "$tmp/counts.csv" | cut -d, -f3)
    awk -v s="$scene" -v p="$p" -v c="$c" -v g="$g" \
      'BEGIN { printf "| %s | %.0f | %.0f | %.4f | %.0f | %.4f |\n", s, p, c, p / c, g, g / p }'
  done
  echo
  echo "The mapper's plain frame is meant to cost within 3% of the core's minimal"
  echo "kernel called directly: see the *mapper / core* column."
} > "$out.tmp"
mv "$out.tmp" "$out"
echo "wrote $out"
