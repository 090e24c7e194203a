// BlendMode::Isosurface against closed forms: a box whose field is linear
// along the view direction crosses each iso-value on one plane, so every
// pixel that sees the box shows the transfer function's colour and opacity
// at that value, composited front to back over the values crossed.
#include "CoreTestUtil.h"

#include <gtest/gtest.h>

#include "slv/Gradients.h"
#include "slv/Renderer.h"
#include "slv/TransferTable.h"

#include <algorithm>
#include <array>
#include <cmath>

using namespace slv;

namespace
{
// s = z + 0.5: 0 at the back face (z = -0.5), 1 at the front (the camera
// looks down -z from z = 10).
Grid linearBox(int n)
{
  return slvtest::boxGrid(
    { -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, n, [](const Vec3& p) { return p.z + 0.5; });
}

// Colour (s, 1 - s, 0.5), linear in s (two samples: the table's lookup is
// exact), opacity 0.6 (constant: the table interpolates extinction, which is
// not linear in opacity).
TransferTable rampTable()
{
  const float rgb[6] = { 0, 1, 0.5f, 1, 0, 0.5f };
  const float a[2] = { 0.6f, 0.6f };
  return TransferTable::fromSamples(0.0, 1.0, rgb, a, 2, 1.0);
}

std::array<double, 4> surfaceColour(double s)
{
  const double a = 0.6;
  return { s * a, (1 - s) * a, 0.5 * a, a };
}

// Front to back over the values in depth order.
std::array<double, 4> over(const std::array<double, 4>& front, const std::array<double, 4>& back)
{
  std::array<double, 4> out;
  for (int c = 0; c < 4; ++c)
    out[c] = front[c] + (1 - front[3]) * back[c];
  return out;
}

Image renderIso(int n, const std::vector<double>& values)
{
  const Grid box = linearBox(n);
  RenderSettings rs;
  rs.blend = BlendMode::Isosurface;
  rs.isoValues = values;
  return slvtest::renderGrids({ &box }, slvtest::orthoCamera(), 40, 40, rampTable(), rs);
}

// Largest difference from `inside` over the pixels well inside the box's
// square, and from 0 well outside it; the count of inside pixels.
double worstError(const Image& im, const std::array<double, 4>& inside, int& seen)
{
  double worst = 0;
  seen = 0;
  for (int j = 0; j < im.height; ++j)
    for (int i = 0; i < im.width; ++i)
    {
      const double x = -1 + 2.0 * (i + 0.5) / im.width, y = -1 + 2.0 * (j + 0.5) / im.height;
      const bool in = std::abs(x) < 0.49 && std::abs(y) < 0.49;
      const bool out = std::abs(x) > 0.51 || std::abs(y) > 0.51;
      if (!in && !out)
        continue;
      seen += in ? 1 : 0;
      for (int c = 0; c < 4; ++c)
      {
        const double got = im.rgba[4 * (std::size_t(j) * im.width + i) + c];
        worst = std::max(worst, std::abs(got - (in ? inside[c] : 0.0)));
      }
    }
  return worst;
}
} // namespace

TEST(Isosurface, OneValueShowsItsColourAndOpacity)
{
  for (double v : { 0.3, 0.9 })
  {
    int seen = 0;
    EXPECT_LT(worstError(renderIso(3, { v }), surfaceColour(v), seen), 1e-6) << v;
    EXPECT_GT(seen, 300);
  }
}

TEST(Isosurface, SeveralValuesCompositeInDepthOrder)
{
  // The front of the box holds the larger values: 0.75 is crossed first.
  const auto expected = over(surfaceColour(0.75), surfaceColour(0.25));
  for (const std::vector<double>& values :
    { std::vector<double>{ 0.25, 0.75 }, std::vector<double>{ 0.75, 0.25 } })
  {
    int seen = 0;
    EXPECT_LT(worstError(renderIso(3, values), expected, seen), 1e-6);
    EXPECT_GT(seen, 300);
  }
  // The reverse order gives another colour: the test can tell them apart.
  const auto reversed = over(surfaceColour(0.25), surfaceColour(0.75));
  EXPECT_GT(std::abs(reversed[0] - expected[0]), 0.05);
}

TEST(Isosurface, ValuesOutsideTheFieldDrawNothing)
{
  int seen = 0;
  EXPECT_EQ(worstError(renderIso(3, { -0.5, 1.5 }), { 0, 0, 0, 0 }, seen), 0.0);
  EXPECT_EQ(worstError(renderIso(3, {}), { 0, 0, 0, 0 }, seen), 0.0);
}

TEST(Isosurface, AValueOnAnInteriorFaceIsCrossedOnce)
{
  // With 5 points per edge the planes s = 0.25, 0.5, 0.75 are cell faces:
  // consecutive intervals share the value there, and it must count once.
  // The same box as one cell has no face there: the images agree.
  for (double v : { 0.25, 0.5, 0.75 })
  {
    const Image split = renderIso(5, { v });
    const Image whole = renderIso(2, { v });
    EXPECT_LT(slvtest::maxAbsDiff(split, whole), 1e-6) << v;
    int seen = 0;
    EXPECT_LT(worstError(split, surfaceColour(v), seen), 1e-6) << v;
  }
}

TEST(Isosurface, OverlappingCopiesOfTheFieldDrawOneSurface)
{
  // Average of two grids holding the same field is that field: one surface
  // where they overlap, not two.
  const Grid a = linearBox(3);
  const Grid b = linearBox(4);
  RenderSettings rs;
  rs.blend = BlendMode::Isosurface;
  rs.isoValues = { 0.4 };
  const Image im =
    slvtest::renderGrids({ &a, &b }, slvtest::orthoCamera(), 40, 40, rampTable(), rs);
  int seen = 0;
  EXPECT_LT(worstError(im, surfaceColour(0.4), seen), 1e-5);
  EXPECT_GT(seen, 300);
}

TEST(Isosurface, ShadingLightsTheSurfaceByTheFieldsGradient)
{
  // The gradient (0, 0, 1) faces the eye and a light behind it: diffuse
  // (n . l) = 1 and specular (n . h)^p = 1, so the colour c becomes
  // min(1, c (ka + kd) + ks); the opacity stays the value's.
  Grid box = linearBox(3);
  box.gradients = pointGradients(box);
  RenderSettings rs;
  rs.blend = BlendMode::Isosurface;
  rs.isoValues = { 0.3 };
  rs.shading.enabled = true;
  rs.shading.ambient = 0.3;
  rs.shading.diffuse = 0.5;
  rs.shading.specular = 0.1;
  rs.shading.specularPower = 20;
  rs.lights.push_back({ { 0, 0, 1 }, { 1, 1, 1 } });
  const Image im = slvtest::renderGrids({ &box }, slvtest::orthoCamera(), 40, 40, rampTable(), rs);
  const double a = 0.6, s = 0.3;
  const auto lit = [](double c) { return std::min(1.0, c * 0.8 + 0.1); };
  int seen = 0;
  EXPECT_LT(worstError(im, { lit(s) * a, lit(1 - s) * a, lit(0.5) * a, a }, seen), 1e-5);
  EXPECT_GT(seen, 300);
  // Without gradients on the grid the surface is left unshaded.
  Grid flat = linearBox(3);
  const Image unlit =
    slvtest::renderGrids({ &flat }, slvtest::orthoCamera(), 40, 40, rampTable(), rs);
  EXPECT_LT(worstError(unlit, surfaceColour(s), seen), 1e-5);
}

TEST(Isosurface, SumSortsTheSurfacesOfAllGridsByDepth)
{
  // Two single-cell grids share one interval: a rises to the front
  // (s = z + 0.5), b falls (s = 0.5 - z). With values 0.3 and 0.6 the
  // crossings lie at depths b 0.3, a 0.6, b 0.6, a 0.3 from the front; taken
  // grid by grid they would be 0.6, 0.3, 0.3, 0.6: another colour.
  const Grid a = linearBox(2);
  const Grid b = slvtest::boxGrid(
    { -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 2, [](const Vec3& p) { return 0.5 - p.z; });
  RenderSettings rs;
  rs.blend = BlendMode::Isosurface;
  rs.isoValues = { 0.3, 0.6 };
  rs.overlap = OverlapPolicy::Sum;
  const Image im =
    slvtest::renderGrids({ &a, &b }, slvtest::orthoCamera(), 40, 40, rampTable(), rs);
  const auto c3 = surfaceColour(0.3), c6 = surfaceColour(0.6);
  const auto expected = over(c3, over(c6, over(c6, c3)));
  const auto gridByGrid = over(c6, over(c3, over(c3, c6)));
  EXPECT_GT(std::abs(expected[0] - gridByGrid[0]), 0.01);
  int seen = 0;
  EXPECT_LT(worstError(im, expected, seen), 1e-5);
  EXPECT_GT(seen, 300);
}
