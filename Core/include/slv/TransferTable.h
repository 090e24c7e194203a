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
  /// What a NaN scalar maps to: the colour map's NaN colour, and its NaN
  /// opacity taken per unit distance (vtkColorTransferFunction's NanColor
  /// and NanOpacity). Transparent by default: nothing NaN shows.
  Entry nan{ 0, 0, 0, 0 };

  /// Extinction of an opacity per unit distance `alpha` (clamped to [0, 1),
  /// non-finite as 0): sigma = -ln(1 - alpha) / unitDistance.
  static float extinction(double alpha, double unitDistance);
  /// Set `nan` from a colour (clamped to [0, 1], non-finite as 0) and an
  /// opacity per unit distance.
  void setNan(double r, double g, double b, double alpha);

  /// Build from n samples of colour (rgb interleaved) and opacity per unit distance.
  static TransferTable fromSamples(
    double lo, double hi, const float* rgb, const float* alpha, int n, double unitDistance);

  /// Linear interpolation between samples, clamped at the ends (as VTK's
  /// transfer functions clamp); `nan` for NaN.
  Entry lookup(double s) const
  {
    const int n = static_cast<int>(entries.size());
    double t = (hi > lo) ? (s - lo) / (hi - lo) * (n - 1) : 0.0;
    if (!(t > 0)) // also catches NaN: the one test on the common path
      return s == s ? entries.front() : nan;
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
