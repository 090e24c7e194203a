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

/// Values of x, z and q at height y on edge (a, b). The endpoints are put in
/// canonical (y, x, index) order first, so every triangle sharing the edge
/// computes bit-identical values; the parameter is measured from the nearer
/// endpoint, so both endpoints are reproduced exactly and the result never
/// overshoots them (the thesis' requirement, met without its rounding-prone
/// X1/(Y1-Y0) form).
inline EdgePoint interpolateEdge(const FrameData& fr, std::uint32_t a, std::uint32_t b, double y)
{
  const ScreenVertex* A = &fr.screen[a];
  const ScreenVertex* B = &fr.screen[b];
  if (B->y < A->y || (B->y == A->y && (B->x < A->x || (B->x == A->x && b < a))))
  {
    std::swap(A, B);
    std::swap(a, b);
  }
  const double dy = B->y - A->y;
  const double qa = fr.q[a], qb = fr.q[b];
  EdgePoint p;
  if (!(dy > 0))
    return { A->x, A->z, qa };
  const double t = (y - A->y) / dy;
  if (t <= 0.5)
  {
    p = { A->x + (B->x - A->x) * t, A->z + (B->z - A->z) * t, qa + (qb - qa) * t };
  }
  else
  {
    const double u = (B->y - y) / dy;
    p = { B->x - (B->x - A->x) * u, B->z - (B->z - A->z) * u, qb - (qb - qa) * u };
  }
  p.x = std::clamp(p.x, std::min(A->x, B->x), std::max(A->x, B->x));
  return p;
}

} // namespace slv
