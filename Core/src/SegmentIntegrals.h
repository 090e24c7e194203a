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

/// 1 - exp(-y) by its series, for thin pieces (y <= kSeriesDepth; error
/// below y^8 / 8!, 6e-11 at the bound; no libm call and no cancellation).
inline double thinOpacity(double y)
{
  return y *
         (1 + y * (-1.0 / 2 +
                    y * (1.0 / 6 + y * (-1.0 / 24 +
                                         y * (1.0 / 120 + y * (-1.0 / 720 + y * (1.0 / 5040)))))));
}

/// Is a piece of mean optical depth y thin: taken by the series (opacity
/// and psi alike)? False for NaN.
inline bool isThin(double y)
{
  return y <= PreIntegrationTable::kSeriesDepth;
}

/// What one linear piece adds, before the transmittance in front of it:
/// its opacity 1 - zeta and colour c_f (1 - psi) + c_b (psi - zeta), from
/// its end entries ef, eb and optical depths tf, tb. Thin: by the series
/// (no branch, no call: PieceBatch runs it in a vectorised loop), else by
/// expm1 and the psi table.
struct PieceTerms
{
  double opacity, r, g, b;
};
template<bool Thin>
inline PieceTerms pieceTerms(const TransferTable::Entry& ef, const TransferTable::Entry& eb,
  double tf, double tb, const PreIntegrationTable& pre)
{
  const double y = 0.5 * (tf + tb);
  double opacity, psi;
  if constexpr (Thin)
  {
    opacity = thinOpacity(y);
    psi = PreIntegrationTable::psiSeries(tf, tb);
  }
  else
  {
    opacity = -std::expm1(-y);
    psi = pre.psiTable(tf, tb);
  }
  const double zeta = 1 - opacity;
  return { opacity, ef.r * (1 - psi) + eb.r * (psi - zeta), ef.g * (1 - psi) + eb.g * (psi - zeta),
    ef.b * (1 - psi) + eb.b * (psi - zeta) };
}

/// One linear piece of a pre-integrated interval: end entries ef, eb (after
/// tinting) over distance D, front to back into (C, A).
inline void compositePiece(const TransferTable::Entry& ef, const TransferTable::Entry& eb, double D,
  const PreIntegrationTable& pre, double C[3], double& A)
{
  const double tf = double(ef.sigma) * D, tb = double(eb.sigma) * D;
  const PieceTerms t = isThin(0.5 * (tf + tb)) ? pieceTerms<true>(ef, eb, tf, tb, pre)
                                               : pieceTerms<false>(ef, eb, tf, tb, pre);
  const double w = 1 - A;
  C[0] += w * t.r;
  C[1] += w * t.g;
  C[2] += w * t.b;
  A += w * t.opacity;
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
/// The pieces of a pre-integrated interval of length L whose scalar runs
/// from s0 (table entry e0) to s1 (e1): emit(ef, eb, D) for each piece of
/// positive length D, in ray order, each ending on a breakpoint's own
/// table entry.
template<class Emit>
inline void forEachPiece(const PreIntegrationTable& pre, double s0, const TransferTable::Entry& e0,
  double s1, const TransferTable::Entry& e1, double L, Emit&& emit)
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
      emit(e0, e1, L);
    return;
  }
  const double perScalar = L / (s1 - s0);
  double sPrev = s0;
  TransferTable::Entry ePrev = e0;
  const auto step = [&](double s, const TransferTable::Entry& e)
  {
    const double D = perScalar * (s - sPrev);
    if (D > 0)
      emit(ePrev, e, D);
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

/// The same with the table's entries at s0 and s1 already looked up (e0,
/// e1), composited piece by piece: a kernel walking one grid's crossings
/// reuses each crossing's entry for the next interval.
template<class Tint = NoTint>
inline void compositePreIntegrated(const PreIntegrationTable& pre, double s0,
  const TransferTable::Entry& e0, double s1, const TransferTable::Entry& e1, double L, double C[3],
  double& A, const Tint& tint = Tint{})
{
  forEachPiece(pre, s0, e0, s1, e1, L,
    [&](const TransferTable::Entry& ef, const TransferTable::Entry& eb, double D)
    { compositePiece(tint(ef), tint(eb), D, pre, C, A); });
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
