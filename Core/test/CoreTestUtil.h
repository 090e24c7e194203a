// Small scene builders shared by the core tests.
#pragma once

#include "slv/Renderer.h"
#include "slv/StructuredGridBuilder.h"
#include "slv/UnstructuredGridBuilder.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace slvtest
{

/// A box [lo, hi] as an n x n x n-point structured grid with scalars f(p).
inline slv::Grid boxGrid(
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
  slv::BuildReport report;
  return slv::buildStructuredGrid(std::move(in), report);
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

inline float alphaAt(const slv::Image& im, int i, int j)
{
  return im.rgba[4 * (static_cast<std::size_t>(j) * im.width + i) + 3];
}

} // namespace slvtest
