#include "slv/DepthProfile.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slv
{

namespace
{
float channel(const ProfileKnot& k, int c)
{
  switch (c)
  {
    case 0:
      return k.tau;
    case 1:
      return k.r;
    case 2:
      return k.g;
    default:
      return k.b;
  }
}

/// One greedy pass at a fixed tolerance: from each kept knot (the anchor),
/// extend the segment while its end's slope stays inside every channel's
/// cone of slopes that pass within tolerance of the knots it skips.
void simplifyOnce(const ProfileKnot* raw, std::size_t n, double tol, std::vector<ProfileKnot>& out)
{
  out.push_back(raw[0]);
  std::size_t anchor = 0;
  const double inf = std::numeric_limits<double>::infinity();
  double lo[4], hi[4];
  const auto reset = [&]()
  {
    std::fill(lo, lo + 4, -inf);
    std::fill(hi, hi + 4, inf);
  };
  reset();
  for (std::size_t j = 1; j < n; ++j)
  {
    const ProfileKnot& a = raw[anchor];
    const double dd = double(raw[j].depth) - a.depth;
    bool fits = dd > 0;
    for (int c = 0; c < 4 && fits; ++c)
    {
      const double s = (channel(raw[j], c) - channel(a, c)) / dd;
      fits = s >= lo[c] && s <= hi[c];
    }
    if (!fits)
    {
      if (j - 1 != anchor)
        out.push_back(raw[j - 1]);
      anchor = j - 1;
      reset();
      if (!(double(raw[j].depth) - raw[anchor].depth > 0))
      {
        // A step: both sides are knots.
        out.push_back(raw[j]);
        anchor = j;
        continue;
      }
    }
    const ProfileKnot& b = raw[anchor];
    const double d = double(raw[j].depth) - b.depth;
    for (int c = 0; c < 4; ++c)
    {
      const double v = channel(raw[j], c) - channel(b, c);
      lo[c] = std::max(lo[c], (v - tol) / d);
      hi[c] = std::min(hi[c], (v + tol) / d);
    }
  }
  if (anchor != n - 1)
    out.push_back(raw[n - 1]);
}
} // namespace

double simplifyProfile(const ProfileKnot* raw, std::size_t n, double tolerance,
  std::size_t maxKnots, std::vector<ProfileKnot>& out)
{
  if (n == 0)
    return tolerance;
  maxKnots = std::max<std::size_t>(maxKnots, 2);
  const std::size_t start = out.size();
  double tol = tolerance > 0 ? tolerance : kProfileTolerance;
  for (;;)
  {
    out.resize(start);
    simplifyOnce(raw, n, tol, out);
    // Steps (surfaces) are always kept, so past a tolerance of 2 (more than
    // any channel spans but tau) only they and the ends can be left: then
    // keep the first maxKnots - 1 and the last.
    if (out.size() - start <= maxKnots)
      return tol;
    if (tol > 64)
    {
      const ProfileKnot last = out.back();
      out.resize(start + maxKnots - 1);
      out.push_back(last);
      return tol;
    }
    tol *= 2;
  }
}

void DepthProfile::at(std::size_t p, double z, double& tau, double C[3]) const
{
  tau = 0;
  C[0] = C[1] = C[2] = 0;
  if (p + 1 >= offsets.size())
    return;
  const ProfileKnot* k = knots.data() + offsets[p];
  const std::size_t n = offsets[p + 1] - offsets[p];
  if (n == 0 || !(z >= k[0].depth))
    return;
  // The last knot at or in front of z; a step's far side wins.
  std::size_t i = n - 1;
  while (i > 0 && k[i].depth > z)
    --i;
  double t = 0;
  if (i + 1 < n)
    t = (z - k[i].depth) / (double(k[i + 1].depth) - k[i].depth);
  const ProfileKnot& a = k[i];
  const ProfileKnot& b = i + 1 < n ? k[i + 1] : k[i];
  tau = a.tau + t * (double(b.tau) - a.tau);
  const double alpha = -std::expm1(-tau);
  C[0] = alpha * (a.r + t * (double(b.r) - a.r));
  C[1] = alpha * (a.g + t * (double(b.g) - a.g));
  C[2] = alpha * (a.b + t * (double(b.b) - a.b));
}

void DepthProfile::segment(std::size_t p, double a, double b, float rgba[4]) const
{
  rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0;
  if (!(a < b))
    return;
  double ta, tb, ca[3], cb[3];
  at(p, a, ta, ca);
  at(p, b, tb, cb);
  // What lies in front of a dims [a, b] by T(a); composited alone it is
  // undimmed: divide by T(a), where any is left.
  const double Ta = std::exp(-ta);
  if (!(Ta > 0))
    return;
  const double alpha = std::max(0.0, -std::expm1(-(tb - ta)));
  for (int c = 0; c < 3; ++c)
    rgba[c] = float(std::clamp((cb[c] - ca[c]) / Ta, 0.0, alpha));
  rgba[3] = float(alpha);
}

} // namespace slv
