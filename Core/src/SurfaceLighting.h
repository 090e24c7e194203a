// Per-point lighting of embedded surfaces (thesis 3.1.7).
#pragma once

#include "Phong.h"

#include "slv/Grid.h"

#include <algorithm>

namespace slv
{

/// The lit colour of point p of surface s seen along `view` (unit, towards
/// the eye), by VTK's Phong model with the point's colour as ambient and
/// diffuse colour: ambient c + diffuse c sum_l colour_l (n . l)+ + specular
/// specularColour sum_l colour_l ((n . h_l)+)^power, each channel clamped to
/// [0, 1]; alpha is the point's times the material's opacity. Two-sided: the
/// normal is turned towards the eye. Computed once per point and frame, then
/// interpolated over the triangles like the scalars (Gouraud shading).
inline Rgba litPoint(
  const Surface& s, std::size_t p, const Vec3& view, const std::vector<Light>& lights)
{
  const SurfaceMaterial& m = s.material;
  const Rgba base = s.pointColoured() ? s.colours[p] : m.colour;
  Vec3 n = s.normals[p];
  if (dot(n, view) < 0)
    n = -1.0 * n;
  double diffuse[3] = { 0, 0, 0 }, specular[3] = { 0, 0, 0 };
  if (dot(n, n) > 0)
    phongSums(n, view, lights, m.specularPower, diffuse, specular);
  const double c[3] = { base.r, base.g, base.b };
  const double sc[3] = { m.specularColour.x, m.specularColour.y, m.specularColour.z };
  double out[3];
  const auto unit = [](double v) { return v > 0 ? std::min(v, 1.0) : 0.0; }; // NaN -> 0
  for (int k = 0; k < 3; ++k)
    out[k] =
      unit(m.ambient * c[k] + m.diffuse * c[k] * diffuse[k] + m.specular * sc[k] * specular[k]);
  return { out[0], out[1], out[2], unit(base.a * m.opacity) };
}

} // namespace slv
