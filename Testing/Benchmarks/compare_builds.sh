#!/usr/bin/env bash
# Side-by-side frame times of this mapper at two commits (issue 8's
# "record each optimisation's measured effect"): builds `anchors` at BASE in
# a git worktree and in this checkout, then alternates the two tools round
# after round (the order reversed every other round), each round
# `anchors --time --runs 3`, and prints each scene's median of the rounds'
# medians for both, with their ratio. Not a test: nothing here passes or
# fails on a time.
#
# Usage: Testing/Benchmarks/compare_builds.sh BASE [--rounds N]
#            [--scenes a,b] [--renderer scanline1|scanline2] [--size N]
#   BASE        a commit (default scenes: the six report scenes and the shuttle)
#   --rounds    rounds per build (default 4)
# The worktree and its build stay in build/compare-BASE for reuse.
set -euo pipefail
cd "$(dirname "$0")/../.."
[ $# -ge 1 ] || { echo "usage: $0 BASE [--rounds N] [--scenes a,b] [--renderer R] [--size N]" >&2; exit 2; }
base=$(git rev-parse --short "$1")
shift
rounds=4 scenes=bluntfin,combustor,loxpost,can,posttets,overlap,shuttle renderer=scanline1 size=500
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds=$2; shift ;;
    --scenes) scenes=$2; shift ;;
    --renderer) renderer=$2; shift ;;
    --size) size=$2; shift ;;
    *) echo "compare_builds.sh: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
tree=build/compare-$base
if [ ! -d "$tree" ]; then
  git worktree add --quiet --detach "$tree" "$base"
fi
(cd "$tree" && cmake --preset vtk-only >/dev/null && cmake --build --preset vtk-only --target anchors >/dev/null)
cmake --preset vtk-only >/dev/null
cmake --build --preset vtk-only --target anchors >/dev/null
export SCANLINE_DATA_DIR=${SCANLINE_DATA_DIR:-$(cd ../shared/data 2>/dev/null && pwd || true)}
export OMP_WAIT_POLICY=passive
x() { # an X server for the offscreen windows, unless there is one already
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$@"; fi
}
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
head=$(git rev-parse --short HEAD)$(git diff --quiet HEAD -- Core Rendering || echo "+changes")
for r in $(seq "$rounds"); do
  order="base new"
  [ $((r % 2)) = 0 ] && order="new base"
  for which in $order; do
    tool=build/vtk-only/bin/anchors
    [ "$which" = base ] && tool=$tree/build/vtk-only/bin/anchors
    x "$tool" --time --runs 3 --sizes "$size" --scenes "$scenes" --renderers "$renderer" \
      --gt-size 0 | tail -n +2 | awk -F, -v w="$which" '{ print w "," $1 "," $6 }' >> "$tmp"
  done
done
echo "compare_builds.sh $base against $head: $renderer, ${size}x$size, median of $rounds rounds of anchors --time --runs 3"
python3 - "$tmp" <<'EOF'
import statistics, sys
times = {}
for line in open(sys.argv[1]):
    which, scene, t = line.strip().split(",")
    times.setdefault(scene, {}).setdefault(which, []).append(float(t))
print("| scene | base s | new s | new / base |")
print("|---|---|---|---|")
for scene, t in times.items():
    b, n = statistics.median(t["base"]), statistics.median(t["new"])
    print("| %s | %.3f | %.3f | %.3f |" % (scene, b, n, n / b))
EOF
