// Which diagonal splits a quadrilateral face into two triangles: shared by
// both grid builders, so that every copy of a face splits the same way.
#pragma once

#include "slv/Types.h"

namespace slv
{

/// True when quad (c0, c1, c2, c3), corners in cyclic order, is to be split
/// on the diagonal c1-c3 rather than c0-c2. The choice depends on the
/// corners' coordinates only, never on their IDs or on which corner comes
/// first: a face that a grid meets twice (the cut of a C-grid, a section
/// folded to zero thickness beyond a wing tip, an O-grid's seam) or that two
/// blocks share with their own points then splits into the same two
/// triangles from both sides. Split differently, a non-planar quad's two
/// copies cross each other, and rays between them leave one grid before they
/// enter it or enter it twice (3.1.5): a streak of wrong opacity and
/// contradictions in the inside/outside state along the cut.
///
/// The shorter diagonal (it also keeps the two triangles closer to the
/// bilinear patch's area); diagonals equal within rounding (a planar
/// rectangle, a symmetric twist) go through the corner that is least in
/// (x, y, z) order, which is exact for coincident copies.
inline bool splitOnSecondDiagonal(const Vec3& c0, const Vec3& c1, const Vec3& c2, const Vec3& c3)
{
  const Vec3 a = c2 - c0, b = c3 - c1;
  const double la = dot(a, a), lb = dot(b, b);
  if (la - lb > 1e-6 * (la + lb))
    return true;
  if (lb - la > 1e-6 * (la + lb))
    return false;
  const Vec3* c[4] = { &c0, &c1, &c2, &c3 };
  int least = 0;
  for (int k = 1; k < 4; ++k)
  {
    const Vec3& p = *c[k];
    const Vec3& q = *c[least];
    if (p.x < q.x || (p.x == q.x && (p.y < q.y || (p.y == q.y && p.z < q.z))))
      least = k;
  }
  return (least & 1) != 0;
}

} // namespace slv
