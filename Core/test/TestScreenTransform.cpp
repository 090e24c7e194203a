#include "slv/ScreenTransform.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace slv;

TEST(ScreenTransform, ParallelMapsFocalPointToImageCentre)
{
  Camera c;
  c.position = { 0, 0, 5 };
  c.parallel = true;
  c.parallelScale = 2.0;
  ScreenTransform xf(c, 100, 80, 100, 80, { 0, 0, 0 });
  ScreenVertex v;
  ASSERT_TRUE(xf.project({ 0, 0, 0 }, v));
  EXPECT_DOUBLE_EQ(v.x, 50.0);
  EXPECT_DOUBLE_EQ(v.y, 40.0);
  EXPECT_DOUBLE_EQ(v.z, 0.0);
  // parallelScale is half the viewport height: y = 2 maps to the top edge.
  ASSERT_TRUE(xf.project({ 2, 2, -1 }, v));
  EXPECT_DOUBLE_EQ(v.y, 80.0);
  EXPECT_DOUBLE_EQ(v.x, 90.0);
  EXPECT_DOUBLE_EQ(v.z, 1.0); // one unit further from the eye
  EXPECT_DOUBLE_EQ(xf.viewDistance(0.25, 1.75), 1.5);
}

TEST(ScreenTransform, PerspectiveDepthIsStableAndInvertible)
{
  Camera c;
  c.position = { 0, 0, 1e4 };
  c.viewAngle = 30;
  ScreenTransform xf(c, 500, 500, 500, 500, { 0, 0, 0 });
  ScreenVertex a, b;
  // Two points 1e-4 apart in depth, 1e4 away: the thesis' stable form keeps
  // the relative error of the distance at double-precision level.
  ASSERT_TRUE(xf.project({ 0, 0, 0 }, a));
  ASSERT_TRUE(xf.project({ 0, 0, -1e-4 }, b));
  EXPECT_EQ(a.z, 0.0);
  EXPECT_GT(b.z, a.z);
  const double d = xf.viewDistance(a.z, b.z) * xf.rayFactor(a.x, a.y);
  EXPECT_NEAR(d, 1e-4, 1e-4 * 1e-9);
  // The argument 1e4 + 1e-4 itself carries ulp(1e4) = 1.8e-12 of rounding,
  // 1.8e-8 relative to the 1e-4 offset: that bounds the agreement here.
  EXPECT_NEAR(xf.screenDepthOfViewDepth(1e4 + 1e-4), b.z, std::abs(b.z) * 5e-8);
}

TEST(ScreenTransform, PerspectiveRayFactorIsInverseCosine)
{
  Camera c;
  c.position = { 0, 0, 10 };
  c.viewAngle = 90; // focal length = half the height
  ScreenTransform xf(c, 200, 200, 200, 200, { 0, 0, 0 });
  EXPECT_DOUBLE_EQ(xf.rayFactor(100, 100), 1.0);
  EXPECT_NEAR(xf.rayFactor(200, 100), std::sqrt(2.0), 1e-12);
  ScreenVertex v;
  EXPECT_FALSE(xf.project({ 0, 0, 11 }, v)) << "behind the eye";
}

TEST(ScreenTransform, SampleDistanceKeepsTheViewportCovered)
{
  Camera c;
  c.parallel = true;
  c.position = { 0, 0, 5 };
  // 101 viewport pixels rendered at 34 image pixels: x = +-1 map to the edges.
  ScreenTransform xf(c, 101, 101, 34, 34, { 0, 0, 0 });
  ScreenVertex v;
  xf.project({ 1, 1, 0 }, v);
  EXPECT_NEAR(v.x, 34.0, 1e-12);
  EXPECT_NEAR(v.y, 34.0, 1e-12);
}

namespace
{
/// A general projection: a rotated frame and an image map that mixes x and
/// y and moves the principal point off the image centre.
Camera generalCamera(bool parallel)
{
  Camera c;
  c.parallel = parallel;
  c.position = { 0.4, -0.3, 6 };
  c.focalPoint = { 0, 0, 0 };
  Projection& p = c.projection;
  p.enabled = true;
  p.direction = { -0.1, 0.05, -1 };
  p.direction = (1 / std::sqrt(dot(p.direction, p.direction))) * p.direction;
  const Vec3 roughUp{ 0.2, 1, 0 };
  p.right = cross(p.direction, roughUp);
  p.right = (1 / std::sqrt(dot(p.right, p.right))) * p.right;
  p.up = cross(p.right, p.direction);
  const double ndc[6] = { 3.1, 0.4, 0.35, -0.25, 2.9, -0.6 };
  std::copy(ndc, ndc + 6, p.ndc);
  if (parallel)
    for (double& v : p.ndc)
      v *= 0.6;
  return c;
}
} // namespace

// pixelRay(project(p)) passes through p, for a general 2x3 image map (a
// shifted principal point, as tiles and off-axis screens have).
TEST(ScreenTransform, GeneralMapProjectsAndUnprojectsConsistently)
{
  for (bool parallel : { false, true })
  {
    const Camera c = generalCamera(parallel);
    ScreenTransform xf(c, 300, 200, 150, 100, { 0, 0, 0 });
    ASSERT_TRUE(xf.valid());
    for (const Vec3& p : { Vec3{ 0, 0, 0 }, Vec3{ 0.7, -0.4, 0.3 }, Vec3{ -1, 1, -1.5 } })
    {
      ScreenVertex v;
      ASSERT_TRUE(xf.project(p, v));
      Vec3 o, d;
      xf.pixelRay(v.x, v.y, o, d);
      const double t = xf.viewDepth(p) - xf.viewDepth(o);
      const Vec3 miss = o + t * d - p;
      EXPECT_LT(std::sqrt(dot(miss, miss)), 1e-12 * 6) << (parallel ? "parallel" : "perspective");
      if (!parallel)
        EXPECT_NEAR(xf.rayFactor(v.x, v.y), std::sqrt(dot(d, d)), 1e-14);
    }
    // The map itself: the point on the view axis lands on the map's
    // principal point, (ndc[2], ndc[5]) in normalized device coordinates.
    ScreenVertex axis;
    ASSERT_TRUE(xf.project(c.position + 3.0 * c.projection.direction, axis));
    if (!parallel)
    {
      EXPECT_NEAR(axis.x, 75 * (1 + c.projection.ndc[2]), 1e-9);
      EXPECT_NEAR(axis.y, 50 * (1 + c.projection.ndc[5]), 1e-9);
    }
  }
}

namespace
{
/// OpenGL's world -> clip matrix of a look-at camera with a frustum or an
/// orthographic box [l, r] x [b, t] at near n, far f (row-major).
void worldToClip(const Vec3& eye, const Vec3& focal, const Vec3& upHint, bool parallel, double l,
  double r, double b, double t, double n, double f, double m[16])
{
  const Vec3 dir = (1 / std::sqrt(dot(focal - eye, focal - eye))) * (focal - eye);
  Vec3 right = cross(dir, upHint);
  right = (1 / std::sqrt(dot(right, right))) * right;
  const Vec3 up = cross(right, dir);
  const Vec3 rows[3] = { right, up, -1.0 * dir };
  double view[16] = { 0 };
  for (int i = 0; i < 3; ++i)
  {
    view[4 * i] = rows[i].x;
    view[4 * i + 1] = rows[i].y;
    view[4 * i + 2] = rows[i].z;
    view[4 * i + 3] = -dot(rows[i], eye);
  }
  view[15] = 1;
  double proj[16] = { 0 };
  if (parallel)
  {
    proj[0] = 2 / (r - l);
    proj[3] = -(r + l) / (r - l);
    proj[5] = 2 / (t - b);
    proj[7] = -(t + b) / (t - b);
    proj[10] = -2 / (f - n);
    proj[11] = -(f + n) / (f - n);
    proj[15] = 1;
  }
  else
  {
    proj[0] = 2 * n / (r - l);
    proj[2] = (r + l) / (r - l);
    proj[5] = 2 * n / (t - b);
    proj[6] = (t + b) / (t - b);
    proj[10] = -(f + n) / (f - n);
    proj[11] = -2 * f * n / (f - n);
    proj[14] = -1;
  }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
    {
      m[4 * i + j] = 0;
      for (int k = 0; k < 4; ++k)
        m[4 * i + j] += proj[4 * i + k] * view[4 * k + j];
    }
}
} // namespace

// A matrix of a plain camera gives the plain camera's pixels, its near
// plane and its depth row; a shifted frustum is a crop of a larger image.
TEST(ScreenTransform, WorldToClipMatrixIsTheCameraThatMadeIt)
{
  const Vec3 eye{ 1, 2, 8 }, focal{ 0, 0, 0 }, up{ 0, 1, 0 };
  for (bool parallel : { false, true })
  {
    Camera plain;
    plain.position = eye;
    plain.focalPoint = focal;
    plain.viewUp = up;
    plain.viewAngle = 40;
    plain.parallel = parallel;
    plain.parallelScale = 1.5;
    plain.nearClip = parallel ? 0 : 0.5;
    const double n = 0.5, f = 30, aspect = 1.5;
    const double h = parallel ? 1.5 : n * std::tan(20 * M_PI / 180);
    // The large image: 3x the size; its middle-right tile as a frustum.
    const ScreenTransform large(plain, 450, 300, 450, 300, focal);
    double m[16];
    worldToClip(eye, focal, up, parallel, h * aspect / 3, h * aspect, -h / 3, h / 3, n, f, m);
    Camera tile;
    std::string why;
    ASSERT_TRUE(cameraFromWorldToClip(m, tile, why)) << why;
    EXPECT_EQ(tile.parallel, parallel);
    if (!parallel)
    {
      EXPECT_NEAR(tile.nearClip, n, 1e-12);
      EXPECT_NEAR(tile.projection.viewDepthOfNdc(1, false), f, 1e-9);
      EXPECT_NEAR(std::sqrt(dot(tile.position - eye, tile.position - eye)), 0, 1e-12);
    }
    const ScreenTransform part(tile, 150, 100, 150, 100, focal);
    ASSERT_TRUE(part.valid());
    for (const Vec3& p : { Vec3{ 0, 0, 0 }, Vec3{ 0.9, 0.1, 0.2 }, Vec3{ 1.3, -0.2, -0.5 } })
    {
      ScreenVertex a, b;
      ASSERT_TRUE(large.project(p, a));
      ASSERT_TRUE(part.project(p, b));
      EXPECT_NEAR(b.x, a.x - 300, 1e-9);
      EXPECT_NEAR(b.y, a.y - 100, 1e-9);
      EXPECT_NEAR(part.viewDepth(p) - part.viewDepth(focal),
        large.viewDepth(p) - large.viewDepth(focal), 1e-12);
    }
  }
}

TEST(ScreenTransform, WorldToClipMatricesOutsideThePinholeModelAreRefused)
{
  double m[16];
  worldToClip({ 0, 0, 5 }, { 0, 0, 0 }, { 0, 1, 0 }, false, -1, 1, -1, 1, 1, 10, m);
  Camera c;
  std::string why;
  ASSERT_TRUE(cameraFromWorldToClip(m, c, why)) << why;
  const auto refused = [&](int k, double v, const char* reason)
  {
    double bad[16];
    std::copy(m, m + 16, bad);
    bad[k] = v;
    Camera out;
    std::string w;
    EXPECT_FALSE(cameraFromWorldToClip(bad, out, w)) << reason;
    EXPECT_NE(w.find(reason), std::string::npos) << w;
    EXPECT_FALSE(ScreenTransform(out, 10, 10, 10, 10, { 0, 0, 0 }).valid()) << reason;
  };
  refused(8, 0.3, "oblique near plane"); // depth varies with x
  refused(0, -m[0], "mirrors");          // x flipped
  refused(5, 0, "onto a line");          // y lost
  refused(1, std::nan(""), "not finite");
  double ortho[16];
  worldToClip({ 0, 0, 5 }, { 0, 0, 0 }, { 0, 1, 0 }, true, -1, 1, -1, 1, 1, 10, ortho);
  ortho[8] = 0.2; // the depth row oblique to the parallel rays
  Camera out;
  EXPECT_FALSE(cameraFromWorldToClip(ortho, out, why));
  EXPECT_NE(why.find("oblique"), std::string::npos) << why;
}
