#include "slv/ScreenTransform.h"

#include <gtest/gtest.h>

#include <cmath>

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
