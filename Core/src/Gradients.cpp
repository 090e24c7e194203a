#include "slv/Gradients.h"

#include <cmath>

namespace slv
{

std::vector<Vec3> pointGradients(const Grid& g)
{
  if (g.cellScalars || g.surface || !g.faces || g.points.empty())
    return {};
  const std::size_t cells = g.numberOfCells();
  // Coordinates relative to the grid's centre: the volume sums cancel less.
  Vec3 origin{ 0, 0, 0 };
  if (!g.bounds.empty())
    origin = { 0.5 * (g.bounds.lo[0] + g.bounds.hi[0]), 0.5 * (g.bounds.lo[1] + g.bounds.hi[1]),
      0.5 * (g.bounds.lo[2] + g.bounds.hi[2]) };
  std::vector<Vec3> flux(cells, Vec3{ 0, 0, 0 });
  std::vector<double> volume(cells, 0.0);
  Face f;
  const auto valid = [&](std::int32_t c) { return c >= 0 && std::size_t(c) < cells; };
  for (std::size_t id = 0; id < g.faces->size(); ++id)
  {
    if (!g.faces->face(id, f))
      continue;
    const Vec3 a = g.points[f.v[0]] - origin, b = g.points[f.v[1]] - origin,
               c = g.points[f.v[2]] - origin;
    // Area vector along n = (v1 - v0) x (v2 - v0): outward for cellNeg.
    const Vec3 area = 0.5 * cross(b - a, c - a);
    const double mean = (double(g.scalars[f.v[0]]) + g.scalars[f.v[1]] + g.scalars[f.v[2]]) / 3.0;
    const double v = dot((1.0 / 3.0) * (a + b + c), area) / 3.0;
    if (valid(f.cellNeg))
    {
      flux[f.cellNeg] = flux[f.cellNeg] + mean * area;
      volume[f.cellNeg] += v;
    }
    if (valid(f.cellPos))
    {
      flux[f.cellPos] = flux[f.cellPos] - mean * area;
      volume[f.cellPos] -= v;
    }
  }
  std::vector<Vec3> sum(g.points.size(), Vec3{ 0, 0, 0 });
  std::vector<double> weight(g.points.size(), 0.0);
  for (std::size_t id = 0; id < g.faces->size(); ++id)
  {
    if (!g.faces->face(id, f))
      continue;
    for (std::int32_t cell : { f.cellPos, f.cellNeg })
    {
      if (!valid(cell) || !(std::abs(volume[cell]) > 0))
        continue;
      const double w = std::abs(volume[cell]);
      const Vec3 grad = (1.0 / volume[cell]) * flux[cell];
      for (std::uint32_t p : f.v)
      {
        sum[p] = sum[p] + w * grad;
        weight[p] += w;
      }
    }
  }
  for (std::size_t p = 0; p < sum.size(); ++p)
    if (weight[p] > 0)
      sum[p] = (1.0 / weight[p]) * sum[p];
  return sum;
}

} // namespace slv
