// Endpoint-exact interpolation along a triangle edge (thesis 3.1.3).
#pragma once

#include "FrameData.h"

#include <algorithm>

namespace slv
{

struct EdgePoint
{
  double x, z, q;
};

/// Where height y falls on edge (a, b). The endpoints are put in canonical
/// (y, x, index) order first, so every triangle sharing the edge computes
/// bit-identical values; the parameter is measured from the nearer
/// endpoint, so both endpoints are reproduced exactly and the result never
/// overshoots them (the thesis' requirement, met without its rounding-prone
/// X1/(Y1-Y0) form).
struct EdgeParam
{
  std::uint32_t a, b; ///< canonical order
  double t;           ///< from a (fromB false) or from b (fromB true)
  bool fromB;
  bool flat; ///< dy = 0: the value is a's
};

inline EdgeParam edgeParam(const FrameData& fr, std::uint32_t a, std::uint32_t b, double y)
{
  const ScreenVertex* A = &fr.screen[a];
  const ScreenVertex* B = &fr.screen[b];
  if (B->y < A->y || (B->y == A->y && (B->x < A->x || (B->x == A->x && b < a))))
  {
    std::swap(A, B);
    std::swap(a, b);
  }
  const double dy = B->y - A->y;
  if (!(dy > 0))
    return { a, b, 0, false, true };
  const double t = (y - A->y) / dy;
  if (t <= 0.5)
    return { a, b, t, false, false };
  return { a, b, (B->y - y) / dy, true, false };
}

/// va + (vb - va) t from the nearer end, for any value type.
template<class T>
inline T alongEdge(const EdgeParam& e, const T& va, const T& vb)
{
  if (e.flat)
    return va;
  return e.fromB ? vb - e.t * (vb - va) : va + e.t * (vb - va);
}

/// Values of x, z and q at height y on edge (a, b) (edgeParam).
inline EdgePoint interpolateEdge(const FrameData& fr, std::uint32_t a, std::uint32_t b, double y)
{
  const EdgeParam e = edgeParam(fr, a, b, y);
  const ScreenVertex& A = fr.screen[e.a];
  const ScreenVertex& B = fr.screen[e.b];
  EdgePoint p{ alongEdge(e, A.x, B.x), alongEdge(e, A.z, B.z), alongEdge(e, fr.q[e.a], fr.q[e.b]) };
  p.x = std::clamp(p.x, std::min(A.x, B.x), std::max(A.x, B.x));
  return p;
}

/// The shading gradient (times omega) at height y on edge (a, b).
inline Vec3 interpolateEdgeGradient(const FrameData& fr, std::uint32_t a, std::uint32_t b, double y)
{
  const EdgeParam e = edgeParam(fr, a, b, y);
  return alongEdge(e, fr.gq[e.a], fr.gq[e.b]);
}

/// An embedded surface's colour (times omega) at height y on edge (a, b).
inline Rgba interpolateEdgeColour(const FrameData& fr, std::uint32_t a, std::uint32_t b, double y)
{
  const EdgeParam e = edgeParam(fr, a, b, y);
  return alongEdge(e, fr.cq[e.a], fr.cq[e.b]);
}

} // namespace slv
