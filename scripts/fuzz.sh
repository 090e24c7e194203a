#!/usr/bin/env bash
# Fuzzes ScanlineVolume (case 9 of Testing/Stability.md) for a bounded time
# with libFuzzer under ASan and UBSan, one target after another:
#   scanline-fuzz         the core's builders and renderer (Core/fuzz), with
#                         OpenMP: 2 and 3 threads must give 1 thread's bits
#   scanline-fuzz-large   the same harness with inputs of up to 512 points
#                         and images of up to 96 x 96
#   scanline-fuzz-kdtree  the k-d tree, its culling and its preview against
#                         brute force, and face sets that no builder made
#   scanline-fuzz-vtk     the VTK adapter layer: datasets and field data
#                         built from the bytes (Testing/Fuzz)
# Each first replays its regressions (inputs that failed once, now fixed),
# then fuzzes for its share of SECONDS (default 480: half to scanline-fuzz,
# the rest in equal parts). Any crash, sanitizer report, hang (-timeout) or
# failed check fails the run; libFuzzer writes the input to
# build/fuzz*/crash-* (copy it into the target's regressions once fixed).
# Each target's last line "#N DONE" gives the inputs it ran.
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-480}
root=$PWD
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# The harnesses run OpenMP regions of 2 and 3 threads on a shared machine:
# idle threads sleep at once instead of spinning for 200 ms.
export KMP_BLOCKTIME=0 OMP_WAIT_POLICY=passive

CXX=clang++ cmake -S Core/fuzz -B build/fuzz -G Ninja >/dev/null
cmake --build build/fuzz
# The VTK modules themselves built with clang, instrumented and sanitized,
# against the same VTK as the release build (no ParaView, no Python).
CC=clang CXX=clang++ cmake -S . -B build/fuzz-vtk -G Ninja -DSCANLINE_BUILD_FUZZERS=ON \
  -DSCANLINE_WITH_PARAVIEW=OFF -DSCANLINE_WRAP_PYTHON=OFF -DBUILD_TESTING=OFF \
  -DSCANLINE_BUILD_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build/fuzz-vtk --target scanline-fuzz-vtk

fuzz_target() { # binary regressions-dir seconds
  local bin=$1 regressions=$2 share=$3 name
  name=$(basename "$bin")
  local inputs=("$regressions"/crash-* "$regressions"/seed-*)
  local found=()
  for f in "${inputs[@]}"; do [ -e "$f" ] && found+=("$f"); done
  if [ ${#found[@]} -gt 0 ]; then
    echo "$name: replaying ${#found[@]} regression and seed inputs"
    "$bin" "${found[@]}"
  fi
  mkdir -p "build/corpus/$name"
  # Fixed seed: a failure reproduces with the same command. New inputs go to
  # the first folder; the regressions and seeds are where it starts.
  (cd "$(dirname "$bin")" && "./$name" -seed=1 -max_total_time="$share" -timeout=20 \
    -rss_limit_mb=3072 -max_len="${4:-4096}" -print_final_stats=1 \
    "$root/build/corpus/$name" "$root/$regressions")
}

fuzz_target build/fuzz/scanline-fuzz Core/fuzz/regressions $((seconds / 2))
fuzz_target build/fuzz/scanline-fuzz-large Core/fuzz/regressions-large $((seconds / 6)) 65536
fuzz_target build/fuzz/scanline-fuzz-kdtree Core/fuzz/regressions-kdtree $((seconds / 6)) 16384
fuzz_target build/fuzz-vtk/bin/scanline-fuzz-vtk Testing/Fuzz/regressions $((seconds / 6)) 16384
