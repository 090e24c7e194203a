// Embedded surfaces (thesis 3.1.7). A translucent sheet inside a
// homogeneous slab against the closed form, an opaque one ending the ray, a
// lit sphere against the Phong formula, perspective-correct colours cut at
// the near plane, and a fully transparent surface changing nothing.
#include "CoreTestUtil.h"
#include "slv/SurfaceBuilder.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace slv;
using slvtest::boxGrid;

namespace
{
/// A sheet over [-2, 2]^2 (m x m squares, two triangles each) at the points
/// place(u, v), with per-point colours colour(p) (none: material colour).
Grid sheet(int m, const std::function<Vec3(double, double)>& place,
  const std::function<Rgba(const Vec3&)>& colour = nullptr)
{
  SurfaceInput in;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= m; ++i)
    {
      const Vec3 p = place(-2 + 4.0 * i / m, -2 + 4.0 * j / m);
      in.points.push_back(p);
      if (colour)
        in.colours.push_back(colour(p));
    }
  const auto id = [m](int i, int j) { return std::int64_t(j * (m + 1) + i); };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i)
    {
      in.triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      in.triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  BuildReport report;
  Grid g = buildSurface(std::move(in), report);
  EXPECT_TRUE(report.error.empty());
  return g;
}

Grid flatSheet(double z, const Rgba& c)
{
  Grid g = sheet(4, [z](double u, double v) { return Vec3{ u, v, z }; });
  g.surface->material.colour = c;
  g.surface->material.ambient = 1; // unlit: the colour itself
  g.surface->material.diffuse = 0;
  return g;
}

/// A UV sphere of radius r at the origin: one point at each pole, nLat - 1
/// rings of 2 nLat points between; with `radialNormals` the exact normals
/// are given (as vtkSphereSource does), else the builder computes them.
Grid sphere(double r, int nLat, bool radialNormals = false)
{
  SurfaceInput in;
  const int nLon = 2 * nLat;
  in.points.push_back({ 0, 0, r });
  for (int j = 1; j < nLat; ++j)
    for (int i = 0; i < nLon; ++i)
    {
      const double th = M_PI * j / nLat, ph = 2 * M_PI * i / nLon;
      in.points.push_back(
        { r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th) });
    }
  in.points.push_back({ 0, 0, -r });
  if (radialNormals)
    for (const Vec3& p : in.points)
      in.normals.push_back((1.0 / r) * p);
  const std::int64_t south = std::int64_t(in.points.size()) - 1;
  // Ring j (1 .. nLat - 1); ring 0 and nLat are the poles.
  const auto id = [&](int i, int j) -> std::int64_t {
    return j == 0 ? 0 : j == nLat ? south : 1 + std::int64_t(j - 1) * nLon + (i % nLon);
  };
  for (int j = 0; j < nLat; ++j)
    for (int i = 0; i < nLon; ++i)
    {
      if (j > 0)
        in.triangles.push_back({ id(i, j), id(i, j + 1), id(i + 1, j) });
      if (j + 1 < nLat)
        in.triangles.push_back({ id(i + 1, j), id(i, j + 1), id(i + 1, j + 1) });
    }
  BuildReport report;
  Grid g = buildSurface(std::move(in), report);
  EXPECT_TRUE(report.error.empty());
  return g;
}

Rgba pixel(const Image& im, int i, int j)
{
  const float* p = &im.rgba[4 * (std::size_t(j) * im.width + i)];
  return { p[0], p[1], p[2], p[3] };
}

constexpr float kVolumeAlpha = 0.4f; // per unit distance
const Rgba kVolume{ 0.2, 0.4, 0.9, 0 };

/// Front to back through the slab |z| < 0.5 cut by a sheet of colour c at
/// z0: the closed form, premultiplied.
Rgba throughSlabWithSheet(double z0, const Rgba& c)
{
  const double sigma = -std::log(1.0 - kVolumeAlpha);
  const double a1 = -std::expm1(-sigma * (0.5 - z0)), a2 = -std::expm1(-sigma * (z0 + 0.5));
  const double t1 = 1 - a1, t2 = t1 * (1 - c.a);
  return { kVolume.r * a1 + t1 * c.a * c.r + t2 * kVolume.r * a2,
    kVolume.g * a1 + t1 * c.a * c.g + t2 * kVolume.g * a2,
    kVolume.b * a1 + t1 * c.a * c.b + t2 * kVolume.b * a2, a1 + t1 * c.a + t2 * a2 };
}

double channelError(const Rgba& a, const Rgba& b)
{
  return std::max(
    { std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b), std::abs(a.a - b.a) });
}

/// Largest error over the pixels of a 32 x 32 orthographic image inside the
/// slab's square (|x|, |y| < 0.49) and outside it (> 0.51, where only the
/// sheet shows).
double slabError(const Image& im, double z0, const Rgba& c)
{
  const Rgba inside = throughSlabWithSheet(z0, c);
  const Rgba outside{ c.a * c.r, c.a * c.g, c.a * c.b, c.a };
  double worst = 0;
  for (int j = 0; j < im.height; ++j)
    for (int i = 0; i < im.width; ++i)
    {
      const double x = -1 + 2.0 * (i + 0.5) / im.width, y = -1 + 2.0 * (j + 0.5) / im.height;
      const bool in = std::abs(x) < 0.49 && std::abs(y) < 0.49;
      const bool out = std::abs(x) > 0.51 || std::abs(y) > 0.51;
      if (in || out)
        worst = std::max(worst, channelError(pixel(im, i, j), in ? inside : outside));
    }
  return worst;
}
} // namespace

// A translucent sheet inside a homogeneous slab composites between the two
// volume segments in depth order: the closed form 1 - exp(-sigma L) in front,
// the sheet, and the rest behind. Both integration methods are exact here;
// the bound is float output. The image is the same bits for 1 and 2 threads.
TEST(Surfaces, TranslucentSheetInsideAHomogeneousSlab)
{
  const Grid slab = boxGrid({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 3);
  const Rgba c{ 1.0, 0.5, 0.25, 0.5 };
  const Grid s = flatSheet(0.1, c);
  const TransferTable tf =
    slvtest::constantTable(kVolumeAlpha, float(kVolume.r), float(kVolume.g), float(kVolume.b));
  for (IntegrationMethod m : { IntegrationMethod::Homogeneous, IntegrationMethod::PreIntegrated })
  {
    RenderSettings rs;
    rs.integration = m;
    rs.earlyTerminationOpacity = 1.0;
    RenderStats stats;
    rs.threads = 1;
    const Image one =
      slvtest::renderGrids({ &slab, &s }, slvtest::orthoCamera(), 32, 32, tf, rs, &stats);
    EXPECT_STREQ(stats.kernel, "generic");
    EXPECT_EQ(stats.stateErrors, 0u);
    EXPECT_LT(slabError(one, 0.1, c), 2e-6) << int(m);
    rs.threads = 2;
    const Image two = slvtest::renderGrids({ &slab, &s }, slvtest::orthoCamera(), 32, 32, tf, rs);
    EXPECT_EQ(one.rgba, two.rgba);
  }
  // The sheet given first or last makes no difference: depth order decides.
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  const Image a = slvtest::renderGrids({ &slab, &s }, slvtest::orthoCamera(), 32, 32, tf, rs);
  const Image b = slvtest::renderGrids({ &s, &slab }, slvtest::orthoCamera(), 32, 32, tf, rs);
  EXPECT_LT(slvtest::maxAbsDiff(a, b), 1e-7);
}

// An opaque sheet ends the ray: the volume behind it adds nothing, and the
// early termination stops there.
TEST(Surfaces, OpaqueSheetEndsTheRay)
{
  const Grid slab = boxGrid({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 3);
  const Rgba c{ 0.3, 0.6, 0.1, 1.0 };
  const Grid s = flatSheet(-0.2, c);
  const TransferTable tf =
    slvtest::constantTable(kVolumeAlpha, float(kVolume.r), float(kVolume.g), float(kVolume.b));
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  const Image im = slvtest::renderGrids({ &slab, &s }, slvtest::orthoCamera(), 32, 32, tf, rs);
  EXPECT_LT(slabError(im, -0.2, c), 2e-6);
  const Rgba centre = pixel(im, 16, 16);
  EXPECT_EQ(centre.a, 1.0f);
}

// A fully transparent surface changes nothing, bit for bit: transparent by
// its material's opacity or by every point's alpha, parallel or
// perspective, crossing the volume; the scene keeps its specialised kernel.
// Under a blend mode other than Composite no surface is drawn at all.
TEST(Surfaces, FullyTransparentSurfaceChangesNothing)
{
  const Grid vol = slvtest::kuhnTets({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 3, 0.05, 5,
    [](const Vec3& p) { return 0.5 + 0.4 * p.x - 0.3 * p.z; });
  Grid byOpacity = sphere(0.4, 12);
  byOpacity.surface->material.opacity = 0;
  const Grid byAlpha = sheet(
    6,
    [](double u, double v) {
      return Vec3{ u, v, 0.3 * u - 0.1 };
    },
    [](const Vec3& p) {
      return Rgba{ 0.5 + 0.1 * p.x, 0.2, 0.7, 0.0 };
    });
  Grid opaque = sphere(0.4, 12);
  Camera persp;
  persp.position = { 0.4, 0.3, 3 };
  persp.viewAngle = 35;
  const TransferTable tf = slvtest::linearExtinction();
  for (const Camera& cam : { slvtest::orthoCamera(), persp })
    for (BlendMode blend : { BlendMode::Composite, BlendMode::MaximumIntensity })
    {
      RenderSettings rs;
      rs.blend = blend;
      RenderStats plainStats, withStats;
      const Image plain = slvtest::renderGrids({ &vol }, cam, 40, 40, tf, rs, &plainStats);
      const Image with =
        slvtest::renderGrids({ &byOpacity, &vol, &byAlpha }, cam, 40, 40, tf, rs, &withStats);
      EXPECT_EQ(plain.rgba, with.rgba);
      EXPECT_STREQ(plainStats.kernel, withStats.kernel);
      EXPECT_EQ(plainStats.fragments, withStats.fragments);
      if (blend != BlendMode::Composite)
      {
        // Not drawn under MIP even when opaque.
        const Image mip = slvtest::renderGrids({ &vol, &opaque }, cam, 40, 40, tf, rs);
        EXPECT_EQ(plain.rgba, mip.rgba);
      }
    }
}

namespace
{
/// The Phong formula (SurfaceLighting.h) at a point with unit normal n,
/// seen along unit `view`, for a material with colour c.
Rgba phong(const SurfaceMaterial& m, Vec3 n, const Vec3& view, const std::vector<Light>& lights)
{
  if (dot(n, view) < 0)
    n = -1.0 * n;
  double out[3];
  const double c[3] = { m.colour.r, m.colour.g, m.colour.b };
  for (int k = 0; k < 3; ++k)
  {
    double d = 0, s = 0;
    for (const Light& l : lights)
    {
      const double lc[3] = { l.colour.x, l.colour.y, l.colour.z };
      const double nl = dot(n, l.direction);
      if (nl <= 0)
        continue;
      Vec3 h = l.direction + view;
      h = (1.0 / std::sqrt(dot(h, h))) * h;
      d += lc[k] * nl;
      s += lc[k] * std::pow(std::max(0.0, dot(n, h)), m.specularPower);
    }
    out[k] = std::clamp(m.ambient * c[k] + m.diffuse * c[k] * d + m.specular * s, 0.0, 1.0);
  }
  return { out[0], out[1], out[2], m.colour.a * m.opacity };
}

struct SphereError
{
  double worst = 0;
  int pixels = 0;
};

/// Renders a lit opaque sphere of radius 0.8 (nLat rings) in perspective and
/// compares each pixel whose ray meets the sphere well inside its outline
/// (n . view > 0.3), away from the lighting's kinks, with the Phong formula
/// at the true sphere's hit point.
SphereError litSphereError(int nLat)
{
  Grid s = sphere(0.8, nLat, true);
  SurfaceMaterial& m = s.surface->material;
  m.colour = { 0.8, 0.6, 0.4, 1 };
  m.ambient = 0.1;
  m.diffuse = 0.7;
  m.specular = 0.4;
  m.specularPower = 10;
  RenderSettings rs;
  const Vec3 l1{ 0.4, 0.6, 0.7 }, l2{ -0.8, 0.1, 0.3 };
  rs.lights.push_back({ (1.0 / std::sqrt(dot(l1, l1))) * l1, { 1.0, 1.0, 1.0 } });
  rs.lights.push_back({ (1.0 / std::sqrt(dot(l2, l2))) * l2, { 0.3, 0.2, 0.5 } });
  Camera cam;
  cam.position = { 0, 0, 4 };
  cam.viewAngle = 30;
  const int n = 64;
  const Image im = slvtest::renderGrids({ &s }, cam, n, n, slvtest::constantTable(0.5f), rs);
  SphereError e;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      Vec3 o, d;
      slvtest::pixelRay(cam, n, i, j, o, d);
      // |o + t d| = 0.8, nearest root.
      const double a = dot(d, d), b = 2 * dot(o, d), c = dot(o, o) - 0.64;
      const double disc = b * b - 4 * a * c;
      if (disc <= 0)
        continue;
      const double t = (-b - std::sqrt(disc)) / (2 * a);
      const Vec3 p = o + t * d;
      const Vec3 nrm = (1.0 / 0.8) * p;
      Vec3 view = cam.position - p;
      view = (1.0 / std::sqrt(dot(view, view))) * view;
      if (dot(nrm, view) < 0.3)
        continue;
      // Interpolated lighting is second order only where it is smooth: not
      // across a light's terminator (n . l = 0) or where a channel clamps at 1.
      bool kink = false;
      for (const Light& l : rs.lights)
        kink = kink || std::abs(dot(nrm, l.direction)) < 0.1;
      const Rgba want = phong(m, nrm, view, rs.lights);
      if (kink || std::max({ want.r, want.g, want.b }) > 0.99)
        continue;
      e.worst = std::max(e.worst, channelError(pixel(im, i, j), want));
      ++e.pixels;
    }
  return e;
}
} // namespace

// A lit sphere against the Phong formula: the points are lit exactly and the
// colours interpolated over the triangles (Gouraud), so the error is the
// tessellation's, O(h^2) where the lighting is smooth: measured 1.2e-2 with
// 24 rings, 3.5e-3 with 48, 7.4e-4 with 96 and 1.7e-4 with 192.
TEST(Surfaces, LitSphereMatchesThePhongFormula)
{
  const SphereError coarse = litSphereError(24), fine = litSphereError(48);
  EXPECT_GT(fine.pixels, 1000);
  EXPECT_LT(coarse.worst, 1.5e-2);
  EXPECT_LT(fine.worst, 4.5e-3);
  EXPECT_GT(coarse.worst / fine.worst, 3.0) << "second order in the tessellation";
}

// Colours are interpolated like the scalars, perspective-correct: a colour
// linear in world space over a planar sheet is reproduced exactly at every
// pixel, also on a tilted sheet that the near plane cuts (the cut points'
// colours are interpolated along the edges). In front of the plane nothing
// is drawn.
TEST(Surfaces, ColoursArePerspectiveCorrectAndCutAtTheNearPlane)
{
  const auto colour = [](const Vec3& p) {
    return Rgba{ 0.5 + 0.1 * p.x, 0.5 + 0.05 * p.y - 0.02 * p.z, 0.3, 0.7 };
  };
  // The plane z = -1.5 - 3 y over |x|, |y| < 4, seen from the origin
  // looking down -z: the ray (dx, dy, -1) meets it at view depth
  // t = 1.5 / (1 - 3 dy), in front of the near plane 0.6 for dy < -0.5.
  Grid s = sheet(
    5,
    [](double u, double v) {
      return Vec3{ 2 * u, 2 * v, -1.5 - 6 * v };
    },
    colour);
  s.surface->material.ambient = 1;
  s.surface->material.diffuse = 0;
  Camera cam;
  cam.position = { 0, 0, 0 };
  cam.focalPoint = { 0, 0, -1 };
  cam.viewAngle = 90;
  cam.nearClip = 0.6;
  const int n = 48;
  RenderStats stats;
  const Image im =
    slvtest::renderGrids({ &s }, cam, n, n, slvtest::constantTable(0.5f), {}, &stats);
  EXPECT_GT(stats.nearClippedTriangles, 0u);
  double worst = 0;
  int front = 0, behind = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      Vec3 o, d;
      slvtest::pixelRay(cam, n, i, j, o, d);
      const double t = 1.5 / (1.0 - 3.0 * d.y);
      const Vec3 hit = o + t * d;
      const Rgba got = pixel(im, i, j);
      const double extent = std::max(std::abs(hit.x), std::abs(hit.y));
      if (!(t > 0) || extent > 4.05)
      {
        EXPECT_EQ(got.a, 0.0f) << "no sheet at " << i << "," << j;
        continue;
      }
      if (extent > 3.95)
        continue; // on the fill rule's edge
      if (t < 0.6 - 1e-3)
      {
        ++front;
        EXPECT_EQ(got.a, 0.0f) << "in front of the near plane at " << i << "," << j;
        continue;
      }
      if (t < 0.6 + 1e-3)
        continue;
      const Rgba c = colour(hit);
      worst = std::max(worst, channelError(got, { c.a * c.r, c.a * c.g, c.a * c.b, c.a }));
      ++behind;
    }
  EXPECT_GT(front, 50);
  EXPECT_GT(behind, 500);
  EXPECT_LT(worst, 1e-6);
}

// Bad input: points with NaN/Inf leave their triangles out, zero-area
// triangles are counted and dropped, indices out of range are an error; a
// surface's normals are the area-weighted mean of its triangles' (radial
// on a sphere to first order in the tessellation: a UV sphere's quads are
// split on one diagonal, so a point's triangles are not symmetric about it;
// measured 1.6e-2 with 32 rings).
TEST(Surfaces, BuilderRejectsBadInputAndComputesNormals)
{
  SurfaceInput in;
  in.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { NAN, 0, 0 }, { 2, 0, 0 } };
  in.triangles = { { 0, 1, 2 }, { 0, 1, 3 }, { 0, 1, 4 } };
  BuildReport report;
  Grid g = buildSurface(in, report);
  EXPECT_TRUE(report.error.empty());
  EXPECT_EQ(report.invalidPoints, 1u);
  EXPECT_EQ(report.degenerateCells, 1u);
  EXPECT_EQ(g.faces->size(), 1u);
  EXPECT_DOUBLE_EQ(g.surface->normals[0].z, 1.0);
  in.triangles.push_back({ 0, 1, 5 });
  BuildReport bad;
  EXPECT_FALSE(buildSurface(in, bad).faces->size());
  EXPECT_FALSE(bad.error.empty());
  in.triangles.pop_back();
  in.colours.resize(2);
  BuildReport badColours;
  buildSurface(in, badColours);
  EXPECT_FALSE(badColours.error.empty());

  const Grid s = sphere(1.0, 32);
  double worst = 0;
  for (std::size_t p = 0; p < s.points.size(); ++p)
  {
    const Vec3 e = s.surface->normals[p] - s.points[p];
    worst = std::max(worst, std::sqrt(dot(e, e)));
  }
  EXPECT_LT(worst, 3e-2);
}
