#include "OracleBoxClip.h"

#include <algorithm>
#include <utility>

namespace slvoracle
{
bool ClipToBox(const Ray& ray, const double* b, double& tMin, double& tMax)
{
  for (int a = 0; a < 3; ++a)
  {
    const double o = ray.origin[a], d = ray.dir[a];
    if (d == 0)
    {
      if (o < b[2 * a] || o > b[2 * a + 1])
        return false;
      continue;
    }
    double ta = (b[2 * a] - o) / d, tb = (b[2 * a + 1] - o) / d;
    if (ta > tb)
      std::swap(ta, tb);
    tMin = std::max(tMin, ta);
    tMax = std::min(tMax, tb);
  }
  return tMin < tMax;
}
}
