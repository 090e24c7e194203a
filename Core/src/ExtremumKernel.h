// Maximum and minimum intensity projection without a depth sort.
#pragma once

#include "Fragment.h"
#include "SegmentIntegrals.h"

#include "slv/Grid.h"
#include "slv/Renderer.h"
#include "slv/ScreenTransform.h"

#include <vector>

namespace slv
{

/// MIP (Max = true) and MinIP of the rendering model: each grid's field is
/// linear between its consecutive crossings of the ray (constant in a cell
/// with cell scalars), so its extremum along the ray is at a crossing, and
/// the order of the crossings does not matter: the per-pixel list is not
/// sorted at all (Kernels.h uses this kernel when no box, plane or depth
/// buffer cuts the ray). Every covering grid's own field counts, whatever
/// the overlap policy. The extremum goes through the transfer function:
/// colour and opacity per unit distance, premultiplied.
template<bool Max>
class ExtremumKernel
{
public:
  static constexpr bool kSorted = false;
  static constexpr bool kInterval = false;
  static constexpr bool kAttributes = false;
  static constexpr bool kPerspective = true; ///< s = q / omega (omega is 1 in parallel)

  ExtremumKernel(const std::vector<const Grid*>& grids, const ScreenTransform&,
    const TransferTable& tf, const RenderSettings&)
    : Grids(grids)
    , Tf(tf)
  {
  }

  unsigned shade(const Fragment* f, std::size_t n, double, double, double, double, float rgba[4])
  {
    rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0;
    bool any = false;
    double best = 0;
    const auto take = [&](double v)
    {
      if (!any || (Max ? v > best : v < best))
        best = v;
      any = true;
    };
    for (std::size_t k = 0; k < n; ++k)
    {
      const Grid& g = *Grids[f[k].grid];
      if (!g.cellScalars)
        take(f[k].s);
      else
        for (std::int32_t c : { f[k].cellBefore, f[k].cellAfter })
          if (c >= 0)
            take(g.scalars[c]);
    }
    if (!any)
      return 0;
    const TransferTable::Entry e = Tf.lookup(best);
    const double a = opacityOf(Tf, e);
    rgba[0] = float(e.r * a);
    rgba[1] = float(e.g * a);
    rgba[2] = float(e.b * a);
    rgba[3] = float(a);
    return 0;
  }

private:
  const std::vector<const Grid*>& Grids;
  const TransferTable& Tf;
};

} // namespace slv
