# Sourced by the study drivers (bash). Run from the checkout's root.
#
# bench_build TARGET...: configures the benchmark preset (in
#   build/$SCANLINE_BUILD_TAG/benchmark, the preset's own rule) and builds only
#   TARGET..., at low priority on two jobs: the machine is shared.
#   BENCH_NO_BUILD=1 takes that build as it is (another build is running in
#   it, or it was built at the commit to measure).
# bench_bin: that build's bin folder ($BENCH_BIN instead, when set: with
#   BENCH_NO_BUILD=1, another build's tools, which the report then names).
# product_commit: the commit a report is measured at, "+changes" where the
#   product's sources differ from it (uncommitted edits would be measured).
# machine: cores and CPU model. load: the load averages, to show how busy
#   the machine was while the report was measured.
bench_bin() { echo "${BENCH_BIN:-build/${SCANLINE_BUILD_TAG:-}benchmark/bin}"; }
bench_build() {
  [ -z "${BENCH_NO_BUILD:-}" ] || return 0
  cmake --preset benchmark >/dev/null
  nice -n 10 cmake --build "build/${SCANLINE_BUILD_TAG:-}benchmark" -j2 --target "$@" >/dev/null
}
product_commit() {
  local c
  c=$(git rev-parse --short HEAD 2>/dev/null) || { echo unknown; return; }
  git diff --quiet HEAD -- Core Rendering Filters Plugin Applications 2>/dev/null || c="$c+changes"
  echo "$c"
}
machine() { echo "$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"; }
load() { cut -d' ' -f1-3 /proc/loadavg; }
# provenance COMMAND: one Markdown paragraph, the last of each report.
provenance() {
  echo "Measured at product commit $(product_commit) on $(date -u '+%Y-%m-%d %H:%M UTC') by"
  echo "\`$1\`; machine: $(machine); load averages at the end: $(load)"
  echo "(the machine is shared: compare ratios measured side by side, not times across reports)."
}
# x COMMAND...: an X server for the offscreen windows, unless there is one already.
x() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$@"; fi
}
