#include "slv/TransferTable.h"

#include <algorithm>
#include <cmath>

namespace slv
{

TransferTable TransferTable::fromSamples(
  double lo, double hi, const float* rgb, const float* alpha, int n, double unitDistance)
{
  TransferTable t;
  t.lo = lo;
  t.hi = hi;
  t.entries.resize(n < 1 ? 1 : n);
  const double u = unitDistance > 0 ? unitDistance : 1.0;
  t.unitDistance = u;
  for (int k = 0; k < n; ++k)
    t.entries[k] = { rgb[3 * k], rgb[3 * k + 1], rgb[3 * k + 2], extinction(alpha[k], u) };
  return t;
}

float TransferTable::extinction(double alpha, double unitDistance)
{
  // alpha = 1 would be an infinite extinction; 1 - 1e-7 is opaque to well
  // below one 8-bit level over any segment longer than u / 16.
  double a = std::isfinite(alpha) ? alpha : 0.0;
  a = std::min(std::max(a, 0.0), 1.0 - 1e-7);
  return static_cast<float>(-std::log1p(-a) / unitDistance);
}

void TransferTable::setNan(double r, double g, double b, double alpha)
{
  const auto channel = [](double c)
  { return static_cast<float>(std::isfinite(c) ? std::min(std::max(c, 0.0), 1.0) : 0.0); };
  nan = { channel(r), channel(g), channel(b), extinction(alpha, unitDistance) };
}

} // namespace slv
