// Small scene builders shared by the core tests.
#pragma once

#include "slv/Renderer.h"
#include "slv/StructuredGridBuilder.h"
#include "slv/UnstructuredGridBuilder.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

namespace slvtest
{

/// A box [lo, hi] as an n x n x n-point structured input with scalars f(p).
inline slv::StructuredInput boxInput(
  slv::Vec3 lo, slv::Vec3 hi, int n,
  const std::function<double(const slv::Vec3&)>& f = [](const slv::Vec3&) { return 1.0; })
{
  slv::StructuredInput in;
  in.dims = { n, n, n };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double t[3] = { double(i) / (n - 1), double(j) / (n - 1), double(k) / (n - 1) };
        slv::Vec3 p{ lo.x + t[0] * (hi.x - lo.x), lo.y + t[1] * (hi.y - lo.y),
          lo.z + t[2] * (hi.z - lo.z) };
        in.points.push_back(p);
        in.scalars.push_back(static_cast<float>(f(p)));
      }
  return in;
}

/// boxInput, built.
inline slv::Grid boxGrid(
  slv::Vec3 lo, slv::Vec3 hi, int n,
  const std::function<double(const slv::Vec3&)>& f = [](const slv::Vec3&) { return 1.0; })
{
  slv::BuildReport report;
  return slv::buildStructuredGrid(boxInput(lo, hi, n, f), report);
}

/// The box [lo, hi] as an m x m x m lattice of cubes, each cut into the six
/// Kuhn tetrahedra around its main diagonal (conforming across cubes), with
/// interior points moved by `jitter` (a fixed-seed random sub-pixel offset);
/// scalar `field` (constant 0.5 when none): the unstructured input.
inline slv::UnstructuredInput kuhnTetsInput(slv::Vec3 lo, slv::Vec3 hi, int m, double jitter,
  unsigned seed, const std::function<double(const slv::Vec3&)>& field = nullptr)
{
  slv::UnstructuredInput in;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  auto id = [m](int i, int j, int k) { return std::int64_t((k * (m + 1) + j) * (m + 1) + i); };
  for (int k = 0; k <= m; ++k)
    for (int j = 0; j <= m; ++j)
      for (int i = 0; i <= m; ++i)
      {
        slv::Vec3 p{ lo.x + (hi.x - lo.x) * i / m, lo.y + (hi.y - lo.y) * j / m,
          lo.z + (hi.z - lo.z) * k / m };
        const bool interior = i > 0 && i < m && j > 0 && j < m && k > 0 && k < m;
        if (interior && jitter > 0)
          p = p + slv::Vec3{ u(rng), u(rng), u(rng) };
        in.points.push_back(p);
        in.scalars.push_back(field ? static_cast<float>(field(p)) : 0.5f);
      }
  in.offsets.push_back(0);
  static const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
    { 2, 1, 0 } };
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        for (const auto& p : perms)
        {
          int c[3] = { i, j, k };
          in.shapes.push_back(slv::CellShape::Tetra);
          in.connectivity.push_back(id(c[0], c[1], c[2]));
          for (int s = 0; s < 2; ++s)
          {
            ++c[p[s]];
            in.connectivity.push_back(id(c[0], c[1], c[2]));
          }
          in.connectivity.push_back(id(i + 1, j + 1, k + 1));
          in.offsets.push_back(static_cast<std::int64_t>(in.connectivity.size()));
        }
  return in;
}

/// kuhnTetsInput, built.
inline slv::Grid kuhnTets(slv::Vec3 lo, slv::Vec3 hi, int m, double jitter, unsigned seed,
  const std::function<double(const slv::Vec3&)>& field = nullptr)
{
  slv::BuildReport report;
  return slv::buildUnstructuredGrid(kuhnTetsInput(lo, hi, m, jitter, seed, field), report);
}

/// A box of one grid whose scalar is linear, s(p) = s0 + g.p, in a transfer
/// function whose extinction is linear in s, sigma(s) = a + b s
/// (linearExtinction). Along any chord s is linear, so the optical depth is
/// the chord's length times sigma at its midpoint: a closed form for any
/// part of any ray.
struct LinearMedium
{
  slv::Vec3 lo, hi;
  double s0;
  slv::Vec3 g;
  double s(const slv::Vec3& p) const { return s0 + dot(g, p); }
};
constexpr double kSigmaA = 0.3, kSigmaB = 1.2; // sigma(s) = a + b s on [0, 1]

inline slv::TransferTable linearExtinction()
{
  const float rgb[6] = { 1, 1, 1, 1, 1, 1 };
  const float a[2] = { static_cast<float>(-std::expm1(-kSigmaA)),
    static_cast<float>(-std::expm1(-(kSigmaA + kSigmaB))) };
  return slv::TransferTable::fromSamples(0.0, 1.0, rgb, a, 2, 1.0);
}

/// The part [t0, t1] of ray o + t d (t the view depth) inside box [lo, hi],
/// with t >= tStart and on the kept side of every plane; false when empty.
inline bool chordRange(const slv::Vec3& lo, const slv::Vec3& hi, const slv::Vec3& o,
  const slv::Vec3& d, double tStart, const std::vector<slv::Plane>& planes, double& t0, double& t1)
{
  const double o3[3] = { o.x, o.y, o.z }, d3[3] = { d.x, d.y, d.z };
  const double l3[3] = { lo.x, lo.y, lo.z }, h3[3] = { hi.x, hi.y, hi.z };
  t0 = tStart;
  t1 = 1e300;
  for (int k = 0; k < 3; ++k)
  {
    if (d3[k] == 0)
    {
      if (o3[k] < l3[k] || o3[k] > h3[k])
        return false;
      continue;
    }
    double ta = (l3[k] - o3[k]) / d3[k], tb = (h3[k] - o3[k]) / d3[k];
    if (ta > tb)
      std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  for (const slv::Plane& p : planes)
  {
    // n . (o + t d - origin) >= 0
    const double a = dot(d, p.normal), b = dot(o - p.origin, p.normal);
    if (a == 0)
    {
      if (b < 0)
        return false;
      continue;
    }
    if (a > 0)
      t0 = std::max(t0, -b / a);
    else
      t1 = std::min(t1, -b / a);
  }
  return t1 > t0;
}

/// Optical depth of ray o + t d through the medium's box for t >= tStart,
/// on the kept side of `planes`.
inline double chordDepth(const LinearMedium& m, const slv::Vec3& o, const slv::Vec3& d,
  double tStart, const std::vector<slv::Plane>& planes = {})
{
  double t0, t1;
  if (!chordRange(m.lo, m.hi, o, d, tStart, planes, t0, t1))
    return 0;
  const slv::Vec3 mid = o + (0.5 * (t0 + t1)) * d;
  return std::sqrt(dot(d, d)) * (t1 - t0) * (kSigmaA + kSigmaB * m.s(mid));
}

/// Constant-colour transfer function with opacity `alpha` per unit distance 1.
inline slv::TransferTable constantTable(float alpha, float r = 1, float g = 1, float b = 1)
{
  const float rgb[6] = { r, g, b, r, g, b };
  const float a[2] = { alpha, alpha };
  return slv::TransferTable::fromSamples(0.0, 1.0, rgb, a, 2, 1.0);
}

/// Orthographic camera looking down -z at the centre of [-1,1]^2, with the
/// viewport of w x h pixels covering [-1,1] in y.
inline slv::Camera orthoCamera()
{
  slv::Camera c;
  c.position = { 0, 0, 10 };
  c.focalPoint = { 0, 0, 0 };
  c.viewUp = { 0, 1, 0 };
  c.parallel = true;
  c.parallelScale = 1.0;
  return c;
}

inline slv::Image renderGrids(const std::vector<const slv::Grid*>& grids, const slv::Camera& cam,
  int w, int h, const slv::TransferTable& tf, slv::RenderSettings settings = {},
  slv::RenderStats* statsOut = nullptr, const double* depth = nullptr)
{
  slv::ScreenTransform xf(cam, w, h, w, h, { 0, 0, 0 });
  slv::Image img;
  slv::RenderStats stats;
  slv::Renderer().render(grids, xf, tf, settings, depth, img, stats);
  if (statsOut)
    *statsOut = stats;
  return img;
}

inline float alphaAt(const slv::Image& im, int i, int j)
{
  return im.rgba[4 * (static_cast<std::size_t>(j) * im.width + i) + 3];
}

/// Largest |alpha - expected| over an n x n image covering [-1, 1]^2 of a
/// box whose projection is the square |x|, |y| < 0.5: `inside` within it,
/// 0 outside; pixels within 0.01 of the square's edge (in or out by the
/// fill rule) are not counted.
inline double squareAlphaError(const slv::Image& im, double inside)
{
  const int n = im.width;
  double worst = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const double x = -1 + 2.0 * (i + 0.5) / n, y = -1 + 2.0 * (j + 0.5) / n;
      const bool in = std::abs(x) < 0.49 && std::abs(y) < 0.49;
      const bool out = std::abs(x) > 0.51 || std::abs(y) > 0.51;
      if (in || out)
        worst = std::max(worst, std::abs(alphaAt(im, i, j) - (in ? inside : 0.0)));
    }
  return worst;
}

/// The ray through pixel point (i, j) of a w x h image as o + t d, t the
/// view depth, built as ScreenTransform builds its camera frame (the view
/// angle and parallel scale span the height).
inline void pixelRay(
  const slv::Camera& c, int w, int h, double i, double j, slv::Vec3& o, slv::Vec3& d)
{
  using slv::Vec3;
  Vec3 dir = c.focalPoint - c.position;
  dir = (1.0 / std::sqrt(dot(dir, dir))) * dir;
  Vec3 right = cross(dir, c.viewUp);
  right = (1.0 / std::sqrt(dot(right, right))) * right;
  const Vec3 up = cross(right, dir);
  o = c.position;
  d = dir;
  const double x = i + 0.5 - 0.5 * w, y = j + 0.5 - 0.5 * h;
  if (c.parallel)
  {
    const double ppu = 0.5 * h / c.parallelScale;
    o = c.position + (x / ppu) * right + (y / ppu) * up;
  }
  else
  {
    const double f = 0.5 * h / std::tan(0.5 * c.viewAngle * M_PI / 180);
    d = dir + (x / f) * right + (y / f) * up;
  }
}

/// The ray of pixel (i, j) of an n x n image.
inline void pixelRay(const slv::Camera& c, int n, int i, int j, slv::Vec3& o, slv::Vec3& d)
{
  pixelRay(c, n, n, i, j, o, d);
}

struct ChordComparison
{
  double worst = 0;
  slv::RenderStats stats;
  slv::Image image;
};

/// Renders `grids` (the media of `media`, one per grid) under Sum with
/// homogeneous integration (exact here: sigma is linear along every
/// interval) from camera c on a 48 x 48 image, and compares every pixel
/// with 1 - exp(-sum of the optical depths) from the near plane on, on the
/// kept side of settings.clipPlanes.
inline ChordComparison compareWithChords(const std::vector<const slv::Grid*>& grids,
  const std::vector<LinearMedium>& media, const slv::Camera& c, slv::RenderSettings rs)
{
  const int n = 48;
  rs.overlap = slv::OverlapPolicy::Sum;
  rs.integration = slv::IntegrationMethod::Homogeneous;
  rs.earlyTerminationOpacity = 1.0;
  ChordComparison r;
  r.image = renderGrids(grids, c, n, n, linearExtinction(), rs, &r.stats);
  // ScreenTransform's default near plane: 1e-9 of the larger of the distances
  // to the scene centre (0 here) and to the focal point.
  const slv::Vec3 toFocal = c.focalPoint - c.position;
  const double scale =
    std::max(std::sqrt(dot(c.position, c.position)), std::sqrt(dot(toFocal, toFocal)));
  const double nearT = c.parallel ? std::max(0.0, c.nearClip) : std::max(1e-9 * scale, c.nearClip);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      slv::Vec3 o, d;
      pixelRay(c, n, i, j, o, d);
      double tau = 0;
      for (const LinearMedium& m : media)
        tau += chordDepth(m, o, d, nearT, rs.clipPlanes);
      r.worst = std::max(r.worst, std::abs(double(alphaAt(r.image, i, j)) + std::expm1(-tau)));
    }
  return r;
}

/// Largest difference of any channel of two images of one size.
inline double maxAbsDiff(const slv::Image& a, const slv::Image& b)
{
  double m = 0;
  for (std::size_t k = 0; k < a.rgba.size(); ++k)
    m = std::max(m, double(std::abs(a.rgba[k] - b.rgba[k])));
  return m;
}

/// Root mean square difference over all channels.
inline double rms(const slv::Image& a, const slv::Image& b)
{
  double s = 0;
  for (std::size_t k = 0; k < a.rgba.size(); ++k)
    s += double(a.rgba[k] - b.rgba[k]) * (a.rgba[k] - b.rgba[k]);
  return std::sqrt(s / std::max<std::size_t>(1, a.rgba.size()));
}

} // namespace slvtest
