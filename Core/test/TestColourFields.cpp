// Colour from a field of its own (Grid::colourField: vtkVolumeProperty's
// dependent components). The scalars keep the opacity; the colour follows
// the field. Checked against closed forms (a slab of constant extinction
// whose colour is linear along the ray), against the ordinary path where
// both must agree, and across blend modes, overlap and processes.
#include "CoreTestUtil.h"

#include <gtest/gtest.h>

#include "slv/Renderer.h"
#include "slv/SortFirst.h"
#include "slv/TransferTable.h"

#include <array>
#include <cmath>

using namespace slv;

namespace
{
/// A colour linear in the point: (r, g, b) with r, g across the image and b
/// along the view axis (z), each inside [0, 1] on [-0.5, 0.5]^3.
Vec3 linearColour(const Vec3& p)
{
  return { 0.2 + 0.6 * (p.x + 0.5), 0.9 - 0.5 * (p.y + 0.5), 0.5 + 0.4 * p.z };
}

/// The unit box as an n^3 structured grid of constant scalar 0.5 whose
/// colour field is `colour` per point.
Grid colouredBox(int n, ColourSource source, const std::function<Vec3(const Vec3&)>& colour,
  const std::function<double(const Vec3&)>& scalar = nullptr)
{
  StructuredInput in;
  in.dims = { n, n, n };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const Vec3 p{ -0.5 + double(i) / (n - 1), -0.5 + double(j) / (n - 1),
          -0.5 + double(k) / (n - 1) };
        in.points.push_back(p);
        in.scalars.push_back(scalar ? float(scalar(p)) : 0.5f);
        in.colourField.push_back(colour(p));
      }
  in.colourSource = source;
  BuildReport report;
  Grid g = buildStructuredGrid(std::move(in), report);
  EXPECT_TRUE(report.error.empty()) << report.error;
  return g;
}

/// Front-to-back composite of colour c0 + (c1 - c0) u / L over length L of
/// constant extinction sigma: C = int c(u) sigma e^(-sigma u) du.
double linearColourIntegral(double c0, double c1, double sigma, double L)
{
  const double k = (c1 - c0) / L;
  const double a = -std::expm1(-sigma * L);
  return c0 * a + k * (a / sigma - L * std::exp(-sigma * L));
}

double worstAgainstClosedForm(const Image& im, double sigma)
{
  const int n = im.width;
  double worst = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const double x = -1 + 2.0 * (i + 0.5) / n, y = -1 + 2.0 * (j + 0.5) / n;
      if (std::abs(x) > 0.49 || std::abs(y) > 0.49)
        continue;
      // The ray looks down -z: it enters at z = 0.5 and leaves at -0.5.
      const Vec3 front = linearColour({ x, y, 0.5 }), back = linearColour({ x, y, -0.5 });
      const double want[4] = { linearColourIntegral(front.x, back.x, sigma, 1),
        linearColourIntegral(front.y, back.y, sigma, 1),
        linearColourIntegral(front.z, back.z, sigma, 1), -std::expm1(-sigma) };
      const float* px = &im.rgba[4 * (std::size_t(j) * n + i)];
      for (int c = 0; c < 4; ++c)
        worst = std::max(worst, std::abs(px[c] - want[c]));
    }
  return worst;
}

RenderSettings preIntegrated()
{
  RenderSettings rs;
  rs.integration = IntegrationMethod::PreIntegrated;
  rs.earlyTerminationOpacity = 1;
  return rs;
}
} // namespace

TEST(ColourFields, DirectColoursMatchTheClosedFormOfALinearColour)
{
  // Opacity 0.7 per unit length everywhere; the table's own colour (green)
  // must not show.
  const TransferTable tf = slvtest::constantTable(0.7f, 0, 1, 0);
  const double sigma = -std::log(1 - 0.7f);
  const Grid box = colouredBox(6, ColourSource::Direct, linearColour);
  // Pre-integration is exact for a colour linear along the ray.
  const Image pre =
    slvtest::renderGrids({ &box }, slvtest::orthoCamera(), 40, 40, tf, preIntegrated());
  EXPECT_LT(worstAgainstClosedForm(pre, sigma), 2e-5);
  // Subdivided: the midpoint rule per cell, close; Homogeneous: the mean
  // colour per cell, within the error of 5 constant pieces.
  RenderSettings sub = preIntegrated();
  sub.integration = IntegrationMethod::Subdivided;
  sub.subdivisions = 8;
  const Image mid = slvtest::renderGrids({ &box }, slvtest::orthoCamera(), 40, 40, tf, sub);
  EXPECT_LT(worstAgainstClosedForm(mid, sigma), 5e-4);
  RenderSettings hom = preIntegrated();
  hom.integration = IntegrationMethod::Homogeneous;
  const Image h = slvtest::renderGrids({ &box }, slvtest::orthoCamera(), 40, 40, tf, hom);
  const double homError = worstAgainstClosedForm(h, sigma);
  EXPECT_LT(homError, 5e-3);
  EXPECT_GT(homError, 1e-5) << "homogeneous pieces cannot be exact for a varying colour";
}

TEST(ColourFields, DirectColoursEqualTheTableWhereTheyAreTheTablesColours)
{
  // A ramp table (colour linear in s) and a scalar linear in space: a
  // direct colour equal to the table's colour of s at every point is the
  // ordinary image, on tetrahedra, in perspective, with opacity varying.
  const float rgb[6] = { 0.1f, 0.8f, 0.3f, 0.9f, 0.2f, 0.6f };
  const float a[2] = { 0.2f, 0.9f };
  const TransferTable tf = TransferTable::fromSamples(0, 1, rgb, a, 2, 1.0);
  const auto s = [](const Vec3& p) { return 0.5 + 0.3 * p.x - 0.4 * p.y + 0.2 * p.z; };
  Grid plain = slvtest::kuhnTets({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 4, 0.03, 11, s);
  Grid direct = slvtest::kuhnTets({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 4, 0.03, 11, s);
  direct.colourSource = ColourSource::Direct;
  for (float v : direct.scalars)
  {
    const TransferTable::Entry e = tf.lookup(v);
    direct.colourField.push_back({ e.r, e.g, e.b });
  }
  Camera cam;
  cam.position = { 1.2, 0.9, 2.4 };
  cam.viewAngle = 40;
  for (IntegrationMethod m : { IntegrationMethod::PreIntegrated, IntegrationMethod::Homogeneous })
  {
    RenderSettings rs = preIntegrated();
    rs.integration = m;
    rs.genericKernel = true; // the colour field forces it; the same arithmetic both ways
    const Image want = slvtest::renderGrids({ &plain }, cam, 48, 48, tf, rs);
    RenderStats st;
    const Image got = slvtest::renderGrids({ &direct }, cam, 48, 48, tf, rs, &st);
    EXPECT_GT(st.fragments, 1000u);
    EXPECT_LT(slvtest::maxAbsDiff(want, got), 2e-6) << int(m);
  }
}

TEST(ColourFields, AComponentIsMappedByTheColourFunction)
{
  // Two components: the opacity from a constant scalar, the colour from
  // the field through the table. The same as rendering the field itself
  // with an opacity that does not depend on it.
  const float rgb[6] = { 0.1f, 0.8f, 0.3f, 0.9f, 0.2f, 0.6f };
  const float a[2] = { 0.6f, 0.6f };
  const TransferTable tf = TransferTable::fromSamples(0, 1, rgb, a, 2, 1.0);
  const auto c = [](const Vec3& p) { return 0.5 + 0.4 * p.x + 0.3 * p.z; };
  const Grid byField = slvtest::boxGrid({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 7, c);
  const Grid byComponent = colouredBox(7, ColourSource::Component,
    [&](const Vec3& p) {
      return Vec3{ c(p), 0, 0 };
    });
  Camera cam;
  cam.position = { -1.1, 0.7, 2.2 };
  RenderSettings rs = preIntegrated();
  rs.genericKernel = true;
  const Image want = slvtest::renderGrids({ &byField }, cam, 40, 40, tf, rs);
  const Image got = slvtest::renderGrids({ &byComponent }, cam, 40, 40, tf, rs);
  EXPECT_LT(slvtest::maxAbsDiff(want, got), 2e-6);
}

TEST(ColourFields, TheColourFieldLeavesTheOpacityAlone)
{
  const TransferTable tf = slvtest::linearExtinction();
  const auto s = [](const Vec3& p) { return 0.5 + 0.45 * p.y; };
  const Grid plain = slvtest::boxGrid({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 6, s);
  const Grid direct = colouredBox(6, ColourSource::Direct, linearColour, s);
  for (IntegrationMethod m : { IntegrationMethod::PreIntegrated, IntegrationMethod::Homogeneous,
         IntegrationMethod::Subdivided })
  {
    RenderSettings rs = preIntegrated();
    rs.integration = m;
    rs.genericKernel = true;
    const Image a = slvtest::renderGrids({ &plain }, slvtest::orthoCamera(), 32, 32, tf, rs);
    const Image b = slvtest::renderGrids({ &direct }, slvtest::orthoCamera(), 32, 32, tf, rs);
    for (std::size_t k = 3; k < a.rgba.size(); k += 4)
      ASSERT_EQ(a.rgba[k], b.rgba[k]) << "method " << int(m) << ", value " << k / 4;
  }
}

TEST(ColourFields, CellColoursAreConstantPerCell)
{
  StructuredInput in;
  in.dims = { 3, 3, 3 };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        in.points.push_back({ -0.5 + 0.5 * i, -0.5 + 0.5 * j, -0.5 + 0.5 * k });
  in.cellScalars = true;
  in.colourSource = ColourSource::Direct;
  for (int c = 0; c < 8; ++c)
  {
    in.scalars.push_back(0.5f);
    in.colourField.push_back({ 0.2, 0.4, 0.6 });
  }
  BuildReport report;
  const Grid g = buildStructuredGrid(std::move(in), report);
  ASSERT_TRUE(report.error.empty()) << report.error;
  const TransferTable tf = slvtest::constantTable(0.5f, 1, 0, 0);
  const Image im =
    slvtest::renderGrids({ &g }, slvtest::orthoCamera(), 24, 24, tf, preIntegrated());
  const double a = 0.5; // unit length at opacity 0.5
  const float* px = &im.rgba[4 * (12 * 24 + 12)];
  EXPECT_NEAR(px[0], 0.2 * a, 1e-6);
  EXPECT_NEAR(px[1], 0.4 * a, 1e-6);
  EXPECT_NEAR(px[2], 0.6 * a, 1e-6);
  EXPECT_NEAR(px[3], a, 1e-6);
}

TEST(ColourFields, DirectColoursAreClampedAndNaNIsBlack)
{
  const TransferTable tf = slvtest::constantTable(0.5f);
  const Grid wild = colouredBox(3, ColourSource::Direct,
    [](const Vec3&) {
      return Vec3{ 7.0, -3.0, NAN };
    });
  const Image im =
    slvtest::renderGrids({ &wild }, slvtest::orthoCamera(), 16, 16, tf, preIntegrated());
  const float* px = &im.rgba[4 * (8 * 16 + 8)];
  EXPECT_NEAR(px[0], 0.5, 1e-6);
  EXPECT_EQ(px[1], 0.0f);
  EXPECT_EQ(px[2], 0.0f);
  EXPECT_NEAR(px[3], 0.5, 1e-6);
}

TEST(ColourFields, BlendModesTakeTheFieldsColour)
{
  const TransferTable tf = slvtest::constantTable(0.6f, 0, 1, 0);
  const auto s = [](const Vec3& p) { return 0.5 + 0.4 * p.z; };
  const Grid box = colouredBox(5, ColourSource::Direct, linearColour, s);
  const int n = 20, i = 10, j = 7;
  const double x = -1 + 2.0 * (i + 0.5) / n, y = -1 + 2.0 * (j + 0.5) / n;
  // Slice through z = 0.1: the colour there.
  RenderSettings slice;
  slice.blend = BlendMode::Slice;
  slice.slicePlane = { { 0, 0, 0.1 }, { 0, 0, 1 } };
  Image im = slvtest::renderGrids({ &box }, slvtest::orthoCamera(), n, n, tf, slice);
  const Vec3 at = linearColour({ x, y, 0.1 });
  const float* px = &im.rgba[4 * (j * n + i)];
  EXPECT_NEAR(px[0], 0.6 * at.x, 1e-5);
  EXPECT_NEAR(px[1], 0.6 * at.y, 1e-5);
  EXPECT_NEAR(px[2], 0.6 * at.z, 1e-5);
  // Maximum intensity: s is largest at the front face, z = 0.5.
  RenderSettings mip;
  mip.blend = BlendMode::MaximumIntensity;
  mip.genericKernel = true;
  im = slvtest::renderGrids({ &box }, slvtest::orthoCamera(), n, n, tf, mip);
  px = &im.rgba[4 * (j * n + i)];
  const Vec3 front = linearColour({ x, y, 0.5 });
  EXPECT_NEAR(px[2], 0.6 * front.z, 1e-5);
  // Isosurface s = 0.42 lies at z = -0.2.
  RenderSettings iso;
  iso.blend = BlendMode::Isosurface;
  iso.isoValues = { 0.42 };
  im = slvtest::renderGrids({ &box }, slvtest::orthoCamera(), n, n, tf, iso);
  px = &im.rgba[4 * (j * n + i)];
  const Vec3 surface = linearColour({ x, y, -0.2 });
  EXPECT_NEAR(px[2], 0.6 * surface.z, 1e-5);
  EXPECT_NEAR(px[0], 0.6 * surface.x, 1e-5);
}

TEST(ColourFields, OverlapAveragesPrioritisesAndMixesTheColours)
{
  const TransferTable tf = slvtest::constantTable(0.5f);
  const auto red = [](const Vec3&) { return Vec3{ 1, 0, 0 }; };
  const auto blue = [](const Vec3&) { return Vec3{ 0, 0, 1 }; };
  const Grid a = colouredBox(4, ColourSource::Direct, red);
  const Grid b = colouredBox(3, ColourSource::Direct, blue);
  const float* px = nullptr;
  RenderSettings rs = preIntegrated();
  rs.overlap = OverlapPolicy::Average;
  Image im = slvtest::renderGrids({ &a, &b }, slvtest::orthoCamera(), 16, 16, tf, rs);
  px = &im.rgba[4 * (8 * 16 + 8)];
  EXPECT_NEAR(px[0], 0.25, 1e-5);
  EXPECT_NEAR(px[2], 0.25, 1e-5);
  rs.overlap = OverlapPolicy::Priority;
  rs.priorityRule = PriorityRule::BlockOrder;
  im = slvtest::renderGrids({ &b, &a }, slvtest::orthoCamera(), 16, 16, tf, rs);
  px = &im.rgba[4 * (8 * 16 + 8)];
  EXPECT_NEAR(px[2], 0.5, 1e-5);
  EXPECT_EQ(px[0], 0.0f);
  // Sum: two media of equal extinction, half each, twice the optical depth.
  rs.overlap = OverlapPolicy::Sum;
  im = slvtest::renderGrids({ &a, &b }, slvtest::orthoCamera(), 16, 16, tf, rs);
  px = &im.rgba[4 * (8 * 16 + 8)];
  EXPECT_NEAR(px[3], 0.75, 1e-5);
  EXPECT_NEAR(px[0], 0.375, 1e-5);
  EXPECT_NEAR(px[2], 0.375, 1e-5);
}

TEST(ColourFields, TheBuildersRefuseAFieldOfTheWrongLength)
{
  StructuredInput in;
  in.dims = { 2, 2, 2 };
  for (int k = 0; k < 8; ++k)
  {
    in.points.push_back({ double(k & 1), double((k >> 1) & 1), double(k >> 2) });
    in.scalars.push_back(0.5f);
  }
  in.colourSource = ColourSource::Direct;
  in.colourField.resize(7);
  BuildReport report;
  buildStructuredGrid(in, report);
  EXPECT_FALSE(report.error.empty());

  UnstructuredInput u;
  u.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  u.scalars = { 0, 0, 0, 0 };
  u.shapes = { CellShape::Tetra };
  u.offsets = { 0, 4 };
  u.connectivity = { 0, 1, 2, 3 };
  u.colourSource = ColourSource::Component;
  BuildReport r2;
  buildUnstructuredGrid(u, r2);
  EXPECT_FALSE(r2.error.empty()) << "a colour source without its field";
  u.colourField.resize(4);
  BuildReport r3;
  const Grid ok = buildUnstructuredGrid(u, r3);
  EXPECT_TRUE(r3.error.empty()) << r3.error;
  EXPECT_EQ(ok.colourField.size(), ok.points.size());
}

TEST(ColourFields, QuadCentresTakeTheMeanColour)
{
  // Four triangles per quad add centre points: the colour field grows
  // with them, and a linear colour stays exact.
  const TransferTable tf = slvtest::constantTable(0.7f, 0, 1, 0);
  const double sigma = -std::log(1 - 0.7f);
  Grid box = colouredBox(4, ColourSource::Direct, linearColour);
  StructuredInput in;
  in.dims = { 4, 4, 4 };
  in.points = box.points;
  in.scalars = box.scalars;
  in.colourSource = ColourSource::Direct;
  in.colourField = box.colourField;
  in.quadSplit = 4;
  BuildReport report;
  const Grid four = buildStructuredGrid(std::move(in), report);
  ASSERT_TRUE(report.error.empty()) << report.error;
  EXPECT_EQ(four.colourField.size(), four.points.size());
  EXPECT_GT(four.points.size(), box.points.size());
  const Image im =
    slvtest::renderGrids({ &four }, slvtest::orthoCamera(), 32, 32, tf, preIntegrated());
  EXPECT_LT(worstAgainstClosedForm(im, sigma), 2e-5);
}
