#!/usr/bin/env bash
# Set up and run every test, on a Debian 12 host as root (what CI runs):
#   - Debian 12 (the host), ParaView 5.11: the ParaView build and its tests,
#     the Debian package installed and loaded (scripts/test-paraview.sh); the
#     VTK-only build, the core without OpenMP, a debug build under
#     AddressSanitizer and UBSan, and fuzzing the core;
#   - Debian 13 (trixie), ParaView 5.13, and forky, ParaView 6.1 on VTK 9.6:
#     the same ParaView build, tests and package in a system root of each
#     (scripts/debian-root.sh), plus the VTK-only build against forky's VTK;
#   - trixie's system VTK 9.3 (a root without ParaView): the VTK-only build.
# The roots are made in the background while the host builds, and kept for
# later runs (keyed by their package lists).
#
#   SCANLINE_ROOTS_TO_TEST  the roots to test (default "trixie forky trixie-vtk";
#                           empty: the host only)
#   SCANLINE_FUZZ_SECONDS   how long to fuzz, all targets together (default 480)
set -euo pipefail
cd "$(dirname "$0")/.."
roots_to_test=${SCANLINE_ROOTS_TO_TEST-trixie forky trixie-vtk}
fuzz_seconds=${SCANLINE_FUZZ_SECONDS:-480}
started=$(date +%s)
stamp() { echo "== [$(($(date +%s) - started)) s] $*"; }

bash scripts/setup-debian.sh
mkdir -p build/logs
declare -A making
for name in $roots_to_test; do
  bash scripts/debian-root.sh make "$name" >"build/logs/root-$name.log" 2>&1 &
  making[$name]=$!
done

bash scripts/format.sh --check
# The layers and the classes above the core include each other one way only.
python3 scripts/check-layers.py

stamp "Debian 12 host"
bash scripts/test-paraview.sh

stamp "VTK-only build against the VTK of Debian 12's ParaView (no ParaView CMake API, no plugin)"
cmake --preset vtk-only
cmake --build --preset vtk-only
bash scripts/run-ctest.sh vtk-only

stamp "Core without OpenMP (single-threaded)"
cmake --preset no-openmp
cmake --build --preset no-openmp
ctest --preset no-openmp

stamp "Debug build with AddressSanitizer + UndefinedBehaviorSanitizer"
cmake --preset asan
cmake --build --preset asan
# Mesa and the X libraries leak by design; leaks are not what this run checks.
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  bash scripts/run-ctest.sh asan

stamp "Fuzzing the core (libFuzzer, ASan + UBSan, $fuzz_seconds s)"
bash scripts/fuzz.sh "$fuzz_seconds"

for name in $roots_to_test; do
  stamp "Root $name: waiting for it (build/logs/root-$name.log)"
  if ! wait "${making[$name]}"; then
    cat "build/logs/root-$name.log"
    echo "test.sh: could not make the root $name" >&2
    exit 1
  fi
  case "$name" in
    *-vtk) bash scripts/debian-root.sh run "$name" "bash scripts/test-vtk.sh" ;;
    *) bash scripts/debian-root.sh run "$name" "bash scripts/test-paraview.sh" ;;
  esac
done
stamp "all test runs passed"
