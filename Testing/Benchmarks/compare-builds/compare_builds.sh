#!/usr/bin/env bash
# Side-by-side frame times of this mapper at two commits, to measure one
# optimisation's effect (anchors/anchors_notes.md): builds `anchors` at BASE in
# a git worktree and in this checkout, then alternates the two tools round
# after round (the order reversed every other round), each round
# `anchors --time --runs 3`, and prints each scene's median of the rounds'
# medians for both, with their ratio. Not a test: nothing here passes or
# fails on a time.
#
# Usage: Testing/Benchmarks/compare-builds/compare_builds.sh BASE [--rounds N]
#            [--scenes a,b] [--renderer scanline1|scanline2] [--size N]
#   BASE        a commit (default scenes: the six report scenes and the shuttle)
#   --rounds    rounds per build (default 4)
# The worktree and its build stay in build/compare-BASE for reuse. Both
# builds use the vtk-only preset (in build/$SCANLINE_BUILD_TAG/vtk-only), which
# builds `anchors` at every commit, before and after the benchmarks' move
# into one CMake folder.
set -euo pipefail
cd "$(dirname "$0")/../../.."
source Testing/Benchmarks/common/provenance.sh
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
tag=${SCANLINE_BUILD_TAG:-}
build() { # the vtk-only preset's anchors, in the current folder
  cmake --preset vtk-only >/dev/null
  nice -n 10 cmake --build "build/${tag}vtk-only" -j2 --target anchors >/dev/null
}
(cd "$tree" && build)
build
export SCANLINE_DATA_DIR=${SCANLINE_DATA_DIR:-$(cd ../shared/data 2>/dev/null && pwd || true)}
export OMP_WAIT_POLICY=passive
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
head=$(product_commit)
for r in $(seq "$rounds"); do
  order="base new"
  [ $((r % 2)) = 0 ] && order="new base"
  for which in $order; do
    tool=build/${tag}vtk-only/bin/anchors
    [ "$which" = base ] && tool=$tree/build/${tag}vtk-only/bin/anchors
    x "$tool" --time --runs 3 --sizes "$size" --scenes "$scenes" --renderers "$renderer" \
      --gt-size 0 | tail -n +2 | awk -F, -v w="$which" '{ print w "," $1 "," $6 }' >> "$tmp"
  done
done
echo "compare_builds.sh $base against $head on $(date -u '+%Y-%m-%d %H:%M UTC'): $renderer, ${size}x$size, median of $rounds rounds of anchors --time --runs 3"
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
