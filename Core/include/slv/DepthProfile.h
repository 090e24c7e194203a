// Each ray's volume as a function of depth, so that any depth range of it
// can be composited on its own: what depth peeling with translucent
// geometry needs (VTK's dual depth peeling composites each pixel's volume
// between the depths of the surfaces it peels, several times a frame, from
// one render).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace slv
{

/// The volume composited in front of view depth `depth` on one ray, as its
/// optical depth tau = -ln(1 - alpha) and its mean colour C / alpha (C
/// premultiplied; where alpha is 0, that of the knot behind). Through a homogeneous interval tau is
/// linear in depth and the mean colour constant, so these, not C and alpha,
/// are what is interpolated between knots.
struct ProfileKnot
{
  float depth = 0, tau = 0, r = 0, g = 0, b = 0;
};

/// The largest optical depth a knot keeps: alpha = 1 - 1e-13.
constexpr float kMaxProfileTau = 30.0f;
/// A profile's knots interpolate the exact ones (one per interval end and
/// one each side of a surface) within this much in tau and mean colour ...
constexpr double kProfileTolerance = 1.0 / 1024;
/// ... unless a ray needs more knots than this: its tolerance then doubles
/// until they fit.
constexpr std::size_t kMaxProfileKnots = 16;

/// Every ray's profile (RenderSettings::depthProfile), row 0 at the bottom.
struct DepthProfile
{
  int width = 0, height = 0;
  /// Pixel p's knots are knots[offsets[p]] .. knots[offsets[p + 1] - 1], in
  /// depth order; a pixel without any has no volume.
  std::vector<std::uint32_t> offsets;
  std::vector<ProfileKnot> knots;
  /// The largest tolerance any ray needed (kProfileTolerance or a doubling).
  double tolerance = 0;

  /// Optical depth and premultiplied colour of pixel p's volume in front of
  /// view depth z (linear between knots).
  void at(std::size_t p, double z, double& tau, double C[3]) const;
  /// Premultiplied RGBA of pixel p's volume between view depths a and b,
  /// composited alone (as if the ray began at a); 0 unless a < b.
  void segment(std::size_t p, double a, double b, float rgba[4]) const;
};

/// Appends to `out` the fewest knots (a greedy pass) whose linear
/// interpolation in depth is within `tolerance` of each of raw[0..n) in tau
/// and in each colour channel, keeping the first and last; a knot at the
/// depth of the one before (a surface's step) is always kept. The
/// tolerance doubles until at most maxKnots (>= 2) are needed; returns the
/// tolerance used.
double simplifyProfile(const ProfileKnot* raw, std::size_t n, double tolerance,
  std::size_t maxKnots, std::vector<ProfileKnot>& out);

} // namespace slv
