#include "Compositor.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slv
{

Compositor::Compositor(const std::vector<const Grid*>& grids, const ScreenTransform& xf,
  const TransferTable& tf, const RenderSettings& settings)
  : Grids(grids)
  , Xf(xf)
  , Tf(tf)
  , Settings(settings)
  , State(grids.size())
{
}

double Compositor::gridValue(std::uint32_t g, const Fragment* f, double ua, double ub) const
{
  const std::int32_t p = State[g].prev;
  const Grid& grid = *Grids[g];
  if (grid.cellScalars)
    return grid.scalars[State[g].cell]; // constant within the cell
  const std::int32_t nx = Next[p];
  if (nx < 0)
    return f[p].s;
  // Linear in distance along the ray between this grid's own crossings p, nx;
  // homogeneous integration takes the mean of the two segment ends (3.1.6).
  const double u0 = U[p], u1 = U[nx];
  const double s0 = f[p].s, s1 = f[nx].s;
  if (!(u1 > u0))
    return 0.5 * (s0 + s1);
  const double ta = (ua - u0) / (u1 - u0);
  const double tb = (ub - u0) / (u1 - u0);
  return s0 + (s1 - s0) * 0.5 * (ta + tb);
}

bool Compositor::outranks(std::uint32_t g, std::uint32_t h) const
{
  if (Settings.priorityRule == PriorityRule::BlockOrder)
    return g < h;
  const float sg = Grids[g]->cellSize[State[g].cell];
  const float sh = Grids[h]->cellSize[State[h].cell];
  return sg < sh || (sg == sh && g < h);
}

TransferTable::Entry Compositor::segmentSample(const Fragment* f, double ua, double ub) const
{
  switch (Settings.overlap)
  {
    case OverlapPolicy::Average:
    {
      double sum = 0;
      for (std::uint32_t g : Covering)
        sum += gridValue(g, f, ua, ub);
      return Tf.lookup(sum / Covering.size());
    }
    case OverlapPolicy::Priority:
    {
      std::uint32_t best = Covering[0];
      for (std::uint32_t g : Covering)
        if (outranks(g, best))
          best = g;
      return Tf.lookup(gridValue(best, f, ua, ub));
    }
    case OverlapPolicy::Sum:
    default:
    {
      // Separate media: extinctions add, emission is extinction-weighted.
      double r = 0, gg = 0, b = 0, sigma = 0;
      for (std::uint32_t g : Covering)
      {
        const TransferTable::Entry e = Tf.lookup(gridValue(g, f, ua, ub));
        r += double(e.sigma) * e.r;
        gg += double(e.sigma) * e.g;
        b += double(e.sigma) * e.b;
        sigma += e.sigma;
      }
      if (!(sigma > 0))
        return { 0, 0, 0, 0 };
      return { float(r / sigma), float(gg / sigma), float(b / sigma), float(sigma) };
    }
  }
}

unsigned Compositor::shade(
  const Fragment* f, std::size_t n, double px, double py, double zLimit, float rgba[4])
{
  rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0;
  if (n == 0)
    return 0;
  if (++Stamp == 0) // wrapped: invalidate every stamp once
  {
    for (GridState& s : State)
      s.stamp = 0;
    Stamp = 1;
  }
  Next.resize(n);
  U.resize(n);
  // Distances from the first crossing with the stable form of eqs. 3.4-3.5.
  const double factor = Xf.rayFactor(px, py);
  for (std::size_t k = 0; k < n; ++k)
    U[k] = factor * Xf.viewDistance(f[0].z, f[k].z);
  double uLimit = std::numeric_limits<double>::infinity();
  if (zLimit < std::numeric_limits<double>::infinity())
    uLimit = zLimit <= f[0].z ? 0.0 : factor * Xf.viewDistance(f[0].z, zLimit);

  // Link each crossing to the next crossing of the same grid (back to front).
  for (std::size_t k = n; k-- > 0;)
  {
    GridState& s = State[f[k].grid];
    if (s.stamp != Stamp)
      s = { Stamp, -1, -1, -1, 0, -1 };
    Next[k] = s.next;
    s.next = static_cast<std::int32_t>(k);
  }

  unsigned errors = 0;
  Covering.clear();
  double C[3] = { 0, 0, 0 }, A = 0;
  const double stopAt = Settings.earlyTerminationOpacity;
  for (std::size_t k = 0; k < n; ++k)
  {
    // 3.1.5 with a nesting count instead of the in_out bit: a grid that
    // folds onto itself (a crushed shell) is entered twice before it is left.
    const std::uint32_t g = f[k].grid;
    GridState& s = State[g];
    const bool wasInside = s.depth > 0;
    const bool before = f[k].cameFromInside, after = f[k].cellAfter >= 0;
    if (before != wasInside)
      ++errors; // a missed crossing or a self-overlap; trust the face
    if (after && !before)
      ++s.depth;
    else if (!after && before)
      s.depth = std::max(0, s.depth - 1);
    else if (after && !wasInside)
      s.depth = 1;
    const bool isInside = s.depth > 0;
    if (isInside && !wasInside)
    {
      s.slot = static_cast<std::int32_t>(Covering.size());
      Covering.push_back(g);
    }
    else if (!isInside && wasInside)
    {
      const std::uint32_t moved = Covering.back();
      Covering[s.slot] = moved;
      State[moved].slot = s.slot;
      Covering.pop_back();
      s.slot = -1;
    }
    s.prev = static_cast<std::int32_t>(k);
    if (after)
      s.cell = f[k].cellAfter; // an exit inside a fold keeps the cell entered before

    if (k + 1 == n || U[k] >= uLimit)
      break;
    if (Covering.empty())
      continue;
    const double ua = U[k];
    const double ub = std::min(U[k + 1], uLimit);
    const double L = ub - ua;
    if (!(L > 0))
      continue;
    const TransferTable::Entry smp = segmentSample(f, ua, ub);
    // Exponential homogeneous integration: alpha = 1 - exp(-sigma L), and the
    // emitted colour E/sigma (1 - exp(-sigma L)) premultiplied (3.1.6).
    const double a = -std::expm1(-double(smp.sigma) * L);
    const double w = (1 - A) * a;
    C[0] += w * smp.r;
    C[1] += w * smp.g;
    C[2] += w * smp.b;
    A += w;
    if (A >= stopAt)
      break;
  }
  rgba[0] = float(C[0]);
  rgba[1] = float(C[1]);
  rgba[2] = float(C[2]);
  rgba[3] = float(A);
  return errors;
}

} // namespace slv
