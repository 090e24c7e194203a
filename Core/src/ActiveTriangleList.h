// The active list in Y (thesis 3.1.1, Table 3.1) and the X-bucket build (3.1.2).
#pragma once

#include "FrameData.h"

#include <cstdint>
#include <vector>

namespace slv
{

/// A triangle's crossing of one scan-line: the part of the X list entry of
/// Table 3.2 that does not change from pixel to pixel. Depth and q = s*omega
/// are linear in x along the span, so a pixel's values come straight from the
/// left end, never from accumulated increments.
struct Span
{
  double x0, z0, dz, q0, dq; ///< values at x0 and their slopes per pixel
  int first, last;           ///< covered pixels, inclusive
  std::uint32_t grid;
  std::int32_t cellAfter;  ///< cell of `grid` the ray is in behind the face; -1 = outside
  std::int32_t cellBefore; ///< cell of `grid` in front of the face; -1 = outside
  /// Equal depths are ordered as the fill rule's perturbed ray (x + eps,
  /// y + eps^2) meets them: by the plane's depth gradient in x, then in y.
  /// This keeps entry/exit consistent where a ray passes exactly through an
  /// edge or vertex shared by boundary and interior faces. Faces whose
  /// gradients agree to rounding are coplanar (a seam with duplicated points,
  /// two bodies of one grid touching): exits go first, then the key decides.
  double dzdx, dzdy;
  std::uint64_t key;
};

/// A per-vertex attribute times omega along a span, linear in x like q:
/// the shading gradient (SpanGradient, only for frames that shade) and an
/// embedded surface's colour (SpanColour, only for frames with surfaces;
/// zero for volume grids' spans). Kept apart from Span, so that other
/// frames' spans stay small.
template<class T>
struct SpanLinear
{
  T at0, perPixel; ///< at x0, and per pixel
  /// The attribute at pixel point px of span s (before dividing by omega).
  T at(const Span& s, double px) const { return at0 + (px - s.x0) * perPixel; }
};
using SpanGradient = SpanLinear<Vec3>;
using SpanColour = SpanLinear<Rgba>;

/// Thesis Table 3.1: bottom/left/right vertices and the intermediate Y at
/// which the third edge replaces one of the two active edges (Figure 3.3).
struct ActiveTriangle
{
  std::uint32_t bottom, left, right; ///< global screen-vertex indices, CCW as (right, left, bottom)
  int lastLine;                      ///< last scan-line covered
  int switchLine;                    ///< first scan-line at or above the intermediate vertex
  std::uint32_t grid;
  std::int32_t cellAfter;
  std::int32_t cellBefore;
  double dzdx, dzdy; ///< depth gradient of the triangle's plane on screen
  std::uint64_t key;
};

class ActiveTriangleList
{
public:
  /// Add the triangles of Y-bucket IDs [first, last).
  void add(const FrameData& frame, const std::uint32_t* first, const std::uint32_t* last);
  /// Drop triangles whose last scan-line is before `line`.
  void retire(int line);
  /// Intersect every active triangle with scan-line `line` (at y = line + 0.5)
  /// and append the spans that cover a pixel centre in [0, width); with
  /// `gradients`, also each span's shading gradient (FrameData::gq); with
  /// `colours`, each span's surface colour (FrameData::cq).
  void spans(const FrameData& frame, int line, int width, std::vector<Span>& out,
    std::vector<SpanGradient>* gradients = nullptr,
    std::vector<SpanColour>* colours = nullptr) const;
  bool empty() const { return List.empty(); }
  void clear() { List.clear(); }

private:
  std::vector<ActiveTriangle> List;
};

} // namespace slv
