#!/usr/bin/env bash
# Set up and run every test: the ParaView build (plugin included), the
# VTK-only build, a debug build under AddressSanitizer and UBSan, and five
# minutes of fuzzing the core.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
bash scripts/format.sh --check

run_ctest() { # preset
  # Rendering tests open (offscreen) windows: Debian's VTK needs an X server.
  # -noreset: Xvfb otherwise resets when its last client leaves, and a
  # client connecting during the reset fails ("bad X server connection").
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --preset "$1"
}

echo "== ParaView build (release)"
cmake --preset release
cmake --build --preset release
run_ctest release

echo "== VTK-only build (no ParaView CMake API, no plugin)"
cmake --preset vtk-only
cmake --build --preset vtk-only
run_ctest vtk-only

echo "== Core without OpenMP (single-threaded)"
cmake --preset no-openmp
cmake --build --preset no-openmp
ctest --preset no-openmp

echo "== Debug build with AddressSanitizer + UndefinedBehaviorSanitizer"
cmake --preset asan
cmake --build --preset asan
# Mesa and the X libraries leak by design; leaks are not what this run checks.
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  run_ctest asan
echo "== Fuzzing the core (libFuzzer, ASan + UBSan, 5 minutes)"
bash scripts/fuzz.sh 300
echo "all test runs passed"
