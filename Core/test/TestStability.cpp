// Hard cases stay numerically stable. Each test pushes one danger the thesis
// names to its limit and asserts a quantitative bound against an analytic
// answer; where a naive formula exists, the same bound is shown to fail with
// it (the naive variants live here, not in the product). The bounds and the
// naive failures measured are listed in Testing/Stability.md.
#include "CoreTestUtil.h"
#include "YBuckets.h"
#include "slv/PreIntegration.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

using namespace slv;
using slvtest::alphaAt;
using slvtest::boxGrid;
using slvtest::chordDepth;
using slvtest::kuhnTets;
using slvtest::linearExtinction;
using slvtest::LinearMedium;

namespace
{
/// A transfer table of constant colour and opacity `alpha` per
/// `unitDistance` (VTK's scalar opacity unit distance).
TransferTable constantPer(double unitDistance, float alpha)
{
  const float rgb[6] = { 1, 1, 1, 1, 1, 1 };
  const float a[2] = { alpha, alpha };
  return TransferTable::fromSamples(0.0, 1.0, rgb, a, 2, unitDistance);
}

/// Direction (not normalised, z component -1 in view space) of the ray
/// through pixel point (px, py) of an n x n image, for a camera looking down
/// -z with vertical view angle `angle` degrees: x_e / z_e and y_e / z_e.
void pixelSlope(double px, double py, int n, double angle, double& sx, double& sy)
{
  const double f = 0.5 * n / std::tan(0.5 * angle * M_PI / 180);
  sx = (px - 0.5 * n) / f;
  sy = (py - 0.5 * n) / f;
}

/// The standard OpenGL projection-matrix depth, in float as a depth buffer
/// or a float vertex attribute holds it: z_ndc = (f + n)/(f - n) - 2 f n /
/// ((f - n) z_e), and back.
float naiveNdc(double ze, double n, double f)
{
  return static_cast<float>((f + n) / (f - n) - 2 * f * n / ((f - n) * ze));
}
double naiveViewDepth(float ndc, double n, double f)
{
  return 2 * f * n / ((f + n) - double(ndc) * (f - n));
}
} // namespace

// Case 1. A slab 1e-4 thick, seen from 10 to 10,000 thicknesses away and far
// off-centre (rays up to 44 degrees off the axis). Its opacity is
// 1 - exp(-sigma L) with L the true path length t / cos(theta). The
// engine's depth (eq. 3.3 with the scene centre at depth 0, lengths from
// eqs. 3.4-3.5) keeps the relative error of L at rounding level: bound 1e-5
// relative on the optical depth. The projection-matrix depth with a usual
// near/far ratio (near = d/100, far = 100 d) in float loses L to the depth
// quantum (2e-6 in NDC against a slab 2e-6 deep at d = 1): it misses the
// same bound from 100 thicknesses on (measured: 2.6e-4 at d = 1e-2, 1.3e-2
// at d = 1; the engine 1.0e-7 at every distance, the float image's rounding).
TEST(Stability, PerspectiveDepthOfAThinSlabFarFromTheEye)
{
  const double t = 1e-4;
  const int n = 48;
  const double angle = 70; // wide: the image corners are 44 degrees off-axis
  TransferTable tf = constantPer(t, 0.5f);
  const double sigma = std::log(2.0) / t;
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  for (double d : { 1e-3, 1e-2, 1e-1, 1.0 })
    for (double offCentre : { 0.0, 0.6 })
    {
      // Slab z in [-t/2, t/2]; its centre offCentre * d to the side of the
      // axis, wide enough to cover the image; the eye d in front of it.
      const double half = 2.5 * d;
      const double cx = offCentre * d;
      Grid g = boxGrid({ cx - half, -half, -t / 2 }, { cx + half, half, t / 2 }, 2);
      Camera c;
      c.position = { 0, 0, d };
      c.focalPoint = { 0, 0, 0 };
      c.viewAngle = angle;
      RenderStats stats;
      Image im = slvtest::renderGrids({ &g }, c, n, n, tf, rs, &stats);
      double worst = 0, worstNaive = 0;
      const double nearP = d / 100, farP = 100 * d;
      for (int j = 0; j < n; j += 3)
        for (int i = 0; i < n; i += 3)
        {
          double sx, sy;
          pixelSlope(i + 0.5, j + 0.5, n, angle, sx, sy);
          const double xHit = d * sx; // where the ray meets z = 0
          if (std::abs(xHit - cx) > 0.9 * half || std::abs(d * sy) > 0.9 * half)
            continue;
          const double secant = std::sqrt(1 + sx * sx + sy * sy);
          const double tau = sigma * t * secant;
          const double a = alphaAt(im, i, j);
          const double tauEngine = -std::log1p(-a);
          worst = std::max(worst, std::abs(tauEngine - tau) / tau);
          // Naive: the two faces' view depths through a float NDC depth.
          const double z0 = naiveViewDepth(naiveNdc(d - t / 2, nearP, farP), nearP, farP);
          const double z1 = naiveViewDepth(naiveNdc(d + t / 2, nearP, farP), nearP, farP);
          const double tauNaive = sigma * (z1 - z0) * secant;
          worstNaive = std::max(worstNaive, std::abs(tauNaive - tau) / tau);
        }
      std::printf("d = %g (%g thicknesses), off-centre %g: relative error of the optical depth "
                  "%.2e (engine), %.2e (projection-matrix depth in float)\n",
        d, d / t, offCentre, worst, worstNaive);
      EXPECT_LT(worst, 1e-5) << "d = " << d;
      EXPECT_EQ(stats.stateErrors, 0u);
      if (d >= 0.01)
        EXPECT_GT(worstNaive, 1e-5) << "the naive depth should fail the bound at d = " << d;
    }
}

// Case 2. 1,000 to 10,000 overlapping grids whose parallel faces are 1e-6 of
// the volume's size apart. Grid k is the slab z in [k e, 0.5 + k e]. Under
// Average every depth interval is covered by some of them with one value, so
// a ray sees one medium over the union, of thickness 0.5 + (N - 1) e; under
// Sum the optical depths add: N * 0.5 * sigma. An oblique perspective camera
// makes every ray cross the layers at its own angle and place, so the path
// lengths are those thicknesses times |d| / |d_z| for its direction d, and
// the faces are 1e-6 / |cos| apart along it. A mis-sorted crossing or a
// negative length toggles a grid's inside state out of turn, which the
// engine counts (state errors must be 0), and each crossing must be counted
// once (fragments = 2 N per ray). The opacity bound, 1e-5, allows float
// accumulation over N segments (measured: 4e-9 at worst).
TEST(Stability, ThousandsOfNearlyCoincidentFacesOfOverlappingGrids)
{
  // The cost is per ray and grows as the square of the layer count: with
  // 10,000 layers a ray holds 20,000 crossings and its intervals are covered
  // by up to 10,000 grids each (Testing/Stability.md's performance note).
  // Measured here in the release build, 2 cores: about 0.4 s a ray under
  // Average, 1.6 s under Sum. So the 10,000-layer case renders 8 x 8 = 64
  // rays under Average, and 2 x 2 under Sum, its rays at four other angles;
  // 1,000 layers render 8 x 8 under both.
  Camera c;
  c.position = { 0.78, 0.39, 1.77 }; // 30 degrees off the slabs' normal
  c.focalPoint = { 0, 0, 0.25 };
  c.viewAngle = 12; // every ray stays inside the slabs' |x|, |y| < 0.5 (checked below)
  for (int count : { 1000, 10000 })
  {
    const double e = 1e-6;
    std::vector<Grid> grids;
    grids.reserve(count);
    for (int k = 0; k < count; ++k)
      grids.push_back(boxGrid({ -0.5, -0.5, k * e }, { 0.5, 0.5, 0.5 + k * e }, 2));
    std::vector<const Grid*> ptrs;
    for (const Grid& g : grids)
      ptrs.push_back(&g);
    const double top = 0.5 + (count - 1) * e;
    for (OverlapPolicy policy : { OverlapPolicy::Average, OverlapPolicy::Sum })
    {
      const int n = count > 1000 && policy == OverlapPolicy::Sum ? 2 : 8;
      const double perUnit = policy == OverlapPolicy::Sum ? 0.2 / count : 0.2;
      TransferTable tf = constantPer(1.0, static_cast<float>(perUnit));
      RenderSettings rs;
      rs.earlyTerminationOpacity = 1.0;
      rs.overlap = policy;
      // Sum integrates by subdivision; these media are constant, so one
      // step per interval is exact, and each step mixes every covering grid.
      rs.subdivisions = 1;
      RenderStats stats;
      Image im = slvtest::renderGrids(ptrs, c, n, n, tf, rs, &stats);
      ASSERT_EQ(im.width, n);
      ASSERT_EQ(im.height, n);
      const double sigma = -std::log1p(-perUnit);
      const double thickness = policy == OverlapPolicy::Sum ? count * 0.5 : top;
      double worst = 0, minSecant = 1e300, maxSecant = 0;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
          Vec3 o, d;
          slvtest::pixelRay(c, n, i, j, o, d);
          // The ray must leave through the top and bottom faces only.
          for (double z : { 0.0, top })
          {
            const double t = (z - o.z) / d.z;
            ASSERT_LT(std::abs(o.x + t * d.x), 0.45) << i << ", " << j;
            ASSERT_LT(std::abs(o.y + t * d.y), 0.45) << i << ", " << j;
          }
          const double secant = std::sqrt(dot(d, d)) / std::abs(d.z);
          minSecant = std::min(minSecant, secant);
          maxSecant = std::max(maxSecant, secant);
          const double expected = -std::expm1(-sigma * thickness * secant);
          const double a = alphaAt(im, i, j);
          ASSERT_TRUE(std::isfinite(a));
          worst = std::max(worst, std::abs(a - expected));
        }
      std::printf("%d grids, %s, %d rays (1/cos from %.6f to %.6f): worst error %.2e, state "
                  "errors %llu\n",
        count, policy == OverlapPolicy::Sum ? "Sum" : "Average", n * n, minSecant, maxSecant, worst,
        static_cast<unsigned long long>(stats.stateErrors));
      EXPECT_LT(worst, 1e-5);
      EXPECT_EQ(stats.stateErrors, 0u);
      EXPECT_EQ(stats.fragments, std::uint64_t(2) * count * n * n);
    }
  }
}

// Case 8. Extreme transfer functions. A scalar opacity unit distance of 1e-6
// (opacity saturates within the first micrometre: alpha = 1 to float), of
// 1e6 (alpha ~ 7e-7 per unit: computed as 1 - exp(-x) in float it would
// lose two of its digits, since 1 - expf(-x) has a float quantum of 6e-8
// (measured: 3e-3 relative); the engine's expm1 in double keeps it to 1e-5,
// measured 2e-9) and opacity exactly 1
// (clamped to 1 - 1e-7 so that sigma stays finite). Results stay in [0, 1],
// finite, and match 1 - exp(-sigma L).
TEST(Stability, ExtremeUnitDistancesAndOpacityOne)
{
  Grid g = boxGrid({ -0.5, -0.5, -0.3 }, { 0.5, 0.5, 0.3 }, 2); // L = 0.6
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  struct Case
  {
    double unit;
    float alpha;
    double relTol;
  };
  for (const Case& k :
    { Case{ 1e-6, 0.5f, 1e-6 }, Case{ 1e6, 0.5f, 1e-5 }, Case{ 1.0, 1.0f, 1e-6 } })
  {
    TransferTable tf = constantPer(k.unit, k.alpha);
    Image im = slvtest::renderGrids({ &g }, slvtest::orthoCamera(), 16, 16, tf, rs);
    const double sigma = -std::log1p(-std::min(double(k.alpha), 1 - 1e-7)) / k.unit;
    const double expected = -std::expm1(-sigma * 0.6);
    const double a = alphaAt(im, 8, 8);
    const float naive = 1.0f - std::exp(-static_cast<float>(sigma * 0.6));
    std::printf("unit distance %g, alpha %g: opacity %.9g, expected %.9g, naive float %.9g\n",
      k.unit, double(k.alpha), a, expected, double(naive));
    EXPECT_TRUE(a >= 0 && a <= 1);
    EXPECT_NEAR(a, expected, k.relTol * expected);
    if (k.unit == 1e6)
      EXPECT_GT(std::abs(naive - expected), k.relTol * expected)
        << "1 - exp(-x) in float should fail this bound";
    for (float v : im.rgba)
      ASSERT_TRUE(std::isfinite(v) && v >= 0 && v <= 1);
  }
}

// Case 8, continued. A step opacity function (0 below s = 0.7, 0.9 per unit
// above) across a field linear along the ray, s = z + 0.5 over z in [-0.5,
// 0.5]: only the 0.3 nearest the eye absorbs. Pre-integration integrates the
// sampled table's steep ramp exactly: bound 2 / (table samples) of the
// length. The homogeneous mean of the two end values (3.1.6) cannot see a
// step inside one cell: with one cell across the ray it is off by far more.
TEST(Stability, StepOpacityFunctionPreIntegrated)
{
  const int samples = 4096;
  std::vector<float> rgb(3 * samples, 1.0f), alpha(samples);
  for (int k = 0; k < samples; ++k)
    alpha[k] = (double(k) / (samples - 1) >= 0.7) ? 0.9f : 0.0f;
  TransferTable tf = TransferTable::fromSamples(0.0, 1.0, rgb.data(), alpha.data(), samples, 1.0);
  PreIntegrationTable pre(tf, 256);
  Grid g =
    boxGrid({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 2, [](const Vec3& p) { return p.z + 0.5; });
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  rs.integration = IntegrationMethod::PreIntegrated;
  rs.preIntegration = &pre;
  Camera c = slvtest::orthoCamera();
  c.parallelScale = 0.4;
  Image im = slvtest::renderGrids({ &g }, c, 8, 8, tf, rs);
  const double sigma = -std::log1p(-0.9);
  const double expected = -std::expm1(-sigma * 0.3);
  const double a = alphaAt(im, 4, 4);
  rs.integration = IntegrationMethod::Homogeneous;
  rs.preIntegration = nullptr;
  const double h = alphaAt(slvtest::renderGrids({ &g }, c, 8, 8, tf, rs), 4, 4);
  std::printf("step opacity: pre-integrated %.6f, homogeneous %.6f, exact %.6f\n", a, h, expected);
  EXPECT_NEAR(a, expected, sigma * 2.0 / samples);
  EXPECT_GT(std::abs(h - expected), 0.1);
}

namespace
{
/// A box of half-extents h about the origin, rotated by R (rows: the box's
/// axes in world coordinates), as an m x m x m-point structured grid with
/// constant scalar s.
struct OrientedBox
{
  Vec3 h;
  double R[3][3];
  float s;
  Grid grid(int m) const
  {
    StructuredInput in;
    in.dims = { m, m, m };
    for (int k = 0; k < m; ++k)
      for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i)
        {
          const double u[3] = { h.x * (2.0 * i / (m - 1) - 1), h.y * (2.0 * j / (m - 1) - 1),
            h.z * (2.0 * k / (m - 1) - 1) };
          Vec3 p{ 0, 0, 0 };
          p.x = R[0][0] * u[0] + R[1][0] * u[1] + R[2][0] * u[2];
          p.y = R[0][1] * u[0] + R[1][1] * u[1] + R[2][1] * u[2];
          p.z = R[0][2] * u[0] + R[1][2] * u[1] + R[2][2] * u[2];
          in.points.push_back(p);
          in.scalars.push_back(s);
        }
    BuildReport report;
    return buildStructuredGrid(std::move(in), report);
  }
  /// Parameters t of the ray o + t d inside the box (slab method in the
  /// box's frame); false when it misses.
  bool clip(const double o[3], const double d[3], double& t0, double& t1) const
  {
    t0 = -1e300;
    t1 = 1e300;
    const double hh[3] = { h.x, h.y, h.z };
    for (int a = 0; a < 3; ++a)
    {
      const double oo = R[a][0] * o[0] + R[a][1] * o[1] + R[a][2] * o[2];
      const double dd = R[a][0] * d[0] + R[a][1] * d[1] + R[a][2] * d[2];
      if (std::abs(dd) < 1e-300)
      {
        if (std::abs(oo) > hh[a])
          return false;
        continue;
      }
      double ta = (-hh[a] - oo) / dd, tb = (hh[a] - oo) / dd;
      if (ta > tb)
        std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    return t1 > t0;
  }
};

OrientedBox rotatedBox(Vec3 h, double yaw, double pitch, float s)
{
  // R = Rx(pitch) * Ry(yaw); rows are the box axes.
  const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  OrientedBox b{ h, { { cy, 0, -sy }, { sy * sp, cp, cy * sp }, { sy * cp, -sp, cy * cp } }, s };
  return b;
}
} // namespace

// Case 5. Two thin boxes that cross each other like an X in depth, so that
// along each scan-line their faces swap depth order between adjacent pixels
// (many times: each box is a 4 x 4 x 4-point grid). Under Sum each keeps its
// own colour (red at s = 0, blue at s = 1), so any mis-ordered pair of
// crossings changes the colour. The reference sorts, per pixel and by brute
// force in double, the exact ray-box intervals and composites the pieces
// (extinctions add, colour extinction-weighted). Bound 2e-6: the engine's
// float depths and colours.
TEST(Stability, DepthOrderSwapsInsideAScanLineMatchBruteForceSorting)
{
  const OrientedBox boxes[2] = { rotatedBox({ 0.7, 0.6, 0.05 }, 0.7, 0.15, 0.0f),
    rotatedBox({ 0.7, 0.6, 0.05 }, -0.7, -0.1, 1.0f) };
  Grid a = boxes[0].grid(4), b = boxes[1].grid(4);
  const float rgb[6] = { 1, 0, 0, 0, 0, 1 };
  const float alpha[2] = { 0.6f, 0.6f };
  TransferTable tf = TransferTable::fromSamples(0.0, 1.0, rgb, alpha, 2, 0.1);
  const double sigma = -std::log1p(-0.6) / 0.1;
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  rs.overlap = OverlapPolicy::Sum;
  const int n = 64;
  RenderStats stats;
  Image im = slvtest::renderGrids({ &a, &b }, slvtest::orthoCamera(), n, n, tf, rs, &stats);
  double worst = 0;
  int both = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const double o[3] = { -1 + (i + 0.5) * 2.0 / n, -1 + (j + 0.5) * 2.0 / n, 10 };
      const double d[3] = { 0, 0, -1 };
      std::vector<double> cuts;
      double in[2][2];
      bool hit[2];
      for (int k = 0; k < 2; ++k)
      {
        hit[k] = boxes[k].clip(o, d, in[k][0], in[k][1]);
        if (hit[k])
          cuts.insert(cuts.end(), { in[k][0], in[k][1] });
      }
      both += hit[0] && hit[1];
      std::sort(cuts.begin(), cuts.end());
      double C[3] = { 0, 0, 0 }, A = 0;
      for (std::size_t c = 0; c + 1 < cuts.size(); ++c)
      {
        const double mid = 0.5 * (cuts[c] + cuts[c + 1]), len = cuts[c + 1] - cuts[c];
        double s = 0, col[3] = { 0, 0, 0 };
        for (int k = 0; k < 2; ++k)
          if (hit[k] && mid > in[k][0] && mid < in[k][1])
          {
            s += sigma;
            for (int ch = 0; ch < 3; ++ch)
              col[ch] += sigma * rgb[3 * k + ch];
          }
        if (s == 0)
          continue;
        const double al = -std::expm1(-s * len);
        for (int ch = 0; ch < 3; ++ch)
          C[ch] += (1 - A) * al * col[ch] / s;
        A += (1 - A) * al;
      }
      const float* px = &im.rgba[4 * (static_cast<std::size_t>(j) * n + i)];
      for (int ch = 0; ch < 3; ++ch)
        worst = std::max(worst, std::abs(px[ch] - C[ch]));
      worst = std::max(worst, std::abs(px[3] - A));
    }
  std::printf(
    "%d pixels see both boxes; worst difference from brute-force sorting %.2e\n", both, worst);
  EXPECT_GT(both, n * n / 4);
  EXPECT_LT(worst, 2e-6);
  EXPECT_EQ(stats.stateErrors, 0u);
}

namespace
{
/// The box [-0.5, 0.5]^2 x [-0.3, 0.3] as a lattice of 3 x 3 x 3 hexahedra
/// (z levels as given), each cell's 8 IDs in VTK order, scalar 0.5.
struct Lattice
{
  UnstructuredInput in;
  std::vector<std::array<std::int64_t, 8>> hexes;
  explicit Lattice(const double zl[4] = nullptr)
  {
    static const double zDefault[4] = { -0.3, -0.1, 0.1, 0.3 };
    const double* z = zl ? zl : zDefault;
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
        {
          in.points.push_back({ -0.5 + i / 3.0, -0.5 + j / 3.0, z[k] });
          in.scalars.push_back(0.5f);
        }
    auto id = [](int i, int j, int k) { return std::int64_t((k * 4 + j) * 4 + i); };
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
          hexes.push_back({ id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
            id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1) });
  }
  void add(const std::array<std::int64_t, 8>& h)
  {
    if (in.offsets.empty())
      in.offsets.push_back(0);
    in.shapes.push_back(CellShape::Hexahedron);
    in.connectivity.insert(in.connectivity.end(), h.begin(), h.end());
    in.offsets.push_back(static_cast<std::int64_t>(in.connectivity.size()));
  }
  std::int64_t addPoint(const Vec3& p)
  {
    in.points.push_back(p);
    in.scalars.push_back(0.5f);
    return static_cast<std::int64_t>(in.points.size() - 1);
  }
  Grid build(BuildReport& report)
  {
    in.offsets.insert(in.offsets.begin(), 0);
    in.offsets.erase(in.offsets.begin() + 1, in.offsets.end());
    in.shapes.clear();
    in.connectivity.clear();
    for (const auto& h : hexes)
      add(h);
    return buildUnstructuredGrid(in, report);
  }
};

/// Worst difference from 1 - exp(-sigma 0.6) inside the box's silhouette and
/// from 0 outside, in an n x n orthographic view down z of [-1, 1]^2
/// (scaled by `scale` about `centre`).
double slabError(const Grid& g, const TransferTable& tf, double sigma, RenderStats& stats,
  double scale = 1, Vec3 centre = { 0, 0, 0 })
{
  const int n = 40;
  Camera c = slvtest::orthoCamera();
  c.position = { centre.x, centre.y, centre.z + 10 * scale };
  c.focalPoint = centre;
  c.parallelScale = scale;
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  slv::ScreenTransform xf(c, n, n, n, n, centre);
  Image im;
  Renderer().render({ &g }, xf, tf, rs, nullptr, im, stats);
  const double expected = -std::expm1(-sigma * 0.6);
  double worst = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const double x = -1 + (i + 0.5) / 20, y = -1 + (j + 0.5) / 20;
      const bool in = std::abs(x) < 0.5 && std::abs(y) < 0.5;
      for (int ch = 0; ch < 4; ++ch)
      {
        const float v = im.rgba[4 * (static_cast<std::size_t>(j) * n + i) + ch];
        if (!std::isfinite(v))
          return 1e30;
        worst = std::max(worst, std::abs(v - (in ? expected : 0.0)));
      }
    }
  return worst;
}
} // namespace

// Case 6. Degenerate geometry inside an otherwise clean box of 27 hexahedra
// of one constant value, viewed straight down: whatever the cells, the box
// is one medium 0.6 deep, so every image must be 1 - exp(-sigma 0.6) inside
// the silhouette and 0 outside (bound 1e-5: float compositing over up to
// four cells) with no inside/outside contradiction.
TEST(Stability, DegenerateCellsKeepTheSlabExact)
{
  const float white[6] = { 1, 1, 1, 1, 1, 1 }, a[2] = { 0.5f, 0.5f };
  TransferTable tf = TransferTable::fromSamples(0.0, 1.0, white, a, 2, 1.0);
  const double sigma = std::log(2.0);
  struct Variant
  {
    const char* name;
    std::function<void(Lattice&)> edit;
  };
  const std::vector<Variant> variants = {
    { "clean", [](Lattice&) {} },
    { "wedge-like collapsed hexahedra (a hex split into two, each with a repeated edge)",
      [](Lattice& L)
      {
        const auto h = L.hexes[13]; // the centre cell
        L.hexes[13] = { h[0], h[1], h[2], h[2], h[4], h[5], h[6], h[6] };
        L.hexes.push_back({ h[0], h[2], h[3], h[3], h[4], h[6], h[7], h[7] });
      } },
    { "pyramid-like collapsed hexahedra (a hex as six pyramids on its centre)",
      [](Lattice& L)
      {
        const auto h = L.hexes[13];
        Vec3 m{ 0, 0, 0 };
        for (auto id : h)
          m = m + (1.0 / 8) * L.in.points[id];
        const std::int64_t c = L.addPoint(m);
        // Each face (outward-ordered as VTK's hexahedron faces), apex c.
        const int faces[6][4] = { { 0, 4, 7, 3 }, { 1, 2, 6, 5 }, { 0, 1, 5, 4 }, { 3, 7, 6, 2 },
          { 0, 3, 2, 1 }, { 4, 5, 6, 7 } };
        L.hexes.erase(L.hexes.begin() + 13);
        for (const auto& f : faces)
          L.hexes.push_back({ h[f[0]], h[f[1]], h[f[2]], h[f[3]], c, c, c, c });
      } },
    { "inverted hexahedra (negative Jacobian: top and bottom swapped)",
      [](Lattice& L)
      {
        for (std::size_t k = 0; k < L.hexes.size(); k += 2)
        {
          const auto h = L.hexes[k];
          L.hexes[k] = { h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3] };
        }
      } },
    { "duplicate points (the centre cell on its own copies of its corners)",
      [](Lattice& L)
      {
        auto& h = L.hexes[13];
        for (auto& id : h)
          id = L.addPoint(L.in.points[id]);
      } },
    { "zero-volume cells (a hex with all corners on one face) and zero-area faces",
      [](Lattice& L)
      {
        const auto h = L.hexes[13];
        L.hexes.push_back({ h[0], h[1], h[2], h[3], h[0], h[1], h[2], h[3] });
        L.hexes.push_back({ h[0], h[0], h[0], h[0], h[1], h[1], h[1], h[1] });
      } },
  };
  for (const Variant& v : variants)
  {
    Lattice L;
    v.edit(L);
    BuildReport report;
    Grid g = L.build(report);
    RenderStats stats;
    const double err = slabError(g, tf, sigma, stats);
    std::printf("%s: worst error %.2e, state errors %llu, degenerate cells skipped %zu\n", v.name,
      err, static_cast<unsigned long long>(stats.stateErrors), report.degenerateCells);
    EXPECT_LT(err, 1e-5) << v.name;
    EXPECT_EQ(stats.stateErrors, 0u) << v.name;
  }

  // Cells 1e-9 of the box thick: a layer between z = -0.1 and -0.1 + 6e-10.
  {
    const double zl[4] = { -0.3, -0.1, -0.1 + 6e-10, 0.3 };
    Lattice L(zl);
    BuildReport report;
    Grid g = L.build(report);
    RenderStats stats;
    const double err = slabError(g, tf, sigma, stats);
    std::printf("a layer 6e-10 thick: worst error %.2e, state errors %llu\n", err,
      static_cast<unsigned long long>(stats.stateErrors));
    EXPECT_LT(err, 1e-5);
    EXPECT_EQ(stats.stateErrors, 0u);
  }
  // Coordinates around 1e6 with an extent of 1e-2: the same box scaled by
  // 0.01 and moved to (1e6, 1e6, 1e6), opacity per 0.01 (float coordinates
  // could not hold it: their quantum at 1e6 is 0.0625). The engine works
  // relative to the volume's centre; the unstructured builder's face
  // orientation once took cross products of absolute coordinates, which
  // cancel here (measured before the fix: error 0.098, 399 state errors).
  {
    Lattice L;
    const Vec3 o{ 1e6, 1e6, 1e6 };
    for (Vec3& p : L.in.points)
      p = o + 0.01 * p;
    BuildReport report;
    Grid g = L.build(report);
    TransferTable small = TransferTable::fromSamples(0.0, 1.0, white, a, 2, 0.01);
    RenderStats stats;
    const double err = slabError(g, small, sigma, stats, 0.01, o);
    std::printf("at 1e6 with extent 1e-2: worst error %.2e, state errors %llu\n", err,
      static_cast<unsigned long long>(stats.stateErrors));
    EXPECT_LT(err, 1e-5);
    EXPECT_EQ(stats.stateErrors, 0u);
  }
  // Values far outside the transfer function's range clamp to its ends.
  for (float value : { -1e30f, 5.0f, 1e30f })
  {
    Lattice L;
    std::fill(L.in.scalars.begin(), L.in.scalars.end(), value);
    BuildReport report;
    Grid g = L.build(report);
    const float rgb[6] = { 1, 1, 1, 1, 1, 1 }, ramp[2] = { 0.2f, 0.5f };
    TransferTable t = TransferTable::fromSamples(0.0, 1.0, rgb, ramp, 2, 1.0);
    RenderStats stats;
    const double s = -std::log1p(-(value < 0 ? 0.2 : 0.5));
    const double err = slabError(g, t, s, stats);
    std::printf("scalar %g outside [0, 1]: worst error %.2e\n", double(value), err);
    EXPECT_LT(err, 1e-5) << value;
  }
}

namespace
{
/// Renders g (a box [lo, hi] of one medium, sigma per unit) orthographically
/// from `position` towards the box centre, 40 x 40 pixels over [-1, 1]^2,
/// and compares every pixel with 1 - exp(-sigma L), L the exact chord of the
/// pixel's ray through the box. A ray within 1e-9 of the box's silhouette
/// may be counted in or out (the fill rule decides) but must be one or the
/// other. Returns the worst error; counts state errors into `stateErrors`.
double boxChordError(const Grid& g, Vec3 lo, Vec3 hi, Vec3 position, double sigma,
  std::uint64_t& stateErrors, int& silhouettePixels)
{
  const int n = 40;
  Camera c = slvtest::orthoCamera();
  c.position = position;
  c.focalPoint = { 0, 0, 0 };
  const float white[6] = { 1, 1, 1, 1, 1, 1 };
  const float a = static_cast<float>(-std::expm1(-sigma));
  const float al[2] = { a, a };
  TransferTable tf = TransferTable::fromSamples(0.0, 1.0, white, al, 2, 1.0);
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  RenderStats stats;
  Image im = slvtest::renderGrids({ &g }, c, n, n, tf, rs, &stats);
  stateErrors = stats.stateErrors;
  // The camera frame, as ScreenTransform builds it.
  const Vec3 dir = (1.0 / std::sqrt(dot(position, position))) * (-1.0 * position);
  Vec3 right = cross(dir, c.viewUp);
  right = (1.0 / std::sqrt(dot(right, right))) * right;
  const Vec3 up = cross(right, dir);
  double worst = 0;
  silhouettePixels = 0;
  const double l3[3] = { lo.x, lo.y, lo.z }, h3[3] = { hi.x, hi.y, hi.z };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const double x = -1 + (i + 0.5) / 20, y = -1 + (j + 0.5) / 20;
      const Vec3 o = position + x * right + y * up;
      const double o3[3] = { o.x, o.y, o.z }, d3[3] = { dir.x, dir.y, dir.z };
      double t0 = -1e300, t1 = 1e300, margin = 1e300;
      for (int k = 0; k < 3; ++k)
      {
        if (std::abs(d3[k]) < 1e-15)
        {
          margin = std::min(margin, std::min(o3[k] - l3[k], h3[k] - o3[k]));
          if (o3[k] < l3[k] || o3[k] > h3[k])
            t1 = -1e300;
          continue;
        }
        double ta = (l3[k] - o3[k]) / d3[k], tb = (h3[k] - o3[k]) / d3[k];
        if (ta > tb)
          std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
      const double L = std::max(0.0, t1 - t0);
      // Distance of the ray from the silhouette: where the chord's ends meet.
      const bool onSilhouette =
        std::abs(margin) < 1e-9 || (L > 0 && L < 1e-9) || (std::abs(t1 - t0) < 1e-9);
      const double expected = -std::expm1(-sigma * L);
      const double got = alphaAt(im, i, j);
      if (onSilhouette)
      {
        ++silhouettePixels;
        worst = std::max(worst, std::min(std::abs(got), std::abs(got - expected)));
      }
      else
        worst = std::max(worst, std::abs(got - expected));
    }
  return worst;
}
} // namespace

// Case 3. Watertightness. Structured grids and Kuhn tetrahedra of a box of
// one medium, with their vertices exactly on pixel centres, exactly on
// scan-lines only, and (tetrahedra) with interior vertices at random
// sub-pixel positions (fixed seeds), seen straight on (rays through
// vertices shared by up to 14 faces and along silhouette edges) and
// obliquely. A crack or a doubled crossing of the boundary changes a pixel
// by the whole opacity and toggles the grid's inside state out of turn: the
// image must match the exact chord (bound 1e-5, float compositing) and the
// state-error count must be 0.
TEST(Stability, WatertightStructuredAndTetrahedralGrids)
{
  const double sigma = 1.2;
  // Pixel centres are at -1 + (i + 0.5) / 20: -0.975 ... 0.975 in steps of 0.05.
  struct Layout
  {
    const char* name;
    Vec3 lo, hi;
  };
  const Layout layouts[] = {
    { "vertices on pixel centres", { -0.775, -0.775, -0.4 }, { 0.775, 0.775, 0.4 } },
    { "vertices on scan-lines, between pixel centres in x", { -0.76, -0.775, -0.4 },
      { 0.74, 0.775, 0.4 } },
  };
  const Vec3 views[] = { { 0, 0, 10 }, { 3, 2, 10 } };
  for (const Layout& L : layouts)
    for (const Vec3& view : views)
    {
      // 32 points (31 cells) per edge: vertex spacing 0.05, one pixel.
      Grid s = boxGrid(L.lo, L.hi, 32);
      std::uint64_t errors = 0;
      int sil = 0;
      const double es = boxChordError(s, L.lo, L.hi, view, sigma, errors, sil);
      std::printf("structured, %s, view (%g, %g, %g): worst %.2e, state errors %llu, %d "
                  "silhouette rays\n",
        L.name, view.x, view.y, view.z, es, static_cast<unsigned long long>(errors), sil);
      EXPECT_LT(es, 1e-5) << L.name;
      EXPECT_EQ(errors, 0u) << L.name;
      for (double jitter : { 0.0, 0.0123 })
      {
        Grid t = kuhnTets(L.lo, L.hi, 31, jitter, 5);
        const double et = boxChordError(t, L.lo, L.hi, view, sigma, errors, sil);
        std::printf("tetrahedra, %s, jitter %g, view (%g, %g, %g): worst %.2e, state errors "
                    "%llu\n",
          L.name, jitter, view.x, view.y, view.z, et, static_cast<unsigned long long>(errors));
        EXPECT_LT(et, 1e-5) << L.name << " jitter " << jitter;
        EXPECT_EQ(errors, 0u) << L.name << " jitter " << jitter;
      }
    }
}

// Case 3, the fill rule itself, in the engine. Under the naive inclusive
// rule (a centre on an edge belongs to every triangle touching it, behind
// slv::testing::inclusiveFillRule) the structured box with its vertices on
// pixel centres, seen straight on, has rays through vertices and edges that
// two or more faces share: they cross the boundary twice where they cross it
// once, and the image and the inside/outside state both show it. The
// engine's top-left rule (half-open ranges) gives each centre to one face.
TEST(Stability, InclusiveFillRuleDoubleCountsSharedEdges)
{
  const double sigma = 1.2;
  const Vec3 lo{ -0.775, -0.775, -0.4 }, hi{ 0.775, 0.775, 0.4 };
  Grid s = boxGrid(lo, hi, 32);
  std::uint64_t errors = 0, naiveErrors = 0;
  int sil = 0;
  const double exact = boxChordError(s, lo, hi, { 0, 0, 10 }, sigma, errors, sil);
  slv::testing::inclusiveFillRule = true;
  const double naive = boxChordError(s, lo, hi, { 0, 0, 10 }, sigma, naiveErrors, sil);
  slv::testing::inclusiveFillRule = false;
  std::printf("top-left rule: worst %.2e, %llu state errors; inclusive rule: worst %.2e, %llu "
              "state errors\n",
    exact, static_cast<unsigned long long>(errors), naive,
    static_cast<unsigned long long>(naiveErrors));
  EXPECT_LT(exact, 1e-5);
  EXPECT_EQ(errors, 0u);
  EXPECT_GT(naive, 1e-2) << "the naive rule must fail the exact-chord check";
  EXPECT_GT(naiveErrors, 0u) << "and contradict the inside/outside state";
}

// Case 4. Coincident boundary faces. (a) Two grids that abut on the plane
// x = 0 (each face of one lies exactly on a face of the other) are one
// medium: the image equals that of the single grid over both, with no seam
// (bound 1e-5, float; measured: bitwise equal), under every overlap policy. (b) Two overlapping
// grids that share a boundary surface exactly (an overset body surface at z = -0.3): views a hair
// apart (1e-9 radians) give the same image (no flicker: bound 1e-5), and the image is the exact
// chord through the union. (c) Ties break deterministically: the same frame twice, and with 1 and 3
// threads, is bitwise identical.
TEST(Stability, CoincidentBoundaryFacesShowNoSeamAndNoFlicker)
{
  auto field = [](const Vec3& p) { return 0.5 + 0.3 * p.x * p.y + 0.2 * p.z; };
  const float rgb[6] = { 0.2f, 0.4f, 1.0f, 1.0f, 0.6f, 0.1f };
  const float al[2] = { 0.2f, 0.7f };
  TransferTable tf = TransferTable::fromSamples(0.0, 1.0, rgb, al, 2, 1.0);
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  // (a) Abutting halves against the whole, on one lattice (spacing 0.125 in
  // x, 0.25 in y, 0.2 in z).
  auto lattice = [&](double x0, double x1, int nx)
  {
    StructuredInput in;
    in.dims = { nx, 5, 4 };
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 5; ++j)
        for (int i = 0; i < nx; ++i)
        {
          const Vec3 p{ x0 + (x1 - x0) * i / (nx - 1), -0.5 + 0.25 * j, -0.3 + 0.2 * k };
          in.points.push_back(p);
          in.scalars.push_back(static_cast<float>(field(p)));
        }
    BuildReport report;
    return buildStructuredGrid(std::move(in), report);
  };
  Grid whole = lattice(-0.75, 0.75, 13);
  Grid left = lattice(-0.75, 0.0, 7);
  Grid right = lattice(0.0, 0.75, 7);
  for (const Vec3& view : { Vec3{ 0, 0, 10 }, Vec3{ 4, 1, 10 }, Vec3{ 10, 0.5, 0.2 } })
  {
    Camera c = slvtest::orthoCamera();
    c.position = view;
    Image one = slvtest::renderGrids({ &whole }, c, 48, 48, tf, rs);
    for (OverlapPolicy policy :
      { OverlapPolicy::Average, OverlapPolicy::Priority, OverlapPolicy::Sum })
    {
      RenderSettings r2 = rs;
      r2.overlap = policy;
      RenderStats stats;
      Image two = slvtest::renderGrids({ &left, &right }, c, 48, 48, tf, r2, &stats);
      const double d = slvtest::maxAbsDiff(one, two);
      std::printf("abutting halves, view (%g, %g, %g), policy %d: max difference from the whole "
                  "%.2e\n",
        view.x, view.y, view.z, int(policy), d);
      EXPECT_LT(d, 1e-5);
      EXPECT_EQ(stats.stateErrors, 0u);
    }
  }
  // (b) An outer grid and a finer inner grid sharing the surface z = -0.3.
  Grid outer = boxGrid({ -0.8, -0.8, -0.3 }, { 0.8, 0.8, 0.3 }, 5);
  Grid inner = boxGrid({ -0.4, -0.4, -0.3 }, { 0.4, 0.4, 0.6 }, 9);
  const float white[6] = { 1, 1, 1, 1, 1, 1 }, half[2] = { 0.5f, 0.5f };
  TransferTable constant = TransferTable::fromSamples(0.0, 1.0, white, half, 2, 1.0);
  const double sigma = std::log(2.0);
  for (double tilt : { 0.0, 0.3 })
  {
    std::vector<Image> frames;
    for (double hair : { 0.0, 1e-9, -1e-9 })
    {
      Camera c = slvtest::orthoCamera();
      const double a = tilt + hair;
      c.position = { 0, 10 * std::sin(a), 10 * std::cos(a) };
      RenderStats stats;
      frames.push_back(slvtest::renderGrids({ &outer, &inner }, c, 40, 40, constant, rs, &stats));
      EXPECT_EQ(stats.stateErrors, 0u);
      if (tilt == 0)
      {
        // Straight down: the union is 0.6 deep over the outer box, 0.9 over the inner.
        for (int j = 0; j < 40; ++j)
          for (int i = 0; i < 40; ++i)
          {
            const double x = -1 + (i + 0.5) / 20, y = -1 + (j + 0.5) / 20;
            const double L = (std::abs(x) < 0.4 && std::abs(y) < 0.4)   ? 0.9
                             : (std::abs(x) < 0.8 && std::abs(y) < 0.8) ? 0.6
                                                                        : 0.0;
            ASSERT_NEAR(alphaAt(frames.back(), i, j), -std::expm1(-sigma * L), 1e-5)
              << i << "," << j;
          }
      }
    }
    const double flicker = std::max(
      slvtest::maxAbsDiff(frames[0], frames[1]), slvtest::maxAbsDiff(frames[0], frames[2]));
    std::printf("shared body surface, tilt %g: largest change between views 1e-9 apart %.2e\n",
      tilt, flicker);
    EXPECT_LT(flicker, 1e-5);
  }
  // (c) Determinism of the ties.
  Camera c = slvtest::orthoCamera();
  Image a = slvtest::renderGrids({ &outer, &inner }, c, 40, 40, constant, rs);
  Image b = slvtest::renderGrids({ &outer, &inner }, c, 40, 40, constant, rs);
  RenderSettings r1 = rs, r3 = rs;
  r1.threads = 1;
  r3.threads = 3;
  Image t1 = slvtest::renderGrids({ &outer, &inner }, c, 40, 40, constant, r1);
  Image t3 = slvtest::renderGrids({ &outer, &inner }, c, 40, 40, constant, r3);
  EXPECT_EQ(a.rgba, b.rgba);
  EXPECT_EQ(t1.rgba, t3.rgba);
  EXPECT_EQ(a.rgba, t1.rgba);
}

// Case 7, in part: the camera extremely far away. A perspective camera 1e3
// to 1e9 box sizes away with a view angle that keeps the box filling the
// image sees nearly parallel rays: every covered pixel is 1 - exp(-sigma L)
// with L the exact chord (secant of the ray's angle, within 1e-14 of 1).
// Depth z_s = K (z_e - z_c) / z_e keeps the box's depth range resolved at
// any distance because z_e - z_c is computed as (p - centre) . dir (3.3);
// bound 1e-5 (float compositing). The eye inside or the near plane cutting
// a grid is not handled yet (Testing/Stability.md).
TEST(Stability, CameraExtremelyFarAway)
{
  Grid g = boxGrid({ -0.5, -0.5, -0.3 }, { 0.5, 0.5, 0.3 }, 3);
  const float white[6] = { 1, 1, 1, 1, 1, 1 }, half[2] = { 0.5f, 0.5f };
  TransferTable tf = TransferTable::fromSamples(0.0, 1.0, white, half, 2, 1.0);
  const double sigma = std::log(2.0);
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  for (double D : { 1e3, 1e6, 1e9 })
  {
    Camera c;
    c.position = { 0, 0, D };
    c.viewAngle = 2 * std::atan(1.0 / D) * 180 / M_PI; // [-1, 1] at the box
    RenderStats stats;
    Image im = slvtest::renderGrids({ &g }, c, 40, 40, tf, rs, &stats);
    const double worst = slvtest::squareAlphaError(im, -std::expm1(-sigma * 0.6));
    std::printf("camera %g away: worst error %.2e, state errors %llu\n", D, worst,
      static_cast<unsigned long long>(stats.stateErrors));
    EXPECT_LT(worst, 1e-5) << D;
    EXPECT_EQ(stats.stateErrors, 0u);
  }
}

namespace
{
using ClipResult = slvtest::ChordComparison;

/// Renders `grids` (the media of `media`, one per grid) under Sum from
/// camera c and compares every pixel with the closed form.
ClipResult compareWithChords(const std::vector<const Grid*>& grids,
  const std::vector<LinearMedium>& media, const Camera& c, int threads = 0)
{
  RenderSettings rs;
  rs.threads = threads;
  return slvtest::compareWithChords(grids, media, c, rs);
}

const LinearMedium kCube{ { -1, -1, -1 }, { 1, 1, 1 }, 0.5, { 0.2, 0.15, -0.1 } };
const LinearMedium kShifted{ { -0.8, -0.9, -0.7 }, { 1.2, 0.9, 1.1 }, 0.45, { -0.1, 0.2, 0.15 } };

Grid hexesOf(const LinearMedium& m, int n)
{
  return boxGrid(m.lo, m.hi, n, [&](const Vec3& p) { return m.s(p); });
}
Grid tetsOf(const LinearMedium& m, int cubes)
{
  return kuhnTets(m.lo, m.hi, cubes, 0.0, 1, [&](const Vec3& p) { return m.s(p); });
}
} // namespace

// Case 7. The eye inside one grid. Faces crossing the near plane are cut
// there, and each cell the plane cuts gets a cap that enters it with the
// field interpolated on the plane (NearClip.h): the ray's walk starts inside
// the right cells with the right values. The answer is the closed form from
// the near plane on (linear field, extinction linear in the scalar: exact
// for the engine's model), for hexahedra and tetrahedra, near planes from
// the engine's own limit (1.3e-9 here: caps far wider than the image) to 0.3,
// and any thread count (bitwise), looking towards the cube's centre and away
// from it. Bound 5e-7: the float image (measured 4e-8 to 6e-8). Before the
// near-plane clip the engine skipped every face with a vertex in front of
// the plane and these views were off by up to 0.87 (Stability.md).
TEST(Stability, EyeInsideOneGridMatchesTheChordFromTheNearPlane)
{
  const Grid hexes = hexesOf(kCube, 5), tets = tetsOf(kCube, 4);
  // Towards the cube's centre, and away from it (the centre behind the eye).
  for (const Vec3 focal : { Vec3{ 0.5, 0.3, -1 }, Vec3{ 0.3, 0.1, 1.5 } })
    for (const Grid* g : { &hexes, &tets })
      for (double nearClip : { 0.0, 1e-3, 0.3 })
      {
        Camera c;
        c.position = { 0.1, -0.05, 0.2 };
        c.focalPoint = focal;
        c.viewUp = { 0.1, 1, 0 };
        c.viewAngle = 70;
        c.nearClip = nearClip;
        const ClipResult r = compareWithChords({ g }, { kCube }, c);
        std::printf("eye inside %s, near %g: worst %.2e, %llu faces cut, state errors %llu\n",
          g == &hexes ? "hexahedra" : "tetrahedra", nearClip, r.worst,
          static_cast<unsigned long long>(r.stats.nearClippedTriangles),
          static_cast<unsigned long long>(r.stats.stateErrors));
        EXPECT_LT(r.worst, 5e-7) << nearClip;
        EXPECT_GT(r.stats.nearClippedTriangles, 0u);
        EXPECT_EQ(r.stats.stateErrors, 0u);
        const ClipResult one = compareWithChords({ g }, { kCube }, c, 1);
        const ClipResult two = compareWithChords({ g }, { kCube }, c, 2);
        EXPECT_EQ(one.image.rgba, r.image.rgba);
        EXPECT_EQ(two.image.rgba, r.image.rgba);
      }
}

// Case 7. The eye inside two overlapping grids (a hexahedral and a
// tetrahedral one, each with its own linear field): each grid's inside
// state starts from its own cap. Under Sum the optical depths add. Bound
// 5e-7 as above.
TEST(Stability, EyeInsideTwoOverlappingGrids)
{
  const Grid hexes = hexesOf(kCube, 4), tets = tetsOf(kShifted, 3);
  for (double nearClip : { 0.0, 0.05 })
  {
    Camera c;
    c.position = { 0.1, -0.05, 0.2 };
    c.focalPoint = { -0.4, 0.6, 1 };
    c.viewUp = { 0, 0.2, 1 };
    c.viewAngle = 80;
    c.nearClip = nearClip;
    const ClipResult r = compareWithChords({ &hexes, &tets }, { kCube, kShifted }, c);
    std::printf("eye inside two grids, near %g: worst %.2e, %llu faces cut, state errors %llu\n",
      nearClip, r.worst, static_cast<unsigned long long>(r.stats.nearClippedTriangles),
      static_cast<unsigned long long>(r.stats.stateErrors));
    EXPECT_LT(r.worst, 5e-7) << nearClip;
    EXPECT_EQ(r.stats.stateErrors, 0u);
  }
}

// Case 7. Grids crossing the near plane with the eye outside them: an
// oblique near plane cuts the cube (and, in the second scene, both grids)
// through cells, in perspective and parallel projection. The image is the
// closed form of what lies beyond the plane. Bound 5e-7 as above.
TEST(Stability, GridsCrossingTheNearPlane)
{
  const Grid hexes = hexesOf(kCube, 5), tets = tetsOf(kShifted, 3);
  for (bool parallel : { false, true })
  {
    Camera c;
    c.position = { 1.5, 2.5, 2.0 };
    c.focalPoint = { 0, 0, 0 };
    c.viewUp = { 0, 0, 1 };
    c.viewAngle = 40;
    c.parallel = parallel;
    c.parallelScale = 1.8;
    c.nearClip = 3.2; // the eye is 3.54 from the centre: the plane cuts both grids
    const ClipResult one = compareWithChords({ &hexes }, { kCube }, c);
    const ClipResult both = compareWithChords({ &hexes, &tets }, { kCube, kShifted }, c);
    std::printf("%s, near plane through the grids: worst %.2e (one grid), %.2e (two), %llu "
                "faces cut\n",
      parallel ? "parallel" : "perspective", one.worst, both.worst,
      static_cast<unsigned long long>(both.stats.nearClippedTriangles));
    EXPECT_LT(one.worst, 5e-7);
    EXPECT_LT(both.worst, 5e-7);
    EXPECT_GT(both.stats.nearClippedTriangles, 0u);
    EXPECT_EQ(one.stats.stateErrors, 0u);
    EXPECT_EQ(both.stats.stateErrors, 0u);
  }
}
