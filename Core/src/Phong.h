// The Phong model's light sums, shared by volume shading and surfaces.
#pragma once

#include "slv/Renderer.h"

#include <cmath>
#include <vector>

namespace slv
{

/// For unit normal n and unit vector `view` towards the eye: per channel,
/// diffuse = sum_l colour_l (n . l)+ and specular = sum_l colour_l
/// ((n . h_l)+)^power with h_l the unit half vector of l and view. A light
/// behind the surface (n . l <= 0) adds nothing to either.
inline void phongSums(const Vec3& n, const Vec3& view, const std::vector<Light>& lights,
  double power, double diffuse[3], double specular[3])
{
  diffuse[0] = diffuse[1] = diffuse[2] = 0;
  specular[0] = specular[1] = specular[2] = 0;
  for (const Light& l : lights)
  {
    const double nl = dot(n, l.direction);
    if (!(nl > 0))
      continue;
    const double c[3] = { l.colour.x, l.colour.y, l.colour.z };
    const Vec3 h = l.direction + view;
    const double hl = std::sqrt(dot(h, h));
    const double nh = hl > 0 ? dot(n, (1.0 / hl) * h) : 0.0;
    const double spec = nh > 0 ? std::pow(nh, power) : 0.0;
    for (int k = 0; k < 3; ++k)
    {
      diffuse[k] += c[k] * nl;
      specular[k] += c[k] * spec;
    }
  }
}

} // namespace slv
