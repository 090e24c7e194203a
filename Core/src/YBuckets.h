// Y-buckets (thesis 3.1.1): every visible triangle ID in one array, ordered by
// the first scan-line it covers, with per-scan-line offsets.
#pragma once

#include "FrameData.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace slv
{

struct YBuckets
{
  std::vector<std::uint32_t> ids;   ///< global triangle IDs, bucket after bucket
  std::vector<std::size_t> offsets; ///< height + 1 entries
  double serialSeconds = 0;         ///< of build(): the single-threaded middle step

  /// Scan-lines are processed in bands of this many lines, each band on its
  /// own from an initial active list: the unit of the shared scan-line queue
  /// (3.2). Every thread count processes the same bands the same way, so the
  /// image is bitwise identical for 1, 2 or N threads.
  static constexpr int kBandLines = 8;
  /// For each band, the triangles that started above it and are still active
  /// on its first line (the band's initial active Y list), in ID order.
  std::vector<std::uint32_t> carryIds;
  std::vector<std::size_t> carryOffsets; ///< bands + 1 entries

  /// Two passes as in 3.2, each split over `threads` contiguous ID ranges:
  /// first the bucket of each triangle (or -1 when it covers no pixel
  /// centre, is off screen or crosses the near plane) and per-thread counts,
  /// then a conflict-free fill from per-thread offsets (Figure 3.7). The
  /// result is the same for any thread count.
  void build(const FrameData& frame, int width, int height, int threads = 1);

  std::size_t begin(int line) const { return offsets[line]; }
  std::size_t end(int line) const { return offsets[line + 1]; }
  int bands() const { return static_cast<int>(carryOffsets.size()) - 1; }
};

/// First and last scan-line / pixel whose centre (index + 0.5) lies in the
/// half-open range [lo, hi): the top-left fill rule along one axis. The
/// argument is clamped first: a vertex just in front of the eye projects
/// to ~1e10 pixels, beyond int, and the callers clamp to the image anyway.
inline double clampForIndex(double x)
{
  return x > -1e9 ? std::min(x, 1e9) : -1e9; // NaN -> -1e9: an empty range
}
inline int firstCenterAtOrAbove(double lo)
{
  return static_cast<int>(std::ceil(clampForIndex(lo) - 0.5));
}
namespace testing
{
/// Test only (Core/test/TestStability.cpp): a centre exactly on a
/// triangle's right or top edge counts as inside too, the naive inclusive
/// rule, which covers the centres on edges two triangles share twice. Never
/// set outside that test.
extern bool inclusiveFillRule;
} // namespace testing
inline int lastCenterBelow(double hi)
{
  const double h = clampForIndex(hi) - 0.5;
  const int c = static_cast<int>(std::ceil(h));
  return testing::inclusiveFillRule && double(c) == h ? c : c - 1;
}

/// The scan-lines [j0, j1] triangle f covers (3.1.1): false when it covers
/// no pixel centre of the width x height image, or has a vertex on the
/// eye's side of the near plane (then NearClip's pieces are drawn instead).
inline bool coveredLines(
  const FrameData& frame, const FrameTriangle& f, int width, int height, int& j0, int& j1)
{
  if (!frame.projected[f.v[0]] || !frame.projected[f.v[1]] || !frame.projected[f.v[2]])
    return false;
  const ScreenVertex& A = frame.screen[f.v[0]];
  const ScreenVertex& B = frame.screen[f.v[1]];
  const ScreenVertex& C = frame.screen[f.v[2]];
  const double ylo = std::min({ A.y, B.y, C.y }), yhi = std::max({ A.y, B.y, C.y });
  const double xlo = std::min({ A.x, B.x, C.x }), xhi = std::max({ A.x, B.x, C.x });
  j0 = std::max(0, firstCenterAtOrAbove(ylo));
  j1 = std::min(height - 1, lastCenterBelow(yhi));
  const int i0 = std::max(0, firstCenterAtOrAbove(xlo));
  const int i1 = std::min(width - 1, lastCenterBelow(xhi));
  return j0 <= j1 && i0 <= i1;
}

} // namespace slv
