#include "slv/ScreenTransform.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace slv
{
namespace
{
Vec3 normalized(const Vec3& v)
{
  const double n = std::sqrt(dot(v, v));
  return n > 0 ? (1.0 / n) * v : v;
}

double length(const Vec3& v)
{
  return std::sqrt(dot(v, v));
}

/// Row r of a row-major 4x4 matrix: its linear part and its constant.
struct Row
{
  Vec3 v;
  double c;
  double at(const Vec3& p) const { return dot(v, p) + c; }
};

Row row(const double* m, int r)
{
  return { { m[4 * r], m[4 * r + 1], m[4 * r + 2] }, m[4 * r + 3] };
}

/// Solves [a; b; c] p = rhs by Cramer's rule; false when the rows are
/// (nearly) dependent, measured against their lengths.
bool solve3(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& rhs, Vec3& p)
{
  const double det = dot(a, cross(b, c));
  if (!(std::abs(det) > 1e-12 * length(a) * length(b) * length(c)))
    return false;
  // The columns of the inverse are the cross products of the rows.
  p = (1.0 / det) * (rhs.x * cross(b, c) + rhs.y * cross(c, a) + rhs.z * cross(a, b));
  return true;
}

/// The depth row must depend on the view depth alone: a near plane that is
/// not perpendicular to the view direction would cut rays at different depths.
bool depthAlongView(const Vec3& depth, const Vec3& dir)
{
  const Vec3 off = depth - dot(depth, dir) * dir;
  return length(off) <= 1e-9 * length(depth);
}

/// The frame and image map for view direction `dir`, with y_ndc's linear
/// part `y` (up is taken along it, so that y_ndc does not depend on x_e) and
/// x_ndc's `x`, both divided by `n` (perspective: w's length).
void frameAndMap(const Vec3& x, const Vec3& y, const Vec3& dir, double n, Projection& p)
{
  p.direction = dir;
  p.up = normalized(y - dot(y, dir) * dir);
  p.right = cross(dir, p.up);
  const double map[6] = { dot(x, p.right), dot(x, p.up), dot(x, dir), dot(y, p.right), dot(y, p.up),
    dot(y, dir) };
  for (int k = 0; k < 6; ++k)
    p.ndc[k] = map[k] / n;
}
} // namespace

bool cameraFromWorldToClip(const double m[16], Camera& out, std::string& why)
{
  out.projection = Projection{};
  out.projection.enabled = true; // and all-zero: no valid projection yet
  if (!std::all_of(m, m + 16, [](double v) { return std::isfinite(v); }))
  {
    why = "the projection matrix is not finite";
    return false;
  }
  const Row x = row(m, 0), y = row(m, 1), z = row(m, 2), w = row(m, 3);
  Projection p;
  p.enabled = true;
  out.parallel = dot(w.v, w.v) == 0;
  if (out.parallel)
  {
    if (!(w.c > 0))
    {
      why = "its last row [0 0 0 w] has w <= 0 (nothing in front of the camera)";
      return false;
    }
    // Rays run along the direction x_ndc and y_ndc do not change in.
    const double s = 1 / w.c;
    const Vec3 a = s * x.v, b = s * y.v, depth = s * z.v;
    const Vec3 along = normalized(cross(a, b));
    const double ahead = dot(depth, along);
    if (!(dot(along, along) > 0.5) || ahead == 0 || !depthAlongView(depth, along))
    {
      why = !(dot(along, along) > 0.5) ? "it maps the view onto a line"
                                       : "its depth row is oblique to the parallel rays";
      return false;
    }
    const Vec3 dir = ahead > 0 ? along : -1.0 * along;
    // The position: the central ray's point on the near plane (z_ndc = -1).
    Vec3 eye;
    if (!solve3(a, b, depth, { -s * x.c, -s * y.c, -1 - s * z.c }, eye))
    {
      why = "it maps the view onto a line";
      return false;
    }
    frameAndMap(a, b, dir, 1.0, p);
    p.ndc[2] = dot(a, eye) + s * x.c;
    p.ndc[5] = dot(b, eye) + s * y.c;
    p.depth[0] = dot(depth, eye) + s * z.c;
    p.depth[1] = dot(depth, dir);
    out.position = eye;
    out.nearClip = 0;
  }
  else
  {
    // The centre of projection is where x, y and w all vanish; it need not
    // be the eye space's origin (a stereo or sheared frustum moves it).
    Vec3 eye;
    if (!solve3(x.v, y.v, w.v, { -x.c, -y.c, -w.c }, eye))
    {
      why = "it maps the view onto a line (its x, y and w rows are dependent)";
      return false;
    }
    const double n = length(w.v);
    const Vec3 dir = (1 / n) * w.v; // w = n z_e: positive in front
    if (!depthAlongView(z.v, dir))
    {
      why = "its depth row is not parallel to its w row (an oblique near plane)";
      return false;
    }
    frameAndMap(x.v, y.v, dir, n, p);
    // z_ndc = (z.v . dir z_e + z(eye)) / (n z_e).
    p.depth[0] = dot(z.v, dir) / n;
    p.depth[1] = z.at(eye) / n;
    out.position = eye;
    const double nearDepth = p.viewDepthOfNdc(-1, false);
    out.nearClip = std::isfinite(nearDepth) && nearDepth > 0 ? nearDepth : 0;
  }
  if (!(p.ndc[0] * p.ndc[4] - p.ndc[1] * p.ndc[3] > 0))
  {
    why = "it mirrors the image (x_ndc runs against the right of y_ndc)";
    return false;
  }
  out.projection = p;
  return true;
}

ScreenTransform::ScreenTransform(const Camera& cam, double viewportWidth, double viewportHeight,
  int imageWidth, int imageHeight, const Vec3& sceneCenter)
  : Eye(cam.position)
  , Center(sceneCenter)
  , Parallel(cam.parallel)
  , W(imageWidth)
  , H(imageHeight)
{
  if (cam.projection.enabled)
    fromProjection(cam.projection);
  else
    fromViewAngle(cam, viewportWidth, viewportHeight);
  setDepth(cam);
  const auto finitePositive = [](double v) { return std::isfinite(v) && v > 0; };
  const double det = A[0] * A[4] - A[1] * A[3];
  const bool mapOk =
    cam.projection.enabled
      ? std::all_of(A, A + 6, [](double v) { return std::isfinite(v); }) && finitePositive(det)
      : finitePositive(A[0]) && finitePositive(A[4]) &&
          (Parallel || (cam.viewAngle > 0 && cam.viewAngle < 180));
  Valid =
    dot(Dir, Dir) > 0.5 && dot(Right, Right) > 0.5 && mapOk && imageWidth > 0 && imageHeight > 0;
}

void ScreenTransform::fromViewAngle(const Camera& cam, double viewportWidth, double viewportHeight)
{
  Dir = normalized(cam.focalPoint - cam.position);
  Right = normalized(cross(Dir, cam.viewUp));
  Up = cross(Right, Dir);
  // Image pixels per viewport pixel, separately in x and y, so that the image
  // covers the viewport exactly even when the sample distance does not divide it.
  const double sx = W / viewportWidth;
  const double sy = H / viewportHeight;
  // Viewport pixels per unit of x_e/z_e (perspective) or per world unit (parallel).
  const double scale = Parallel
                         ? 0.5 * viewportHeight / cam.parallelScale
                         : 0.5 * viewportHeight / std::tan(0.5 * cam.viewAngle * M_PI / 180.0);
  A[0] = scale * sx;
  A[1] = 0;
  A[2] = 0.5 * W;
  A[3] = 0;
  A[4] = scale * sy;
  A[5] = 0.5 * H;
  Diagonal = true;
  Inv[0] = 1 / A[0];
  Inv[3] = 1 / A[4];
}

void ScreenTransform::fromProjection(const Projection& p)
{
  Dir = p.direction;
  Right = p.right;
  Up = p.up;
  // NDC -1..1 spans the viewport, and the image covers the viewport exactly.
  for (int c = 0; c < 3; ++c)
  {
    A[c] = 0.5 * W * p.ndc[c];
    A[3 + c] = 0.5 * H * p.ndc[3 + c];
  }
  A[2] += 0.5 * W;
  A[5] += 0.5 * H;
  Diagonal = A[1] == 0 && A[3] == 0;
  const double det = A[0] * A[4] - A[1] * A[3];
  Inv[0] = A[4] / det;
  Inv[1] = -A[1] / det;
  Inv[2] = -A[3] / det;
  Inv[3] = A[0] / det;
}

void ScreenTransform::setDepth(const Camera& cam)
{
  if (Parallel)
  {
    Near = std::isfinite(cam.nearClip) ? std::max(0.0, cam.nearClip) : 0.0;
    return;
  }
  // Depth in pixels of y, as x and y are: the image's own scale.
  K = A[3] == 0 ? A[4] : std::sqrt(std::abs(A[0] * A[4] - A[1] * A[3]));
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

void ScreenTransform::toPixel(double xe, double ye, double ze, double& px, double& py) const
{
  // A diagonal map as its scales and principal point, in the order the
  // images have always been computed in (bit for bit).
  if (Diagonal)
  {
    px = A[2] + A[0] * xe / ze;
    py = A[5] + A[4] * ye / ze;
  }
  else
  {
    px = A[2] + (A[0] * xe + A[1] * ye) / ze;
    py = A[5] + (A[3] * xe + A[4] * ye) / ze;
  }
}

void ScreenTransform::fromPixel(double px, double py, double& a, double& b) const
{
  if (Diagonal)
  {
    a = (px - A[2]) / A[0];
    b = (py - A[5]) / A[4];
    return;
  }
  const double dx = px - A[2], dy = py - A[5];
  a = Inv[0] * dx + Inv[1] * dy;
  b = Inv[2] * dx + Inv[3] * dy;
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
  toPixel(xe, ye, Parallel ? 1.0 : ze, out.x, out.y);
  out.z = Parallel ? w : K * w / ze;
  return ze > Near;
}

ScreenVertex ScreenTransform::projectOnNearPlane(const Vec3& p) const
{
  const Vec3 d = p - Eye;
  const double xe = dot(d, Right), ye = dot(d, Up);
  ScreenVertex v;
  toPixel(xe, ye, Parallel ? 1.0 : Near, v.x, v.y);
  v.z = screenDepthOfViewDepth(Near);
  return v;
}

double ScreenTransform::screenDepthOfViewDepth(double ze) const
{
  if (Parallel)
    return ze - dot(Center - Eye, Dir);
  return K * (ze - Zc) / ze;
}

double ScreenTransform::viewDepthOfScreenDepth(double z) const
{
  if (Parallel)
    return z + dot(Center - Eye, Dir);
  return K * Zc / (K - z); // eq. 3.4
}

void ScreenTransform::pixelRay(double px, double py, Vec3& o, Vec3& d) const
{
  double sx, sy;
  fromPixel(px, py, sx, sy);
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
  double dx, dy;
  fromPixel(px, py, dx, dy);
  return std::sqrt(1.0 + dx * dx + dy * dy);
}

} // namespace slv
