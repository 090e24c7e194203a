// Integration methods: homogeneous (3.1.6), pre-integrated, subdivided.
#include "CoreTestUtil.h"
#include "slv/PreIntegration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace slv;
using slvtest::alphaAt;
using slvtest::boxGrid;
using slvtest::maxAbsDiff;

namespace
{
/// Colour from red to blue; opacity per unit length from a0 at s = 0 over
/// a1 at s = 0.5 to a2 at s = 1 (a kink at 0.5), sampled n times.
TransferTable kinkTable(float a0, float a1, float a2, int n = 4097)
{
  std::vector<float> rgb(3 * n), alpha(n);
  for (int k = 0; k < n; ++k)
  {
    const double s = double(k) / (n - 1);
    rgb[3 * k] = float(1 - s);
    rgb[3 * k + 1] = float(0.5 * s);
    rgb[3 * k + 2] = float(s);
    alpha[k] = float(s < 0.5 ? a0 + (a1 - a0) * s / 0.5 : a1 + (a2 - a1) * (s - 0.5) / 0.5);
  }
  return TransferTable::fromSamples(0.0, 1.0, rgb.data(), alpha.data(), n, 1.0);
}
/// Extinction s0 at s = 0, s1 at 0.5, s2 at 1, linear in between (three
/// entries), colour from red to blue.
TransferTable sigmaKinkTable(float s0, float s1, float s2)
{
  TransferTable t;
  t.lo = 0;
  t.hi = 1;
  t.entries = { { 1, 0, 0, s0 }, { 0.5f, 0.25f, 0.5f, s1 }, { 0, 0.5f, 1, s2 } };
  return t;
}
Camera tilted()
{
  Camera c = slvtest::orthoCamera();
  c.position = { 2.5, 1.5, 6 };
  c.parallelScale = 0.9;
  return c;
}
} // namespace

TEST(PreIntegration, PsiMatchesClosedFormsAndTheTableItsStatedError)
{
  EXPECT_NEAR(PreIntegrationTable::psiExact(0, 0), 1.0, 1e-12);
  for (double tau : { 1e-3, 0.1, 1.0, 10.0, 100.0, 1e4 })
  {
    const double exact = -std::expm1(-tau) / tau;
    printf("tau %g psi %.15g exact %.15g rel %g\n", tau, PreIntegrationTable::psiExact(tau, tau),
      exact, PreIntegrationTable::psiExact(tau, tau) / exact - 1);
    EXPECT_NEAR(PreIntegrationTable::psiExact(tau, tau), exact, 1e-9 * exact) << tau;
  }
  // Linear extinction from 0 to tau: closed form with erf.
  for (double tau : { 0.5, 2.0, 8.0 })
  {
    const double exact = std::sqrt(M_PI / (2 * tau)) * std::erf(std::sqrt(tau / 2));
    EXPECT_NEAR(PreIntegrationTable::psiExact(0, tau), exact, 1e-9) << tau;
  }
  const PreIntegrationTable t(kinkTable(0.2f, 0.5f, 0.9f), 256);
  EXPECT_GT(t.statedError(), 0);
  EXPECT_LT(t.statedError(), 1e-3);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> g(0.0, 0.999);
  for (int k = 0; k < 2000; ++k)
  {
    const double gf = g(rng), gb = g(rng);
    const double tf = 1 / ((1 - gf) * (1 - gf)) - 1, tb = 1 / ((1 - gb) * (1 - gb)) - 1;
    EXPECT_LE(std::abs(t.psi(tf, tb) - PreIntegrationTable::psiExact(tf, tb)),
      1.01 * t.statedError() + 1e-7)
      << tf << " " << tb;
  }
  // A bigger table is more accurate.
  EXPECT_LT(
    PreIntegrationTable(kinkTable(0.2f, 0.5f, 0.9f), 512).statedError(), 0.6 * t.statedError());
}

TEST(PreIntegration, ThinPiecesUseTheSeriesWithinItsBound)
{
  // The series against quadrature over the whole region it serves
  // ((tau_f + tau_b) / 2 <= kSeriesDepth, tau >= 0), within its remainder
  // bound y^6 / 720, and psi() switching to it there.
  const PreIntegrationTable t(kinkTable(0.2f, 0.5f, 0.9f), 16);
  const double yMax = PreIntegrationTable::kSeriesDepth;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> g(0.0, 1.0);
  double worst = 0;
  for (int k = 0; k < 5000; ++k)
  {
    const double y = yMax * g(rng), split = g(rng);
    const double tf = 2 * y * split, tb = 2 * y - tf;
    const double exact = PreIntegrationTable::psiExact(tf, tb);
    const double err = std::abs(PreIntegrationTable::psiSeries(tf, tb) - exact);
    worst = std::max(worst, err);
    EXPECT_LE(err, std::pow(y, 6) / 720 + 1e-13) << tf << " " << tb;
    // A 16^2 table is far coarser: psi() must be the series here.
    EXPECT_EQ(t.psi(tf, tb), PreIntegrationTable::psiSeries(tf, tb));
  }
  EXPECT_LT(worst, 1e-7);
  // Just past the bound psi() is the table's.
  EXPECT_EQ(t.psi(0.3, 0.2), t.psiTable(0.3, 0.2));
  EXPECT_EQ(PreIntegrationTable::psiSeries(0, 0), 1.0);
}

TEST(PreIntegration, CurvedTablesReduceToFewBreakpointsWithinTolerance)
{
  // Extinction from a linear opacity ramp is a logarithm: curved everywhere.
  // The breakpoints must reproduce every entry, interpolated linearly between
  // them, within 1e-4 of the largest colour or extinction, with far fewer pieces
  // than entries. A straight 65536-entry table is one piece (and the search
  // is linear in the table's size).
  for (int n : { 4096, 65536 })
  {
    TransferTable t;
    t.lo = -1;
    t.hi = 3;
    for (int k = 0; k < n; ++k)
    {
      const float u = float(k) / (n - 1);
      t.entries.push_back({ u, 1 - u, 0.5f * u * u, float(-std::log1p(-0.3 * u)) });
    }
    const PreIntegrationTable pre(t, 16);
    const auto& br = pre.breakpoints();
    ASSERT_GE(br.size(), 2u);
    EXPECT_LT(br.size(), 200u) << n;
    EXPECT_EQ(br.front().s, t.lo);
    EXPECT_EQ(br.back().s, t.hi);
    const double sigmaMax = -std::log1p(-0.3);
    std::size_t b = 0;
    for (int k = 0; k < n; ++k)
    {
      const double s = t.lo + (t.hi - t.lo) * k / (n - 1);
      while (b + 2 < br.size() && br[b + 1].s <= s)
        ++b;
      const double w = (s - br[b].s) / (br[b + 1].s - br[b].s);
      const auto lerp = [w](float x, float y) { return x + (double(y) - x) * w; };
      const TransferTable::Entry& e = t.entries[k];
      EXPECT_LE(std::abs(lerp(br[b].e.r, br[b + 1].e.r) - e.r), 1.01e-4) << k;
      EXPECT_LE(std::abs(lerp(br[b].e.g, br[b + 1].e.g) - e.g), 1.01e-4) << k;
      EXPECT_LE(std::abs(lerp(br[b].e.b, br[b + 1].e.b) - e.b), 1.01e-4) << k;
      EXPECT_LE(std::abs(lerp(br[b].e.sigma, br[b + 1].e.sigma) - e.sigma), 1.01e-4 * sigmaMax)
        << k;
    }
  }
  TransferTable straight;
  for (int k = 0; k < 65536; ++k)
    straight.entries.push_back({ 0.25f, 0.5f, 0.75f, float(k) / 65535 });
  EXPECT_EQ(PreIntegrationTable(straight, 16).breakpoints().size(), 2u);
}

TEST(PreIntegration, BreakpointsAreWhereTheSlopeChanges)
{
  const PreIntegrationTable t(sigmaKinkTable(0.2f, 0.5f, 0.9f), 16);
  ASSERT_EQ(t.breakpoints().size(), 3u);
  EXPECT_DOUBLE_EQ(t.breakpoints()[0].s, 0.0);
  EXPECT_DOUBLE_EQ(t.breakpoints()[1].s, 0.5);
  EXPECT_DOUBLE_EQ(t.breakpoints()[2].s, 1.0);
}

TEST(PreIntegration, OpacityThroughAKinkedTransferFunctionIsExact)
{
  // The scalar is z + 0.5 through the slab z in [-0.5, 0.5] (linear along
  // each ray straight down): extinction is piecewise linear in depth with a
  // kink at z = 0, so the optical depth is two trapezoids.
  Grid g =
    boxGrid({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 2, [](const Vec3& p) { return p.z + 0.5; });
  const float s0 = 0.2f, s1 = 0.7f, s2 = 2.3f;
  const TransferTable tf = sigmaKinkTable(s0, s1, s2);
  const double tau = 0.5 * 0.5 * (s0 + s1) + 0.5 * 0.5 * (s1 + s2);
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  rs.integration = IntegrationMethod::PreIntegrated;
  const Image pre = slvtest::renderGrids({ &g }, slvtest::orthoCamera(), 20, 20, tf, rs);
  rs.integration = IntegrationMethod::Homogeneous;
  const Image hom = slvtest::renderGrids({ &g }, slvtest::orthoCamera(), 20, 20, tf, rs);
  const double exact = 1 - std::exp(-tau);
  EXPECT_NEAR(alphaAt(pre, 10, 10), exact, 1e-6);
  // Homogeneous takes sigma at the mean scalar 0.5 for the whole slab.
  EXPECT_NEAR(alphaAt(hom, 10, 10), 1 - std::exp(-s1), 1e-6);
  EXPECT_GT(std::abs(alphaAt(hom, 10, 10) - exact), 1e-3) << "the kink matters";
}

TEST(PreIntegration, SubdividedConvergesToPreIntegrated)
{
  const auto wavy = [](const Vec3& p)
  { return 0.5 + 0.45 * std::sin(3 * p.x + 2 * p.y) * std::cos(2.5 * p.z); };
  Grid g = boxGrid({ -0.6, -0.6, -0.6 }, { 0.6, 0.6, 0.6 }, 5, wavy);
  const TransferTable tf = kinkTable(0.05f, 0.9f, 0.1f); // sharp: a peak at 0.5
  const PreIntegrationTable table(tf, 512);
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  rs.integration = IntegrationMethod::PreIntegrated;
  rs.preIntegration = &table;
  const Image pre = slvtest::renderGrids({ &g }, tilted(), 48, 48, tf, rs);
  rs.integration = IntegrationMethod::Subdivided;
  double last = 1e30;
  for (int n = 1; n <= 512; n *= 2)
  {
    rs.subdivisions = n;
    const double d = maxAbsDiff(slvtest::renderGrids({ &g }, tilted(), 48, 48, tf, rs), pre);
    // Each doubling lowers the difference until it reaches the level of the
    // table's error (and float rounding of the sub-steps).
    if (last > 1e-4)
      EXPECT_LT(d, last) << n << " sub-steps";
    last = d;
  }
  printf("last %g table %g 256: %g\n", last, table.statedError(),
    PreIntegrationTable(tf, 256).statedError());
  EXPECT_LT(last, 1e-4) << "stated table error " << table.statedError();
}

TEST(PreIntegration, SumOfMediaFallsBackToSubdivided)
{
  Grid a = boxGrid(
    { -0.8, -0.5, -0.4 }, { 0.3, 0.5, 0.4 }, 4, [](const Vec3& p) { return 0.5 + 0.4 * p.x; });
  Grid b = boxGrid(
    { -0.2, -0.5, -0.3 }, { 0.8, 0.5, 0.3 }, 5, [](const Vec3& p) { return 0.5 - 0.4 * p.z; });
  const TransferTable tf = kinkTable(0.1f, 0.6f, 0.2f);
  RenderSettings rs;
  rs.overlap = OverlapPolicy::Sum;
  rs.integration = IntegrationMethod::PreIntegrated;
  rs.subdivisions = 16;
  const Image pre = slvtest::renderGrids({ &a, &b }, tilted(), 32, 32, tf, rs);
  rs.integration = IntegrationMethod::Subdivided;
  const Image sub = slvtest::renderGrids({ &a, &b }, tilted(), 32, 32, tf, rs);
  EXPECT_EQ(pre.rgba, sub.rgba);
}

namespace
{
/// The box [-0.6, 0.6]^3 as an n^3 structured grid whose i index runs along
/// +x, or along -x when `flipped` (same cells, the other quad diagonals).
Grid orderedBox(int n, bool flipped, int quadSplit, const std::function<double(const Vec3&)>& f)
{
  StructuredInput in;
  in.dims = { n, n, n };
  in.quadSplit = quadSplit;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const int ii = flipped ? n - 1 - i : i;
        const Vec3 p{ -0.6 + 1.2 * ii / (n - 1), -0.6 + 1.2 * j / (n - 1),
          -0.6 + 1.2 * k / (n - 1) };
        in.points.push_back(p);
        in.scalars.push_back(static_cast<float>(f(p)));
      }
  BuildReport report;
  return buildStructuredGrid(std::move(in), report);
}
} // namespace

TEST(QuadSplit, FourTrianglesPerQuadDoNotDependOnTheDiagonal)
{
  // A saddle on every face (x * y): two triangles interpolate it along one
  // diagonal or the other (thesis Figure 4.10), four around the centre do
  // not depend on the index order.
  const auto saddle = [](const Vec3& p) { return 0.5 + 0.8 * p.x * p.y + 0.2 * p.z; };
  const TransferTable tf = kinkTable(0.05f, 0.9f, 0.1f);
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  RenderStats s2, s4;
  Grid a2 = orderedBox(3, false, 2, saddle), b2 = orderedBox(3, true, 2, saddle);
  Grid a4 = orderedBox(3, false, 4, saddle), b4 = orderedBox(3, true, 4, saddle);
  EXPECT_EQ(a4.faces->size(), 2 * a2.faces->size());
  EXPECT_EQ(a4.points.size(), 27u + 3u * 3 * 2 * 2) << "one centre per quad";
  const Camera cam = tilted();
  const Image i2a = slvtest::renderGrids({ &a2 }, cam, 40, 40, tf, rs, &s2);
  const Image i2b = slvtest::renderGrids({ &b2 }, cam, 40, 40, tf, rs);
  const Image i4a = slvtest::renderGrids({ &a4 }, cam, 40, 40, tf, rs, &s4);
  const Image i4b = slvtest::renderGrids({ &b4 }, cam, 40, 40, tf, rs);
  // The diagonal follows the corners' coordinates, not their IDs
  // (QuadDiagonal.h): reversing the index order changes neither image.
  EXPECT_LT(maxAbsDiff(i2a, i2b), 1e-5) << "the index order changed the two-triangle image";
  EXPECT_LT(maxAbsDiff(i4a, i4b), 1e-5) << "the index order changed the four-triangle one";
  EXPECT_GT(maxAbsDiff(i2a, i4a), 1e-2) << "two triangles and four interpolate the saddle alike";
  EXPECT_EQ(s2.stateErrors, 0u);
  EXPECT_EQ(s4.stateErrors, 0u);
  // A linear field is exact either way.
  const auto linear = [](const Vec3& p) { return 0.5 + 0.3 * p.x - 0.2 * p.y + 0.25 * p.z; };
  Grid l2 = orderedBox(4, false, 2, linear), l4 = orderedBox(4, true, 4, linear);
  EXPECT_LT(maxAbsDiff(slvtest::renderGrids({ &l2 }, cam, 40, 40, tf, rs),
              slvtest::renderGrids({ &l4 }, cam, 40, 40, tf, rs)),
    1e-5);
}

TEST(QuadSplit, UnstructuredHexahedraSplitTheSameWay)
{
  // One hexahedron, as an unstructured grid, 2- and 4-split, against the
  // structured 4-split of the same cell.
  const auto saddle = [](const Vec3& p) { return 0.5 + 0.8 * p.x * p.y + 0.2 * p.z; };
  Grid s4 = orderedBox(2, false, 4, saddle);
  UnstructuredInput in;
  const int order[8] = { 0, 1, 3, 2, 4, 5, 7, 6 }; // VTK hexahedron from the i-j-k corners
  for (int k = 0; k < 8; ++k)
  {
    const Vec3 p{ (k & 1) ? 0.6 : -0.6, (k & 2) ? 0.6 : -0.6, (k & 4) ? 0.6 : -0.6 };
    in.points.push_back(p);
    in.scalars.push_back(static_cast<float>(saddle(p)));
  }
  in.shapes = { CellShape::Hexahedron };
  in.offsets = { 0, 8 };
  for (int k : order)
    in.connectivity.push_back(k);
  in.quadSplit = 4;
  BuildReport report;
  Grid u4 = buildUnstructuredGrid(in, report);
  EXPECT_EQ(u4.faces->size(), 24u);
  EXPECT_EQ(u4.points.size(), 14u);
  const TransferTable tf = kinkTable(0.05f, 0.9f, 0.1f);
  RenderSettings rs;
  RenderStats st;
  const Image a = slvtest::renderGrids({ &s4 }, tilted(), 32, 32, tf, rs);
  const Image b = slvtest::renderGrids({ &u4 }, tilted(), 32, 32, tf, rs, &st);
  EXPECT_LT(maxAbsDiff(a, b), 1e-5);
  EXPECT_EQ(st.stateErrors, 0u);
}
