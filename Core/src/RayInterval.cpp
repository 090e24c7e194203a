#include "RayInterval.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slv
{

RayInterval::RayInterval(const ScreenTransform& xf, const RenderSettings& settings)
  : Xf(xf)
  , Crop(settings.crop)
  , CropBox(settings.cropBox)
  , Planes(settings.clipPlanes)
{
}

bool RayInterval::range(double px, double py, double& z0, double& z1) const
{
  // In view depth t along o + t d; the ray starts at the near plane.
  Vec3 o, d;
  Xf.pixelRay(px, py, o, d);
  const double inf = std::numeric_limits<double>::infinity();
  const double start = Xf.nearLimit();
  double t0 = -inf, t1 = inf;
  if (Crop)
  {
    const double oc[3] = { o.x, o.y, o.z }, dc[3] = { d.x, d.y, d.z };
    for (int a = 0; a < 3; ++a)
    {
      if (dc[a] == 0)
      {
        if (!(CropBox.lo[a] <= oc[a] && oc[a] <= CropBox.hi[a]))
          return false;
        continue;
      }
      double ta = (CropBox.lo[a] - oc[a]) / dc[a], tb = (CropBox.hi[a] - oc[a]) / dc[a];
      if (ta > tb)
        std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
  }
  for (const Plane& p : Planes)
  {
    // dot(o + t d - origin, n) >= 0  <=>  t * dn >= -h.
    const double h = dot(o - p.origin, p.normal), dn = dot(d, p.normal);
    if (dn == 0)
    {
      if (!(h >= 0))
        return false; // parallel to the plane, on the clipped side
      continue;
    }
    const double t = -h / dn;
    if (dn > 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  if (!(t0 <= t1) || t1 <= start)
    return false;
  z0 = t0 <= start ? -inf : Xf.screenDepthOfViewDepth(t0);
  z1 = t1 < inf ? Xf.screenDepthOfViewDepth(t1) : inf;
  return true;
}

} // namespace slv
