// Depth profiles (RenderSettings::depthProfile): the simplified knots
// against the exact ones, the volume between two depths against closed
// forms, and against renderings that end at an opaque depth.
#include "CoreTestUtil.h"

#include "slv/DepthProfile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace slv;

namespace
{
DepthProfile onePixel(const std::vector<ProfileKnot>& knots)
{
  DepthProfile p;
  p.width = p.height = 1;
  p.knots = knots;
  p.offsets = { 0, static_cast<std::uint32_t>(knots.size()) };
  return p;
}

/// A ray's exact knots: depths increasing, with a surface's step now and
/// then; tau increasing, colour a random walk in [0, 1].
std::vector<ProfileKnot> randomRaw(std::mt19937& rng, int n)
{
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<ProfileKnot> raw;
  ProfileKnot k;
  k.depth = 5;
  for (int i = 0; i < n; ++i)
  {
    raw.push_back(k);
    const bool step = u(rng) < 0.05;
    if (!step)
      k.depth += float(0.01 + 0.2 * u(rng));
    k.tau = std::min(kMaxProfileTau, float(k.tau + (step ? 0.5 : 0.05) * u(rng)));
    const auto walk = [&](float c)
    { return float(std::clamp(c + 0.1 * (u(rng) - 0.5), 0.0, 1.0)); };
    k.r = walk(k.r);
    k.g = walk(k.g);
    k.b = walk(k.b);
  }
  return raw;
}

float over(float front, float frontAlpha, float back)
{
  return front + (1 - frontAlpha) * back;
}
} // namespace

TEST(DepthProfile, SimplifiedKnotsStayWithinTheirTolerance)
{
  std::mt19937 rng(7);
  std::size_t coarsened = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    const std::vector<ProfileKnot> raw = randomRaw(rng, 2 + trial % 120);
    std::vector<ProfileKnot> kept;
    const double tol =
      simplifyProfile(raw.data(), raw.size(), kProfileTolerance, kMaxProfileKnots, kept);
    ASSERT_GE(tol, kProfileTolerance);
    ASSERT_LE(kept.size(), kMaxProfileKnots);
    ASSERT_GE(kept.size(), 2u);
    EXPECT_EQ(kept.front().depth, raw.front().depth);
    EXPECT_EQ(kept.back().tau, raw.back().tau);
    coarsened += tol > kProfileTolerance;
    const DepthProfile p = onePixel(kept);
    for (std::size_t i = 0; i < raw.size(); ++i)
    {
      // At a step the far side is the value there.
      if (i + 1 < raw.size() && raw[i + 1].depth == raw[i].depth)
        continue;
      double tau, C[3];
      p.at(0, raw[i].depth, tau, C);
      const double alpha = -std::expm1(-double(raw[i].tau));
      ASSERT_NEAR(tau, raw[i].tau, tol + 1e-5) << "trial " << trial << " knot " << i;
      ASSERT_NEAR(C[0], alpha * raw[i].r, 2 * tol + 1e-5) << "trial " << trial << " knot " << i;
      ASSERT_NEAR(C[2], alpha * raw[i].b, 2 * tol + 1e-5) << "trial " << trial << " knot " << i;
    }
  }
  EXPECT_GT(coarsened, 0u) << "the random walks should need more than 16 knots sometimes";
}

TEST(DepthProfile, AHomogeneousRayNeedsTwoKnots)
{
  std::vector<ProfileKnot> raw;
  for (int i = 0; i < 100; ++i)
    raw.push_back({ float(1 + 0.1 * i), float(0.02 * i), 0.25f, 0.5f, 1.0f });
  std::vector<ProfileKnot> kept;
  EXPECT_EQ(simplifyProfile(raw.data(), raw.size(), kProfileTolerance, kMaxProfileKnots, kept),
    kProfileTolerance);
  EXPECT_EQ(kept.size(), 2u);
}

TEST(DepthProfile, SlabBetweenAnyTwoDepthsIsTheClosedForm)
{
  // The box [-0.5, 0.5]^3 seen along -z from z = 10 in parallel projection:
  // view depths 9.5 .. 10.5; opacity 0.6 per unit distance.
  const Grid g = slvtest::boxGrid({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 5);
  const TransferTable tf = slvtest::constantTable(0.6f, 0.2f, 0.5f, 0.9f);
  RenderSettings rs;
  rs.depthProfile = true;
  const Image im = slvtest::renderGrids({ &g }, slvtest::orthoCamera(), 16, 16, tf, rs);
  ASSERT_EQ(im.profile.offsets.size(), 16u * 16 + 1);
  const double sigma = -std::log(1 - 0.6);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(9, 11);
  for (int trial = 0; trial < 200; ++trial)
  {
    double a = u(rng), b = u(rng);
    if (a > b)
      std::swap(a, b);
    const std::size_t p = 8 * 16 + 8; // inside the square
    float rgba[4];
    im.profile.segment(p, a, b, rgba);
    const double L = std::max(0.0, std::min(b, 10.5) - std::max(a, 9.5));
    const double alpha = -std::expm1(-sigma * L);
    EXPECT_NEAR(rgba[3], alpha, 1e-5) << a << " .. " << b;
    EXPECT_NEAR(rgba[0], 0.2 * alpha, 1e-5);
    EXPECT_NEAR(rgba[2], 0.9 * alpha, 1e-5);
    // Outside the square: nothing.
    im.profile.segment(0, a, b, rgba);
    EXPECT_EQ(rgba[3], 0.0f);
  }
  EXPECT_EQ(im.profile.tolerance, kProfileTolerance);
}

TEST(DepthProfile, AgreesWithRenderingsEndedAtOpaqueDepths)
{
  // A linear medium in tetrahedra, perspective: the profile's volume in
  // front of depth z against the renderer's own ray ended at z, and the
  // whole profile against the image.
  const slvtest::LinearMedium m{ { -0.6, -0.6, -0.6 }, { 0.6, 0.6, 0.6 }, 0.5,
    { 0.3, -0.2, 0.35 } };
  const Grid g = slvtest::kuhnTets(m.lo, m.hi, 4, 0.03, 11, [&](const Vec3& p) { return m.s(p); });
  const TransferTable tf = slvtest::linearExtinction();
  Camera cam;
  cam.position = { 0.4, 0.3, 3.0 };
  cam.focalPoint = { 0, 0, 0 };
  cam.viewUp = { 0, 1, 0 };
  const int n = 24;
  RenderSettings rs;
  rs.threads = 2;
  const Image whole = slvtest::renderGrids({ &g }, cam, n, n, tf, rs);
  rs.depthProfile = true;
  const Image im = slvtest::renderGrids({ &g }, cam, n, n, tf, rs);
  rs.threads = 1;
  const Image one = slvtest::renderGrids({ &g }, cam, n, n, tf, rs);
  ASSERT_EQ(one.profile.knots.size(), im.profile.knots.size()) << "any number of threads";
  EXPECT_TRUE(one.profile.offsets == im.profile.offsets);
  EXPECT_EQ(slvtest::maxAbsDiff(whole, im), 0.0) << "the image itself is unchanged";
  ASSERT_GT(im.profile.knots.size(), 0u);
  const double inf = std::numeric_limits<double>::infinity();
  double worst = 0;
  for (double z : { 2.3, 2.7, 2.95, 3.2, 3.6 })
  {
    std::vector<double> depth(std::size_t(n) * n, z);
    RenderSettings ended;
    const Image cut = slvtest::renderGrids({ &g }, cam, n, n, tf, ended, nullptr, depth.data());
    for (std::size_t p = 0; p < std::size_t(n) * n; ++p)
    {
      float rgba[4];
      im.profile.segment(p, -inf, z, rgba);
      for (int c = 0; c < 4; ++c)
        worst = std::max(worst, double(std::abs(rgba[c] - cut.rgba[4 * p + c])));
    }
  }
  // Between knots (a cell's faces) tau is linear, where in this medium it
  // is quadratic: a cut inside a cell is off by up to h^2 sigma' / 8 in tau
  // (h = 0.3, sigma' = 0.6 per unit here, so 7e-3 in tau; 4.4e-3 measured).
  EXPECT_LT(worst, 6e-3);
  // Front over back is the whole, for any split.
  for (std::size_t p = 0; p < std::size_t(n) * n; ++p)
  {
    float f[4], b[4], all[4];
    im.profile.segment(p, -inf, 2.9, f);
    im.profile.segment(p, 2.9, inf, b);
    im.profile.segment(p, -inf, inf, all);
    for (int c = 0; c < 4; ++c)
    {
      ASSERT_NEAR(over(f[c], f[3], b[c]), all[c], 2e-6);
      ASSERT_NEAR(all[c], im.rgba[4 * p + c], 3 * kProfileTolerance);
    }
  }
}

TEST(DepthProfile, OtherBlendModesAreOneStepWhereTheRayMeetsTheVolume)
{
  const Grid g = slvtest::boxGrid(
    { -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 4, [](const Vec3& p) { return 0.5 + 0.5 * p.x; });
  const TransferTable tf = slvtest::constantTable(0.6f);
  RenderSettings rs;
  rs.depthProfile = true;
  rs.blend = BlendMode::MaximumIntensity;
  const Image im = slvtest::renderGrids({ &g }, slvtest::orthoCamera(), 16, 16, tf, rs);
  const std::size_t p = 8 * 16 + 8;
  float rgba[4];
  im.profile.segment(p, 0, 9.49, rgba);
  EXPECT_EQ(rgba[3], 0.0f);
  im.profile.segment(p, 9.51, 20, rgba);
  EXPECT_EQ(rgba[3], 0.0f);
  im.profile.segment(p, 9.49, 9.51, rgba);
  EXPECT_NEAR(rgba[3], im.rgba[4 * p + 3], 1e-4);
  EXPECT_GT(rgba[3], 0.1f);
}
