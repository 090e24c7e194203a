#!/usr/bin/env bash
# Fuzzes the VTK-free core (case 9 of Testing/Stability.md) for a bounded time
# with libFuzzer under ASan and UBSan: first it replays every input in
# Core/fuzz/regressions (each one a crash found earlier, now fixed), then it
# fuzzes for SECONDS (default 300). Any crash, sanitizer report, hang
# (-timeout) or pixel outside [0, 1] fails the run; libFuzzer writes the input
# to build/fuzz/crash-* (copy it into Core/fuzz/regressions once fixed).
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-300}
CXX=clang++ cmake -S Core/fuzz -B build/fuzz -G Ninja >/dev/null
cmake --build build/fuzz
fuzz=build/fuzz/scanline-fuzz
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
regressions=(Core/fuzz/regressions/crash-*)
if [ -e "${regressions[0]}" ]; then
  echo "replaying ${#regressions[@]} regression inputs"
  "$fuzz" "${regressions[@]}"
fi
mkdir -p build/fuzz/corpus
cd build/fuzz
# Fixed seed: a failure reproduces with the same command.
./scanline-fuzz -seed=1 -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=4096 -print_final_stats=1 corpus
