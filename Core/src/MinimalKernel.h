// The minimal kernel: an emitting and absorbing volume and nothing else.
#pragma once

#include "Fragment.h"
#include "PieceBatch.h"
#include "SegmentIntegrals.h"

#include "slv/Grid.h"
#include "slv/Renderer.h"
#include "slv/ScreenTransform.h"

#include <algorithm>
#include <vector>

namespace slv
{

/// Front-to-back compositing of one pixel's sorted crossings when no two
/// grids can overlap (one grid, or grids with disjoint bounds), the scalars
/// of every grid are per point or of every grid per cell, the blend mode is
/// Composite and no box, plane or depth buffer cuts the ray (Kernels.h
/// decides). Then the crossing behind each covered interval is the same
/// grid's next one, so the walk needs no per-grid state beyond one nesting
/// count (3.1.5) and, with cell scalars, the cell last entered.
/// Perspective, the integration method and where the scalars live are
/// template parameters, so nothing is decided per fragment. Its arithmetic
/// is the generic Compositor's, term for term: both give bit-identical
/// pixels (with cell scalars an interval's two ends are the cell's value,
/// as Compositor::gridEnds takes them).
template<bool Perspective, IntegrationMethod Method, bool CellScalars = false>
class MinimalKernel
{
  static_assert(
    Method == IntegrationMethod::Homogeneous || Method == IntegrationMethod::PreIntegrated);

public:
  static constexpr bool kSorted = true;    ///< needs the depth-sorted active list
  static constexpr bool kInterval = false; ///< never cut by a box, plane or depth buffer
  static constexpr bool kAttributes = false;
  static constexpr bool kPerspective = Perspective;

  MinimalKernel(const std::vector<const Grid*>& grids, const ScreenTransform& xf,
    const TransferTable& tf, const RenderSettings& settings)
    : Grids(grids)
    , Xf(xf)
    , Tf(tf)
    , Pre(settings.preIntegration)
    , Early(settings.earlyTerminationOpacity)
  {
  }

  unsigned shade(
    const Fragment* f, std::size_t n, double px, double py, double, double, float rgba[4])
  {
    rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0;
    const double factor = Perspective ? Xf.rayFactor(px, py) : 1.0;
    unsigned errors = 0;
    int depth = 0; // times inside: 2 where duplicated faces touch out of order
    double C[3] = { 0, 0, 0 }, A = 0;
    double u = 0; // distance of crossing k from the first (eqs. 3.4-3.5)
    TransferTable::Entry back{};
    std::size_t cached = n; // the crossing whose entry `back` holds
    // Cell scalars: the cell the ray is in (an exit inside a fold keeps the
    // cell entered before, as the generic kernel's per-grid state does).
    std::int32_t cell = -1;
    std::uint32_t cellGrid = 0;
    // Pre-integrated pieces are composited in batches (PieceBatch.h); a
    // flush that stops the ray hands back the error count of its interval.
    bool stopped = false;
    for (std::size_t k = 0; k < n; ++k)
    {
      // The generic kernel's nesting count (Compositor::shade), for one grid.
      const bool wasInside = depth > 0;
      const bool before = f[k].cellBefore >= 0, after = f[k].cellAfter >= 0;
      errors += before != wasInside; // a missed crossing
      if (after && !before)
        ++depth;
      else if (!after && before)
        depth = std::max(0, depth - 1);
      else if (after && !wasInside)
        depth = 1;
      const bool inside = depth > 0;
      if constexpr (CellScalars)
        if (after)
        {
          cell = f[k].cellAfter;
          cellGrid = f[k].grid;
        }
      if (k + 1 == n)
        break;
      const double next = factor * distance(f[0].z, f[k + 1].z);
      const double L = next - u;
      if (inside && L > 0)
      {
        if constexpr (CellScalars)
        {
          const double v = Grids[cellGrid]->scalars[cell];
          if constexpr (Method == IntegrationMethod::Homogeneous)
          {
            compositeHomogeneous(Tf.lookup(0.5 * (v + v)), L, C, A);
            if (A >= Early)
              break;
          }
          else
          {
            const TransferTable::Entry e = Tf.lookup(v);
            stopped = Batch.addInterval(*Pre, v, e, v, e, L, Early, C, A, errors);
            if (stopped)
              break;
          }
        }
        else if constexpr (Method == IntegrationMethod::Homogeneous)
        {
          compositeHomogeneous(Tf.lookup(0.5 * (f[k].s + f[k + 1].s)), L, C, A);
          if (A >= Early)
            break;
        }
        else
        {
          // The back entry serves as the next interval's front.
          const TransferTable::Entry front = cached == k ? back : Tf.lookup(f[k].s);
          back = Tf.lookup(f[k + 1].s);
          cached = k + 1;
          stopped =
            Batch.addInterval(*Pre, f[k].s, front, f[k + 1].s, back, L, Early, C, A, errors);
          if (stopped)
            break;
        }
      }
      u = next;
    }
    if constexpr (Method == IntegrationMethod::PreIntegrated)
    {
      if (!stopped)
        Batch.flush(*Pre, Early, C, A, errors);
    }
    rgba[0] = float(C[0]);
    rgba[1] = float(C[1]);
    rgba[2] = float(C[2]);
    rgba[3] = float(A);
    return errors;
  }

private:
  double distance(double z1, double z2) const
  {
    if constexpr (Perspective)
      return Xf.viewDistance(z1, z2);
    else
      return z2 - z1;
  }

  const std::vector<const Grid*>& Grids;
  const ScreenTransform& Xf;
  const TransferTable& Tf;
  const PreIntegrationTable* Pre;
  double Early;
  PieceBatch Batch; ///< pre-integrated only
};

} // namespace slv
