#include "slv/SurfaceBuilder.h"

#include <algorithm>
#include <cmath>

namespace slv
{
namespace
{
bool finite(const Vec3& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

double unit01(double v)
{
  return v > 0 ? std::min(v, 1.0) : 0.0; // NaN -> 0
}
} // namespace

Grid buildSurface(SurfaceInput in, BuildReport& report)
{
  Grid g;
  g.faces = std::make_unique<ExplicitFaceSet>(std::vector<Face>{});
  const std::size_t np = in.points.size();
  if ((!in.colours.empty() && in.colours.size() != np) ||
      (!in.normals.empty() && in.normals.size() != np))
  {
    report.error = "surface colours or normals do not match the points";
    return g;
  }
  for (const auto& t : in.triangles)
    for (std::int64_t v : t)
      if (v < 0 || static_cast<std::size_t>(v) >= np)
      {
        report.error = "a surface polygon refers to a point that does not exist";
        return g;
      }
  std::vector<unsigned char> ok(np);
  for (std::size_t p = 0; p < np; ++p)
  {
    ok[p] = finite(in.points[p]);
    report.invalidPoints += !ok[p];
  }

  // Triangles kept, and each point's area-weighted normal (|n| = 2 area).
  std::vector<Face> faces;
  std::vector<Vec3> summed(np, Vec3{ 0, 0, 0 });
  for (const auto& t : in.triangles)
  {
    const std::uint32_t v[3] = { std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2]) };
    if (!ok[v[0]] || !ok[v[1]] || !ok[v[2]])
      continue;
    const Vec3& a = in.points[v[0]];
    const Vec3 n = cross(in.points[v[1]] - a, in.points[v[2]] - a);
    const double len2 = dot(n, n);
    if (!(len2 > 0) || !std::isfinite(len2))
    {
      ++report.degenerateCells;
      continue;
    }
    faces.push_back({ { v[0], v[1], v[2] }, -1, -1 }); // no cell on either side
    for (std::uint32_t k : v)
      summed[k] = summed[k] + n;
  }

  auto s = std::make_unique<Surface>();
  s->normals.resize(np);
  for (std::size_t p = 0; p < np; ++p)
  {
    Vec3 n = in.normals.empty() ? Vec3{ 0, 0, 0 } : in.normals[p];
    double len = std::sqrt(dot(n, n));
    if (!(len > 0) || !std::isfinite(len))
    {
      n = summed[p];
      len = std::sqrt(dot(n, n));
    }
    s->normals[p] = len > 0 && std::isfinite(len) ? (1.0 / len) * n : Vec3{ 0, 0, 0 };
  }
  if (!in.colours.empty())
  {
    s->colourAlphaMax = 0;
    for (Rgba& c : in.colours)
    {
      c = { unit01(c.r), unit01(c.g), unit01(c.b), unit01(c.a) };
      s->colourAlphaMax = std::max(s->colourAlphaMax, c.a);
    }
    s->colours = std::move(in.colours);
  }
  for (std::size_t p = 0; p < np; ++p)
    if (ok[p])
      g.bounds.add(in.points[p]);
  g.points = std::move(in.points);
  g.scalars.assign(np, 0.0f);
  g.faces = std::make_unique<ExplicitFaceSet>(std::move(faces));
  g.surface = std::move(s);
  return g;
}

} // namespace slv
