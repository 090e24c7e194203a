#include "slv/ScreenTransform.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slv
{
namespace
{
Vec3 normalized(const Vec3& v)
{
  const double n = std::sqrt(dot(v, v));
  return n > 0 ? (1.0 / n) * v : v;
}
} // namespace

ScreenTransform::ScreenTransform(const Camera& cam, double viewportWidth, double viewportHeight,
  int imageWidth, int imageHeight, const Vec3& sceneCenter)
  : Eye(cam.position)
  , Center(sceneCenter)
  , Parallel(cam.parallel)
  , W(imageWidth)
  , H(imageHeight)
{
  Dir = normalized(cam.focalPoint - cam.position);
  Right = normalized(cross(Dir, cam.viewUp));
  Up = cross(Right, Dir);
  // Image pixels per viewport pixel, separately in x and y, so that the image
  // covers the viewport exactly even when the sample distance does not divide it.
  const double sx = imageWidth / viewportWidth;
  const double sy = imageHeight / viewportHeight;
  Cx = 0.5 * imageWidth;
  Cy = 0.5 * imageHeight;
  if (Parallel)
  {
    const double pixelsPerUnit = 0.5 * viewportHeight / cam.parallelScale;
    Ex = pixelsPerUnit * sx;
    Ey = pixelsPerUnit * sy;
    Near = std::isfinite(cam.nearClip) ? std::max(0.0, cam.nearClip) : 0.0;
  }
  else
  {
    const double focal = 0.5 * viewportHeight / std::tan(0.5 * cam.viewAngle * M_PI / 180.0);
    Ex = focal * sx;
    Ey = focal * sy;
    K = Ey;
    // z_c: the view depth mapped to screen depth 0 (eq. 3.2). Any positive
    // value is valid; the scene centre keeps the depths of the volume small.
    const double zc = dot(Center - Eye, Dir);
    // The scene's distance from the eye, or the focal distance where the eye
    // is at the scene centre: what "near" and "ahead" are measured against.
    const double scale = std::max({ 1e-300, std::sqrt(dot(Center - Eye, Center - Eye)),
      std::sqrt(dot(cam.focalPoint - Eye, cam.focalPoint - Eye)) });
    Zc = zc;
    if (!(zc > 1e-3 * scale))
    {
      // The eye inside the volume, the centre beside or behind it: depth 0
      // moves to a point ahead at the same distance. Depths must grow with
      // z_e beyond the near plane, and project() measures them from Center.
      Zc = scale;
      Center = Eye + scale * Dir;
    }
    OmegaA = K;
    OmegaB = 1.0;
    // The thesis keeps every vertex at least NearClip in front of the eye;
    // faces crossing it are cut there (NearClip.h).
    Near = std::isfinite(cam.nearClip) ? std::max(1e-9 * scale, cam.nearClip) : 1e-9 * scale;
  }
  const auto finitePositive = [](double v) { return std::isfinite(v) && v > 0; };
  Valid = dot(Dir, Dir) > 0.5 && dot(Right, Right) > 0.5 && finitePositive(Ex) &&
          finitePositive(Ey) && imageWidth > 0 && imageHeight > 0 &&
          (Parallel || (cam.viewAngle > 0 && cam.viewAngle < 180));
}

double ScreenTransform::viewDepth(const Vec3& p) const
{
  return dot(p - Eye, Dir);
}

Vec3 ScreenTransform::towardsEye(const Vec3& p) const
{
  if (Parallel)
    return -1.0 * Dir;
  const Vec3 v = Eye - p;
  const double len = std::sqrt(dot(v, v));
  return len > 0 ? (1.0 / len) * v : -1.0 * Dir;
}

bool ScreenTransform::project(const Vec3& p, ScreenVertex& out) const
{
  const Vec3 d = p - Eye;
  const double xe = dot(d, Right);
  const double ye = dot(d, Up);
  // (p - centre) . dir, not z_e - z_c: no cancellation between large numbers.
  const double w = dot(p - Center, Dir);
  const double ze = dot(d, Dir);
  if (Parallel)
    out = { Cx + Ex * xe, Cy + Ey * ye, w };
  else
    out = { Cx + Ex * xe / ze, Cy + Ey * ye / ze, K * w / ze };
  return ze > Near;
}

ScreenVertex ScreenTransform::projectOnNearPlane(const Vec3& p) const
{
  const Vec3 d = p - Eye;
  const double xe = dot(d, Right), ye = dot(d, Up);
  const double z = screenDepthOfViewDepth(Near);
  if (Parallel)
    return { Cx + Ex * xe, Cy + Ey * ye, z };
  return { Cx + Ex * xe / Near, Cy + Ey * ye / Near, z };
}

double ScreenTransform::screenDepthOfViewDepth(double ze) const
{
  if (Parallel)
    return ze - dot(Center - Eye, Dir);
  return K * (ze - Zc) / ze;
}

void ScreenTransform::pixelRay(double px, double py, Vec3& o, Vec3& d) const
{
  const double sx = (px - Cx) / Ex, sy = (py - Cy) / Ey;
  o = Eye;
  d = Dir;
  if (Parallel)
    o = Eye + sx * Right + sy * Up;
  else
    d = Dir + sx * Right + sy * Up;
}

double ScreenTransform::rayFactor(double px, double py) const
{
  if (Parallel)
    return 1.0;
  // Eq. 3.5: distance = depth difference / cos(theta).
  const double dx = (px - Cx) / Ex;
  const double dy = (py - Cy) / Ey;
  return std::sqrt(1.0 + dx * dx + dy * dy);
}

} // namespace slv
