// BlendMode::Slice against closed forms: the field s = x + 2 y + z + 0.5 is
// linear, so each pixel whose ray meets the plane inside the box shows the
// transfer functions at s of that point, in parallel and in perspective
// projection, for a plane at any angle; nothing where the ray misses it.
#include "CoreTestUtil.h"

#include <gtest/gtest.h>

#include "slv/Renderer.h"
#include "slv/TransferTable.h"

#include <algorithm>
#include <array>
#include <cmath>

using namespace slv;

namespace
{
double field(const Vec3& p)
{
  return 0.25 * p.x + 0.5 * p.y + p.z + 0.5;
}

Grid linearBox(int n)
{
  return slvtest::boxGrid({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, n, field);
}

// The field spans [-0.375, 1.375] in the box. Colour (r, 1 - r, 0.5) with
// r = (s + 0.5) / 2 and opacity 0.6, both exact under the table's linear
// lookup on [-0.5, 1.5] (colour linear in s, opacity constant).
TransferTable rampTable()
{
  const float rgb[6] = { 0, 1, 0.5f, 1, 0, 0.5f };
  const float a[2] = { 0.6f, 0.6f };
  return TransferTable::fromSamples(-0.5, 1.5, rgb, a, 2, 1.0);
}

std::array<double, 4> sliceColour(double s)
{
  const double a = 0.6, r = 0.5 * (s + 0.5);
  return { r * a, (1 - r) * a, 0.5 * a, a };
}

RenderSettings sliceSettings(const Vec3& origin, const Vec3& normal)
{
  RenderSettings rs;
  rs.blend = BlendMode::Slice;
  rs.slicePlane = { origin, normal };
  return rs;
}

// Worst difference from the closed form over pixels whose plane point lies
// more than `margin` inside the box or outside it; `inside` counts the former.
double worstError(const Image& im, const Camera& cam, const Plane& plane, int& inside)
{
  const int n = im.width;
  const double margin = 0.02;
  double worst = 0;
  inside = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      Vec3 o, d;
      slvtest::pixelRay(cam, n, i, j, o, d);
      const double dn = dot(d, plane.normal);
      std::array<double, 4> want{ 0, 0, 0, 0 };
      bool in = false, out = true;
      if (dn != 0)
      {
        const double t = -dot(o - plane.origin, plane.normal) / dn;
        const Vec3 p = o + t * d;
        const double m = std::max({ std::abs(p.x), std::abs(p.y), std::abs(p.z) });
        in = t > 0 && m < 0.5 - margin;
        out = t <= 0 || m > 0.5 + margin;
        if (in)
          want = sliceColour(field(p));
      }
      if (!in && !out)
        continue;
      inside += in ? 1 : 0;
      for (int c = 0; c < 4; ++c)
        worst = std::max(worst, std::abs(im.rgba[4 * (std::size_t(j) * n + i) + c] - want[c]));
    }
  return worst;
}

Camera perspectiveCamera()
{
  Camera c;
  c.position = { 0.7, 0.9, 2.5 };
  c.focalPoint = { 0, 0, 0 };
  c.viewUp = { 0, 1, 0 };
  c.viewAngle = 40;
  return c;
}
} // namespace

TEST(Slice, ShowsTheFieldWhereEachRayMeetsThePlane)
{
  const Grid box = linearBox(4);
  const std::vector<Plane> planes = { { { 0, 0, 0.1 }, { 0, 0, 1 } },
    { { 0.1, 0, 0 }, { 1, 0, 1 } }, { { 0, -0.1, 0.2 }, { 0.3, -1, 0.6 } } };
  for (const Camera& cam : { slvtest::orthoCamera(), perspectiveCamera() })
    for (const Plane& plane : planes)
    {
      const Image im = slvtest::renderGrids(
        { &box }, cam, 40, 40, rampTable(), sliceSettings(plane.origin, plane.normal));
      int inside = 0;
      EXPECT_LT(worstError(im, cam, plane, inside), 1e-5)
        << (cam.parallel ? "parallel " : "perspective ") << plane.normal.x << " " << plane.normal.y
        << " " << plane.normal.z;
      EXPECT_GT(inside, 50);
    }
}

TEST(Slice, APlaneOutsideTheGridOrAlongTheRaysDrawsNothing)
{
  const Grid box = linearBox(3);
  for (const Plane& plane :
    { Plane{ { 0, 0, 0.7 }, { 0, 0, 1 } }, Plane{ { 0, 0, 0 }, { 1, 0, 0 } } })
  {
    const Image im = slvtest::renderGrids({ &box }, slvtest::orthoCamera(), 24, 24, rampTable(),
      sliceSettings(plane.origin, plane.normal));
    EXPECT_EQ(*std::max_element(im.rgba.begin(), im.rgba.end()), 0.0f);
  }
}

TEST(Slice, APlaneOnAnInteriorFaceIsSampledOnceAndSplittingChangesNothing)
{
  // With 5 points per edge z = 0 is a face between cells; the box as one
  // cell has no face there. Both show the same slice.
  const Plane plane{ { 0, 0, 0 }, { 0, 0, 1 } };
  const RenderSettings rs = sliceSettings(plane.origin, plane.normal);
  const Grid split = linearBox(5), whole = linearBox(2);
  const Image a = slvtest::renderGrids({ &split }, slvtest::orthoCamera(), 40, 40, rampTable(), rs);
  const Image b = slvtest::renderGrids({ &whole }, slvtest::orthoCamera(), 40, 40, rampTable(), rs);
  EXPECT_LT(slvtest::maxAbsDiff(a, b), 1e-6);
  int inside = 0;
  EXPECT_LT(worstError(a, slvtest::orthoCamera(), plane, inside), 1e-5);
  EXPECT_GT(inside, 300);
}

TEST(Slice, AClipPlaneOrTheRestrictBoxCutsTheSliceAway)
{
  // The slice is sampled only on the part of the ray that is kept, as the
  // composited volume is.
  const Grid box = linearBox(3);
  RenderSettings rs = sliceSettings({ 0, 0, 0.1 }, { 0, 0, 1 });
  rs.clipPlanes.push_back({ { 0, 0, 0 }, { 0, 0, -1 } }); // keeps z <= 0
  Image im = slvtest::renderGrids({ &box }, slvtest::orthoCamera(), 24, 24, rampTable(), rs);
  EXPECT_EQ(*std::max_element(im.rgba.begin(), im.rgba.end()), 0.0f);
  rs.clipPlanes.clear();
  rs.crop = true;
  rs.cropBox = Box{ { -0.5, -0.5, -0.5 }, { 0.0, 0.5, 0.5 } }; // keeps x <= 0
  im = slvtest::renderGrids({ &box }, slvtest::orthoCamera(), 24, 24, rampTable(), rs);
  int left = 0, right = 0;
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < 24; ++i)
      (i < 12 ? left : right) += slvtest::alphaAt(im, i, j) > 0 ? 1 : 0;
  EXPECT_GT(left, 20);
  EXPECT_EQ(right, 0);
}

TEST(Slice, OverlappingCopiesOfTheFieldShowItOnce)
{
  // Average and Priority of two grids holding the same field sample that
  // field; Sum adds the two media's extinctions at the point.
  const Grid a = linearBox(3), b = linearBox(4);
  const Plane plane{ { 0, 0, 0.1 }, { 0, 0, 1 } };
  for (OverlapPolicy policy : { OverlapPolicy::Average, OverlapPolicy::Priority })
  {
    RenderSettings rs = sliceSettings(plane.origin, plane.normal);
    rs.overlap = policy;
    const Image im =
      slvtest::renderGrids({ &a, &b }, slvtest::orthoCamera(), 40, 40, rampTable(), rs);
    int inside = 0;
    EXPECT_LT(worstError(im, slvtest::orthoCamera(), plane, inside), 1e-5);
    EXPECT_GT(inside, 300);
  }
  RenderSettings rs = sliceSettings(plane.origin, plane.normal);
  rs.overlap = OverlapPolicy::Sum;
  const Image im =
    slvtest::renderGrids({ &a, &b }, slvtest::orthoCamera(), 40, 40, rampTable(), rs);
  // Twice the extinction: opacity 1 - (1 - 0.6)^2 = 0.84.
  EXPECT_NEAR(slvtest::alphaAt(im, 20, 20), 0.84, 1e-5);
}
