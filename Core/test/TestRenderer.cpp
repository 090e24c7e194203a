// End-to-end tests of the core renderer against analytic answers.
#include "CoreTestUtil.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace slv;
using slvtest::alphaAt;
using slvtest::boxGrid;
using slvtest::maxAbsDiff;
using slvtest::rms;

TEST(Renderer, OrthographicSlabMatchesBeerLambert)
{
  // Box [-0.5,0.5]^2 x [-0.3,0.3]: L = 0.6 along the view axis.
  Grid g = boxGrid({ -0.5, -0.5, -0.3 }, { 0.5, 0.5, 0.3 }, 2);
  const float alpha = 0.7f;
  TransferTable tf = slvtest::constantTable(alpha);
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  RenderStats stats;
  Image im = slvtest::renderGrids({ &g }, slvtest::orthoCamera(), 40, 40, tf, rs, &stats);
  const double expected = 1 - std::exp(std::log1p(-double(alpha)) * 0.6);
  int inside = 0;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i)
    {
      const double x = -1 + (i + 0.5) / 20, y = -1 + (j + 0.5) / 20;
      const bool in = std::abs(x) < 0.5 && std::abs(y) < 0.5;
      inside += in;
      EXPECT_NEAR(alphaAt(im, i, j), in ? expected : 0.0, 1e-6) << i << "," << j;
    }
  EXPECT_EQ(inside, 400);
  EXPECT_EQ(stats.stateErrors, 0u);
  EXPECT_EQ(stats.fragments, 800u) << "one entry and one exit per covered pixel";
}

TEST(Renderer, MeshInvarianceWithVerticesOnPixelCentresAndScanLines)
{
  // 20 px per unit: grid lines at multiples of 0.025 fall exactly on pixel
  // centres (x = -1 + (i + 0.5)/20) when n - 1 divides 40.
  TransferTable tf = slvtest::constantTable(0.5f);
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  const Vec3 lo{ -0.975, -0.975, -0.4 }, hi{ 0.975, 0.975, 0.4 };
  Grid one = boxGrid(lo, hi, 2);
  Grid fine = boxGrid(lo, hi, 40); // vertex spacing 0.05 = one pixel, on centres
  RenderStats sOne, sFine;
  Image a = slvtest::renderGrids({ &one }, slvtest::orthoCamera(), 40, 40, tf, rs, &sOne);
  Image b = slvtest::renderGrids({ &fine }, slvtest::orthoCamera(), 40, 40, tf, rs, &sFine);
  EXPECT_LT(maxAbsDiff(a, b), 1e-5);
  EXPECT_EQ(sFine.stateErrors, 0u);
  // Tilted view: faces everywhere in every orientation.
  Camera c = slvtest::orthoCamera();
  c.position = { 3, 2, 10 };
  Image ta = slvtest::renderGrids({ &one }, c, 40, 40, tf, rs);
  Image tb = slvtest::renderGrids({ &fine }, c, 40, 40, tf, rs, &sFine);
  EXPECT_LT(maxAbsDiff(ta, tb), 1e-5);
  EXPECT_EQ(sFine.stateErrors, 0u);
}

TEST(Renderer, OverlappingConstantBoxesEqualTheirUnion)
{
  TransferTable tf = slvtest::constantTable(0.6f);
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  Grid u = boxGrid({ -0.8, -0.5, -0.5 }, { 0.8, 0.5, 0.5 }, 2);
  Grid a = boxGrid({ -0.8, -0.5, -0.5 }, { 0.3, 0.5, 0.5 }, 3);
  Grid b = boxGrid({ -0.3, -0.5, -0.5 }, { 0.8, 0.5, 0.5 }, 4);
  Camera c = slvtest::orthoCamera();
  c.position = { 4, 3, 10 };
  for (OverlapPolicy p : { OverlapPolicy::Average, OverlapPolicy::Priority })
  {
    rs.overlap = p;
    RenderStats st;
    Image single = slvtest::renderGrids({ &u }, c, 48, 48, tf, rs);
    Image both = slvtest::renderGrids({ &a, &b }, c, 48, 48, tf, rs, &st);
    EXPECT_LT(maxAbsDiff(single, both), 1e-5) << "policy " << int(p);
    EXPECT_EQ(st.stateErrors, 0u);
  }
}

TEST(Renderer, SumAddsExtinction)
{
  const float alpha = 0.3f;
  TransferTable tf = slvtest::constantTable(alpha);
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  rs.overlap = OverlapPolicy::Sum;
  Grid a = boxGrid({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 2);
  Grid b = boxGrid({ -0.5, -0.5, -0.25 }, { 0.5, 0.5, 0.25 }, 2);
  Image im = slvtest::renderGrids({ &a, &b }, slvtest::orthoCamera(), 20, 20, tf, rs);
  const double sigma = -std::log1p(-double(alpha));
  // Every pixel: inside the square both boxes add their depths (1 + 0.5),
  // outside nothing (pixel centres are never on the square's edge here).
  int inside = 0;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i)
    {
      const double x = (i + 0.5) / 10 - 1, y = (j + 0.5) / 10 - 1;
      const bool in = std::abs(x) < 0.5 && std::abs(y) < 0.5;
      inside += in;
      EXPECT_NEAR(alphaAt(im, i, j), in ? 1 - std::exp(-sigma * (1.0 + 0.5)) : 0.0, 1e-6)
        << i << "," << j;
    }
  EXPECT_EQ(inside, 100);
}

TEST(Renderer, PerspectiveSlabUsesTheTruePathLength)
{
  Grid g = boxGrid({ -0.5, -0.5, -0.1 }, { 0.5, 0.5, 0.1 }, 2);
  TransferTable tf = slvtest::constantTable(0.4f);
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  Camera c;
  c.position = { 0, 0, 3 };
  c.viewAngle = 30;
  const int n = 64;
  Image im = slvtest::renderGrids({ &g }, c, n, n, tf, rs);
  const double f = 0.5 * n / std::tan(15 * M_PI / 180);
  const double sigma = -std::log1p(-0.4);
  for (int i : { 32, 36, 40 })
  {
    const double dx = (i + 0.5 - 32) / f, dy = 0.5 / f;
    const double L = 0.2 * std::sqrt(1 + dx * dx + dy * dy);
    EXPECT_NEAR(alphaAt(im, i, 32), 1 - std::exp(-sigma * L), 1e-6) << i;
  }
}

TEST(Renderer, LinearFieldIsInterpolatedAlongTheRay)
{
  // s = (z + 0.5) from 0 to 1 through the box, TF opacity linear in s: with
  // many cells along z, homogeneous integration converges to the integral.
  auto field = [](const Vec3& p) { return p.z + 0.5; };
  Grid g = boxGrid({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 33, field);
  const float rgb[6] = { 1, 1, 1, 1, 1, 1 };
  const float a[2] = { 0.0f, 0.9f };
  // Many samples so the table's linear sigma is accurate.
  std::vector<float> rgbN, aN;
  const int N = 1025;
  for (int k = 0; k < N; ++k)
  {
    const double s = double(k) / (N - 1);
    rgbN.insert(rgbN.end(), { 1, 1, 1 });
    aN.push_back(float(1 - std::exp(-s))); // sigma(s) = s exactly
  }
  (void)rgb;
  (void)a;
  TransferTable tf = TransferTable::fromSamples(0, 1, rgbN.data(), aN.data(), N, 1.0);
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  Image im = slvtest::renderGrids({ &g }, slvtest::orthoCamera(), 8, 8, tf, rs);
  // tau = integral_0^1 s ds = 1/2.
  EXPECT_NEAR(alphaAt(im, 4, 4), 1 - std::exp(-0.5), 2e-4);
}

TEST(Renderer, DepthLimitTruncatesPartialSegments)
{
  Grid g = boxGrid({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 2);
  TransferTable tf = slvtest::constantTable(0.5f);
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  std::vector<double> depth(16 * 16, std::numeric_limits<double>::infinity());
  depth[8 * 16 + 8] = 10.0 - 0.25; // view depth: eye at z = 10, opaque at z = 0.25
  depth[8 * 16 + 9] = 10.0 - 1.0;  // in front of the box: nothing
  Image im =
    slvtest::renderGrids({ &g }, slvtest::orthoCamera(), 16, 16, tf, rs, nullptr, depth.data());
  const double sigma = std::log(2.0);
  EXPECT_NEAR(alphaAt(im, 8, 8), 1 - std::exp(-sigma * 0.25), 1e-6);
  EXPECT_NEAR(alphaAt(im, 9, 8), 0.0, 1e-7);
  EXPECT_NEAR(alphaAt(im, 7, 8), 0.5, 1e-6);
}

TEST(Renderer, EarlyTerminationStopsAtThreshold)
{
  Grid g = boxGrid({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 11);
  TransferTable tf = slvtest::constantTable(0.95f);
  RenderSettings rs;
  rs.earlyTerminationOpacity = 0.5;
  Image im = slvtest::renderGrids({ &g }, slvtest::orthoCamera(), 8, 8, tf, rs);
  // Each 0.1 slab adds 1 - 0.05^0.1 = 0.259: the ray stops at the 3rd (0.59).
  const double per = 1 - std::pow(0.05, 0.1);
  const double after3 = 1 - std::pow(1 - per, 3);
  EXPECT_NEAR(alphaAt(im, 4, 4), after3, 1e-5);
}

TEST(Renderer, ImagesAreBitwiseIdenticalForAnyThreadCount)
{
  // Overlapping grids with a varying field, a perspective view and an
  // awkward height (not a multiple of the band size): every thread count
  // must give the same bits, fragments and statistics.
  auto field = [](const Vec3& p)
  { return 0.5 + 0.4 * std::sin(3 * p.x) * std::cos(2 * p.y) + 0.2 * p.z; };
  Grid a = boxGrid({ -0.6, -0.5, -0.5 }, { 0.3, 0.5, 0.5 }, 9, field);
  Grid b = boxGrid({ -0.2, -0.6, -0.4 }, { 0.7, 0.4, 0.6 }, 7, field);
  std::vector<float> rgb, alpha;
  for (int k = 0; k < 64; ++k)
  {
    rgb.insert(rgb.end(), { k / 63.0f, 0.5f, 1 - k / 63.0f });
    alpha.push_back(0.8f * k / 63.0f);
  }
  TransferTable tf = TransferTable::fromSamples(0, 1, rgb.data(), alpha.data(), 64, 0.3);
  Camera c;
  c.position = { 1.5, 1.2, 2.5 };
  RenderSettings rs;
  std::vector<float> first;
  RenderStats firstStats;
  for (int threads : { 1, 2, 3, 7 })
  {
    rs.threads = threads;
    RenderStats st;
    Image im = slvtest::renderGrids({ &a, &b }, c, 61, 53, tf, rs, &st);
    if (first.empty())
    {
      first = im.rgba;
      firstStats = st;
      continue;
    }
    EXPECT_EQ(im.rgba, first) << threads << " threads";
    EXPECT_EQ(st.fragments, firstStats.fragments);
    EXPECT_EQ(st.activeTriangles, firstStats.activeTriangles);
  }
  double sum = 0;
  for (std::size_t k = 3; k < first.size(); k += 4)
    sum += first[k];
  EXPECT_GT(sum, 100.0);
}

TEST(Renderer, ProgressReachesOneAndAnAbortLeavesNoImage)
{
  const Grid g = slvtest::kuhnTets({ -0.6, -0.6, -0.6 }, { 0.6, 0.6, 0.6 }, 4, 0.02, 5,
    [](const Vec3& p) { return 0.5 + 0.3 * p.x; });
  const TransferTable tf = slvtest::linearExtinction();
  Camera cam;
  cam.position = { 0.5, 0.4, 3.0 };
  for (int threads : { 1, 2 })
  {
    RenderSettings rs;
    rs.threads = threads;
    const Image plain = slvtest::renderGrids({ &g }, cam, 96, 80, tf, rs);
    // Progress: increasing fractions, the last 1, each once.
    std::vector<double> seen;
    rs.progress = [&](double f)
    {
      seen.push_back(f);
      return false;
    };
    RenderStats stats;
    const Image reported = slvtest::renderGrids({ &g }, cam, 96, 80, tf, rs, &stats);
    ASSERT_FALSE(seen.empty());
    EXPECT_TRUE(
      std::adjacent_find(seen.begin(), seen.end(), std::greater_equal<double>()) == seen.end());
    EXPECT_EQ(seen.back(), 1.0);
    if (threads == 1)
      EXPECT_EQ(seen.size(), 10u) << "one per band of 8 lines";
    EXPECT_FALSE(stats.aborted);
    EXPECT_EQ(slvtest::maxAbsDiff(plain, reported), 0.0) << "reporting changes nothing";
    // Abort at the first report: no image, and the next frame is the same
    // as one never interrupted.
    int calls = 0;
    rs.progress = [&](double)
    {
      ++calls;
      return true;
    };
    const Image aborted = slvtest::renderGrids({ &g }, cam, 96, 80, tf, rs, &stats);
    EXPECT_TRUE(stats.aborted);
    EXPECT_EQ(calls, 1);
    EXPECT_EQ(aborted.width, 0);
    EXPECT_TRUE(aborted.rgba.empty());
    rs.progress = nullptr;
    const Image after = slvtest::renderGrids({ &g }, cam, 96, 80, tf, rs, &stats);
    EXPECT_FALSE(stats.aborted);
    EXPECT_EQ(slvtest::maxAbsDiff(plain, after), 0.0);
  }
}
