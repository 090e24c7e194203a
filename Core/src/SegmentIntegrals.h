// The volume-rendering integral over one covered depth interval (3.1.6 and
// beyond): the formulas every kernel shares, so that kernels built for
// different effects give bit-identical pixels where they overlap.
#pragma once

#include "slv/PreIntegration.h"
#include "slv/TransferTable.h"

#include <algorithm>
#include <cmath>

namespace slv
{

/// Exponential homogeneous integration of one sample over `length`, front
/// to back into premultiplied (C, A): alpha = 1 - exp(-sigma L), emitted
/// colour c alpha (3.1.6).
inline void compositeHomogeneous(
  const TransferTable::Entry& smp, double length, double C[3], double& A)
{
  const double a = -std::expm1(-double(smp.sigma) * length);
  const double w = (1 - A) * a;
  C[0] += w * smp.r;
  C[1] += w * smp.g;
  C[2] += w * smp.b;
  A += w;
}

/// One linear piece of a pre-integrated interval: end entries ef, eb (after
/// tinting) over distance D, front to back into (C, A) with
/// C = c_f (1 - psi) + c_b (psi - zeta), opacity 1 - zeta.
inline void compositePiece(const TransferTable::Entry& ef, const TransferTable::Entry& eb, double D,
  const PreIntegrationTable& pre, double C[3], double& A)
{
  const double tf = double(ef.sigma) * D, tb = double(eb.sigma) * D;
  const double y = 0.5 * (tf + tb);
  // 1 - exp(-y) by its series where the piece is thin (error below y^8 / 8!,
  // 6e-11 at the bound; no libm call and no cancellation), as psi's.
  const double opacity =
    y <= PreIntegrationTable::kSeriesDepth
      ? y * (1 + y * (-1.0 / 2 +
                       y * (1.0 / 6 + y * (-1.0 / 24 + y * (1.0 / 120 + y * (-1.0 / 720 +
                                                                              y * (1.0 / 5040)))))))
      : -std::expm1(-y);
  const double zeta = 1 - opacity;
  const double psi = pre.psi(tf, tb);
  const double w = 1 - A;
  C[0] += w * (ef.r * (1 - psi) + eb.r * (psi - zeta));
  C[1] += w * (ef.g * (1 - psi) + eb.g * (psi - zeta));
  C[2] += w * (ef.b * (1 - psi) + eb.b * (psi - zeta));
  A += w * opacity;
}

/// Pre-integrated interval of length L whose scalar runs linearly from s0
/// to s1 (Moreland-Angel partial pre-integration): split where the transfer
/// table's slope changes; on each piece extinction and colour are linear
/// along the ray (compositePiece). `tint` maps each piece's end colours
/// (shading, constant over the interval); the default leaves them, at no
/// cost.
struct NoTint
{
  const TransferTable::Entry& operator()(const TransferTable::Entry& e) const { return e; }
};
/// The same with the table's entries at s0 and s1 already looked up (e0,
/// e1): a kernel walking one grid's crossings reuses each crossing's entry
/// for the next interval.
template<class Tint = NoTint>
inline void compositePreIntegrated(const PreIntegrationTable& pre, double s0,
  const TransferTable::Entry& e0, double s1, const TransferTable::Entry& e1, double L, double C[3],
  double& A, const Tint& tint = Tint{})
{
  const auto& br = pre.breakpoints();
  const double lo = std::min(s0, s1), hi = std::max(s0, s1);
  // Breakpoints strictly inside (lo, hi): [first, last).
  const auto first = std::upper_bound(br.begin(), br.end(), lo,
    [](double s, const PreIntegrationTable::Breakpoint& b) { return s < b.s; });
  const auto last = std::lower_bound(first, br.end(), hi,
    [](const PreIntegrationTable::Breakpoint& b, double s) { return b.s < s; });
  if (first >= last)
  {
    if (L > 0)
      compositePiece(tint(e0), tint(e1), L, pre, C, A);
    return;
  }
  // The pieces in ray order, each ending on a breakpoint's own table entry.
  const double perScalar = L / (s1 - s0);
  double sPrev = s0;
  TransferTable::Entry ePrev = e0;
  const auto step = [&](double s, const TransferTable::Entry& e)
  {
    const double D = perScalar * (s - sPrev);
    if (D > 0)
      compositePiece(tint(ePrev), tint(e), D, pre, C, A);
    sPrev = s;
    ePrev = e;
  };
  if (s1 >= s0)
    for (auto it = first; it < last; ++it)
      step(it->s, it->e);
  else
    for (auto it = last; it-- > first;)
      step(it->s, it->e);
  step(s1, e1);
}

template<class Tint = NoTint>
inline void compositePreIntegrated(const TransferTable& tf, const PreIntegrationTable& pre,
  double s0, double s1, double L, double C[3], double& A, const Tint& tint = Tint{})
{
  compositePreIntegrated(pre, s0, tf.lookup(s0), s1, tf.lookup(s1), L, C, A, tint);
}

/// Opacity per unit distance of a table entry (what the transfer function
/// said before the table turned it into an extinction).
inline double opacityOf(const TransferTable& tf, const TransferTable::Entry& e)
{
  return -std::expm1(-double(e.sigma) * tf.unitDistance);
}

} // namespace slv
