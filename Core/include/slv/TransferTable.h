// Colour and extinction as a function of the scalar, sampled once per change.
#pragma once

#include <algorithm>
#include <vector>

namespace slv
{

/// A sampled transfer function. The VTK layer fills it from vtkVolumeProperty
/// (colour and scalar-opacity functions, scalar opacity unit distance).
/// Opacity per unit distance alpha becomes extinction sigma = -ln(1 - alpha) / d,
/// which is what exponential homogeneous integration needs (3.1.6).
struct TransferTable
{
  struct Entry
  {
    float r, g, b, sigma;
  };
  double lo = 0, hi = 1;
  double unitDistance = 1;    ///< the opacities' unit distance (for blend modes that use opacity)
  std::vector<Entry> entries; ///< samples at lo + k (hi - lo) / (n - 1)

  /// Build from n samples of colour (rgb interleaved) and opacity per unit distance.
  static TransferTable fromSamples(
    double lo, double hi, const float* rgb, const float* alpha, int n, double unitDistance);

  /// Linear interpolation between samples, clamped at the ends (as VTK's
  /// transfer functions clamp).
  Entry lookup(double s) const
  {
    const int n = static_cast<int>(entries.size());
    double t = (hi > lo) ? (s - lo) / (hi - lo) * (n - 1) : 0.0;
    if (!(t > 0)) // also catches NaN
      return entries.front();
    if (t >= n - 1)
      return entries.back();
    const int i = static_cast<int>(t);
    const float f = static_cast<float>(t - i);
    const Entry& a = entries[i];
    const Entry& b = entries[i + 1];
    return { a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b),
      a.sigma + f * (b.sigma - a.sigma) };
  }
};

} // namespace slv
