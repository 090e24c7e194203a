// Volume shading. Per-point gradients against linear fields, the shaded
// colour against the Phong formula, and neutral shading changing nothing.
#include "CoreTestUtil.h"
#include "slv/Gradients.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace slv;
using slvtest::boxGrid;
using slvtest::kuhnTets;

namespace
{
const Vec3 kGrad{ 0.12, -0.2, 0.25 }; // of s(p) = 0.5 + kGrad . p

double linear(const Vec3& p)
{
  return 0.5 + dot(kGrad, p);
}

/// A warped structured grid (non-planar faces) of the linear field.
Grid warpedLinear()
{
  StructuredInput in;
  const int n = 5;
  in.dims = { n, n, n };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        Vec3 p{ -1 + 2.0 * i / (n - 1), -1 + 2.0 * j / (n - 1), -1 + 2.0 * k / (n - 1) };
        p.x += 0.15 * std::sin(2 * p.y) * std::cos(1.5 * p.z);
        in.points.push_back(p);
        in.scalars.push_back(float(linear(p)));
      }
  BuildReport report;
  return buildStructuredGrid(std::move(in), report);
}
} // namespace

// Green-Gauss over each cell's face triangles is exact for a linear field,
// in any cell shape: hexahedra, warped hexahedra (non-planar faces split in
// two), 4-split faces and jittered tetrahedra. Bound 1e-6: the scalars are
// float (relative 6e-8 of values near 0.5, over cells 0.5 wide).
TEST(Shading, PointGradientsOfLinearFieldsAreExact)
{
  Grid hexes = boxGrid({ -1, -1, -1 }, { 1, 1, 1 }, 4, linear);
  Grid warped = warpedLinear();
  Grid tets = kuhnTets({ -1, -1, -1 }, { 1, 1, 1 }, 3, 0.1, 11, linear);
  StructuredInput four;
  four.dims = { 3, 3, 3 };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
      {
        const Vec3 p{ i - 1.0, j - 1.0, k - 1.0 };
        four.points.push_back(p);
        four.scalars.push_back(float(linear(p)));
      }
  four.quadSplit = 4;
  BuildReport report;
  Grid split = buildStructuredGrid(std::move(four), report);
  for (const Grid* g : { &hexes, &warped, &tets, &split })
  {
    const std::vector<Vec3> grad = pointGradients(*g);
    ASSERT_EQ(grad.size(), g->points.size());
    double worst = 0;
    for (const Vec3& v : grad)
    {
      const Vec3 e = v - kGrad;
      worst = std::max(worst, std::sqrt(dot(e, e)));
    }
    EXPECT_LT(worst, 1e-6);
  }
  Grid cells = boxGrid({ -1, -1, -1 }, { 1, 1, 1 }, 3);
  cells.cellScalars = true;
  cells.scalars.assign(cells.numberOfCells(), 0.5f);
  EXPECT_TRUE(pointGradients(cells).empty()) << "cell scalars: constant in each cell";
}

namespace
{
struct ShadedScene
{
  Grid grid = boxGrid({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 3, linear);
  TransferTable tf;
  ShadedScene()
  {
    grid.gradients = pointGradients(grid);
    const float rgb[6] = { 0.8f, 0.5f, 0.2f, 0.8f, 0.5f, 0.2f }, a[2] = { 0.4f, 0.4f };
    tf = TransferTable::fromSamples(0.0, 1.0, rgb, a, 2, 1.0);
  }
};

RenderSettings shaded(double ka, double kd, double ks, double power)
{
  RenderSettings rs;
  rs.shading.enabled = true;
  rs.shading.ambient = ka;
  rs.shading.diffuse = kd;
  rs.shading.specular = ks;
  rs.shading.specularPower = power;
  const Vec3 l{ 0.3, 0.5, 0.8 };
  rs.lights.push_back({ (1.0 / std::sqrt(dot(l, l))) * l, { 1.0, 0.9, 0.8 } });
  rs.earlyTerminationOpacity = 1.0;
  return rs;
}
} // namespace

// Shading on but neutral (ambient 1, diffuse and specular 0) is the same
// image bit for bit: it is not active, whether the scene's kernel or the
// generic one runs; and the shading path with a neutral tint agrees too.
TEST(Shading, NeutralShadingChangesNothing)
{
  ShadedScene sc;
  const Camera c = slvtest::orthoCamera();
  RenderSettings plain;
  plain.integration = IntegrationMethod::Homogeneous;
  plain.earlyTerminationOpacity = 1.0;
  const Image base = slvtest::renderGrids({ &sc.grid }, c, 32, 32, sc.tf, plain);
  for (bool generic : { false, true })
  {
    RenderSettings rs = shaded(1, 0, 0, 10);
    rs.genericKernel = generic;
    rs.integration = IntegrationMethod::Homogeneous;
    RenderStats stats;
    EXPECT_EQ(slvtest::renderGrids({ &sc.grid }, c, 32, 32, sc.tf, rs, &stats).rgba, base.rgba);
    EXPECT_STREQ(stats.kernel, generic ? "generic" : "minimal, parallel, homogeneous");
  }
  // The shading path itself with a gain of exactly 1 and a specular term
  // below rounding: still the same bits.
  RenderSettings rs = shaded(1, 0, 1e-300, 10);
  RenderStats stats;
  EXPECT_EQ(slvtest::renderGrids({ &sc.grid }, c, 32, 32, sc.tf, rs, &stats).rgba, base.rgba);
  EXPECT_STREQ(stats.kernel, "generic") << "this one shades";
}

// A box of a linear field (constant gradient) of one colour and opacity,
// one directional light: every pixel is min(1, c (ka + kd (n.l)+) + ks
// ((n.h)+)^p) alpha, n the unit gradient turned towards the eye, h the half
// vector, alpha = 1 - exp(-sigma L). Parallel (one view direction) and
// perspective (one per pixel); homogeneous and pre-integrated (exact here:
// colour and opacity constant). Bound 1e-6: float compositing.
TEST(Shading, MatchesThePhongFormula)
{
  ShadedScene sc;
  const PreIntegrationTable pre(sc.tf, 64);
  const double sigma = -std::log1p(-0.4);
  for (bool parallel : { true, false })
    for (IntegrationMethod m : { IntegrationMethod::Homogeneous, IntegrationMethod::PreIntegrated })
    {
      Camera c = slvtest::orthoCamera();
      if (!parallel)
      {
        c.parallel = false;
        c.position = { 0.3, -0.2, 3 };
        c.viewAngle = 30;
      }
      RenderSettings rs = shaded(0.2, 0.7, 0.5, 12);
      rs.integration = m;
      rs.preIntegration = &pre;
      const int n = 32;
      RenderStats stats;
      const Image im = slvtest::renderGrids({ &sc.grid }, c, n, n, sc.tf, rs, &stats);
      EXPECT_STREQ(stats.kernel, "generic");
      const Light& light = rs.lights[0];
      double worst = 0;
      int inside = 0;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
          Vec3 o, d;
          slvtest::pixelRay(c, n, i, j, o, d);
          double t0, t1;
          if (!slvtest::chordRange({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, o, d, 0, {}, t0, t1))
            continue;
          const double L = std::sqrt(dot(d, d)) * (t1 - t0);
          // Skip grazing rays near the box's silhouette (in or out by the fill rule).
          if (L < 1e-3)
            continue;
          ++inside;
          const Vec3 view = (-1.0 / std::sqrt(dot(d, d))) * d;
          Vec3 nrm = (1.0 / std::sqrt(dot(kGrad, kGrad))) * kGrad;
          if (dot(nrm, view) < 0)
            nrm = -1.0 * nrm;
          Vec3 h = light.direction + view;
          h = (1.0 / std::sqrt(dot(h, h))) * h;
          const double nl = std::max(0.0, dot(nrm, light.direction));
          const double nh = std::max(0.0, dot(nrm, h));
          const double base[3] = { 0.8, 0.5, 0.2 };
          const double lc[3] = { light.colour.x, light.colour.y, light.colour.z };
          const double alpha = -std::expm1(-sigma * L);
          for (int k = 0; k < 3; ++k)
          {
            const double colour =
              std::min(1.0, base[k] * (0.2 + 0.7 * lc[k] * nl) + 0.5 * lc[k] * std::pow(nh, 12));
            worst =
              std::max(worst, std::abs(im.rgba[4 * (std::size_t(j) * n + i) + k] - colour * alpha));
          }
        }
      std::printf("%s, %s: worst %.2e over %d pixels\n", parallel ? "parallel" : "perspective",
        m == IntegrationMethod::Homogeneous ? "homogeneous" : "pre-integrated", worst, inside);
      EXPECT_GT(inside, 200);
      EXPECT_LT(worst, 1e-6);
    }
}

// Gradient opacity: every sample's opacity per unit distance a is scaled by
// f(|grad s|). A box of one linear field (|grad s| = 0.34 everywhere) of
// opacity 0.4 per unit: alpha = 1 - (1 - 0.4 f)^L. f = 0.5 for the
// magnitude here (a ramp from 1 at 0 to 0 at 0.68); f = 1 everywhere is
// inactive and changes nothing, bit for bit. Homogeneous and pre-integrated;
// bound 1e-6 (float compositing).
TEST(Shading, GradientOpacityScalesTheOpacity)
{
  ShadedScene sc;
  const PreIntegrationTable pre(sc.tf, 64);
  const Camera c = slvtest::orthoCamera();
  const double m = std::sqrt(dot(kGrad, kGrad));
  RenderSettings plain;
  plain.earlyTerminationOpacity = 1.0;
  const Image base = slvtest::renderGrids({ &sc.grid }, c, 32, 32, sc.tf, plain);
  RenderSettings ones = plain;
  ones.gradientOpacity.factors.assign(8, 1.0f);
  RenderStats stats;
  EXPECT_EQ(slvtest::renderGrids({ &sc.grid }, c, 32, 32, sc.tf, ones, &stats).rgba, base.rgba);
  EXPECT_STRNE(stats.kernel, "generic") << "f = 1 is not active";
  for (IntegrationMethod method :
    { IntegrationMethod::Homogeneous, IntegrationMethod::PreIntegrated })
  {
    RenderSettings rs = plain;
    rs.integration = method;
    rs.preIntegration = &pre;
    rs.gradientOpacity.lo = 0;
    rs.gradientOpacity.hi = 2 * m;
    rs.gradientOpacity.factors = { 1.0f, 0.0f };
    const Image im = slvtest::renderGrids({ &sc.grid }, c, 32, 32, sc.tf, rs, &stats);
    EXPECT_STREQ(stats.kernel, "generic");
    const double worst = slvtest::squareAlphaError(im, 0.4 * 0.5); // L = 1
    EXPECT_LT(worst, 1e-6) << int(method);
  }
}

// Non-finite gradient opacity factors (a fuzzer find) count clamped to
// [0, 1], NaN as 0: all-Inf factors act as 1 (the generic kernel's image
// without gradient opacity, bit for bit), a NaN factor as 0 (nothing
// shows); no pixel is NaN.
TEST(Shading, NonFiniteGradientOpacityFactorsAreClamped)
{
  ShadedScene sc;
  const Camera c = slvtest::orthoCamera();
  RenderSettings generic;
  generic.genericKernel = true;
  const Image plain = slvtest::renderGrids({ &sc.grid }, c, 16, 16, sc.tf, generic);
  const float inf = std::numeric_limits<float>::infinity();
  RenderSettings rs;
  rs.gradientOpacity.lo = rs.gradientOpacity.hi = 0.4;
  rs.gradientOpacity.factors = { inf, inf };
  EXPECT_EQ(slvtest::renderGrids({ &sc.grid }, c, 16, 16, sc.tf, rs).rgba, plain.rgba);
  rs.gradientOpacity.factors = { std::numeric_limits<float>::quiet_NaN(), inf, 1.5f };
  const Image nan = slvtest::renderGrids({ &sc.grid }, c, 16, 16, sc.tf, rs);
  for (float v : nan.rgba)
    ASSERT_EQ(v, 0.0f);
}

// Lights with non-finite colours or unusable directions (a fuzzer find: an
// infinite colour times a transparent sample's zero weight made NaN
// pixels): a colour channel counts as 0 if NaN or negative and at most 1e6,
// a light without a finite non-zero direction as no light, and a direction
// counts as its unit vector. No pixel is NaN.
TEST(Shading, NonFiniteLightsAreMadeUsable)
{
  ShadedScene sc;
  const Camera c = slvtest::orthoCamera();
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  RenderSettings base = shaded(0.2, 0.7, 0.5, 12);
  base.lights = { { { 0.6, 0.0, 0.8 }, { 0.5, 1e6, 0.0 } } };
  const Image want = slvtest::renderGrids({ &sc.grid }, c, 16, 16, sc.tf, base);
  RenderSettings rs = base;
  rs.lights = { { { 3.0, 0.0, 4.0 }, { 0.5, inf, nan } }, { { nan, 0, 1 }, { 1, 1, 1 } },
    { { 0, 0, 0 }, { 1, 1, 1 } }, { { inf, 0, 0 }, { 1, 1, 1 } } };
  const Image got = slvtest::renderGrids({ &sc.grid }, c, 16, 16, sc.tf, rs);
  EXPECT_EQ(got.rgba, want.rgba);
  bool lit = false;
  for (float v : got.rgba)
  {
    ASSERT_TRUE(v >= 0 && v <= 1) << v;
    lit = lit || v > 0;
  }
  EXPECT_TRUE(lit);
  // A transparent volume under an infinite light stays black, not NaN.
  RenderSettings clear = rs;
  const TransferTable none = slvtest::constantTable(0.0f);
  for (float v : slvtest::renderGrids({ &sc.grid }, c, 16, 16, none, clear).rgba)
    ASSERT_EQ(v, 0.0f);
}
