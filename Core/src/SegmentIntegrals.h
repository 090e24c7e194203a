// The volume-rendering integral over one covered depth interval (3.1.6 and
// beyond): the formulas every kernel shares, so that kernels built for
// different effects give bit-identical pixels where they overlap.
#pragma once

#include "slv/PreIntegration.h"
#include "slv/TransferTable.h"

#include <algorithm>
#include <cmath>
#include <vector>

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

/// Pre-integrated interval of length L whose scalar runs linearly from s0
/// to s1 (Moreland-Angel partial pre-integration): split where the transfer
/// table's slope changes; on each piece extinction and colour are linear
/// along the ray and C = c_f (1 - psi) + c_b (psi - zeta) with
/// zeta = exp(-(tau_f + tau_b) / 2). `cuts` is scratch. `tint` maps each
/// piece's end colours (shading, constant over the interval); the default
/// leaves them, at no cost.
struct NoTint
{
  const TransferTable::Entry& operator()(const TransferTable::Entry& e) const { return e; }
};
template<class Tint = NoTint>
inline void compositePreIntegrated(const TransferTable& tf, const PreIntegrationTable& pre,
  double s0, double s1, double L, std::vector<double>& cuts, double C[3], double& A,
  const Tint& tint = Tint{})
{
  const auto& br = pre.breakpoints();
  const double lo = std::min(s0, s1), hi = std::max(s0, s1);
  auto first = std::upper_bound(br.begin(), br.end(), lo,
    [](double s, const PreIntegrationTable::Breakpoint& b) { return s < b.s; });
  auto last = std::lower_bound(br.begin(), br.end(), hi,
    [](const PreIntegrationTable::Breakpoint& b, double s) { return b.s < s; });
  cuts.clear();
  cuts.push_back(s0);
  if (s1 >= s0)
    for (auto it = first; it < last; ++it)
      cuts.push_back(it->s);
  else
    for (auto it = last; it-- > first;)
      cuts.push_back(it->s);
  cuts.push_back(s1);
  const double span = s1 - s0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
  {
    const double D = cuts.size() == 2 ? L : L * (cuts[k + 1] - cuts[k]) / span;
    if (!(D > 0))
      continue;
    const TransferTable::Entry lf = tf.lookup(cuts[k]), lb = tf.lookup(cuts[k + 1]);
    const TransferTable::Entry& ef = tint(lf);
    const TransferTable::Entry& eb = tint(lb);
    const double tf0 = double(ef.sigma) * D, tb = double(eb.sigma) * D;
    const double zeta = std::exp(-0.5 * (tf0 + tb));
    const double psi = pre.psi(tf0, tb);
    const double w = 1 - A;
    C[0] += w * (ef.r * (1 - psi) + eb.r * (psi - zeta));
    C[1] += w * (ef.g * (1 - psi) + eb.g * (psi - zeta));
    C[2] += w * (ef.b * (1 - psi) + eb.b * (psi - zeta));
    A += w * (1 - zeta);
  }
}

/// Opacity per unit distance of a table entry (what the transfer function
/// said before the table turned it into an extinction).
inline double opacityOf(const TransferTable& tf, const TransferTable::Entry& e)
{
  return -std::expm1(-double(e.sigma) * tf.unitDistance);
}

} // namespace slv
