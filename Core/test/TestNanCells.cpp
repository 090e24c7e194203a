// Cells of NaN values: a grid of their own (buildNanCells), drawn with the
// transfer table's NaN entry, against closed forms and the finite image.
#include "CoreTestUtil.h"

#include "slv/NanCells.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace slv;
using slvtest::alphaAt;

namespace
{
const float kNaN = std::numeric_limits<float>::quiet_NaN();

/// Premultiplied RGBA of pixel (i, j).
const float* pixel(const Image& im, int i, int j)
{
  return &im.rgba[4 * (static_cast<std::size_t>(j) * im.width + i)];
}

/// A slab [-0.5, 0.5]^2 x [0, 0.6] of 2 x 2 x 3 points: the cell z in
/// [0.3, 0.6] (nearer the eye of orthoCamera) touches NaN (its top points,
/// or its cell scalar), the cell below holds 0.5.
StructuredInput twoLayerSlab(bool cellScalars)
{
  StructuredInput in;
  in.dims = { 2, 2, 3 };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
      {
        in.points.push_back({ i - 0.5, j - 0.5, 0.3 * k });
        if (!cellScalars)
          in.scalars.push_back(k == 2 ? kNaN : 0.5f);
      }
  if (cellScalars)
    in.scalars = { 0.5f, kNaN };
  in.cellScalars = cellScalars;
  return in;
}

struct Built
{
  Grid finite, nan;
  BuildReport report;
};

template<class Input>
Built build(const Input& in)
{
  Built b;
  b.nan = buildNanCells(in, b.report);
  if constexpr (std::is_same_v<Input, StructuredInput>)
    b.finite = buildStructuredGrid(in, b.report);
  else
    b.finite = buildUnstructuredGrid(in, b.report);
  return b;
}
} // namespace

TEST(NanCells, TransferTableMapsNaNToItsOwnEntry)
{
  TransferTable tf = slvtest::constantTable(0.5f, 0.2f, 0.4f, 0.6f);
  EXPECT_EQ(tf.lookup(kNaN).sigma, 0.0f) << "transparent until set";
  tf.setNan(1, 1, 0, 0.75);
  const TransferTable::Entry e = tf.lookup(std::nan(""));
  EXPECT_EQ(e.r, 1.0f);
  EXPECT_EQ(e.b, 0.0f);
  EXPECT_NEAR(e.sigma, std::log(4.0), 1e-6);
  // Clamping and NaN elsewhere are unchanged.
  EXPECT_EQ(tf.lookup(-1e30).r, 0.2f);
  EXPECT_EQ(tf.lookup(1e30).r, 0.2f);
  tf.setNan(NAN, 2, 0, NAN);
  EXPECT_EQ(tf.lookup(kNaN).r, 0.0f);
  EXPECT_EQ(tf.lookup(kNaN).g, 1.0f) << "clamped to [0, 1]";
  EXPECT_EQ(tf.lookup(kNaN).sigma, 0.0f);
}

TEST(NanCells, StructuredCellsTouchingANaNPoint)
{
  // 3 x 3 x 3 points, 8 cells: the centre point touches all, a corner one.
  for (int p : { 13, 0 })
  {
    StructuredInput in = slvtest::boxInput({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 3);
    in.scalars[p] = kNaN;
    Built b = build(in);
    const std::size_t expected = p == 13 ? 8 : 1;
    EXPECT_EQ(b.report.nanPoints, 1u);
    EXPECT_EQ(b.report.nanCells, expected);
    EXPECT_EQ(b.report.invalidPoints, 1u) << "the finite grid leaves them out";
    EXPECT_EQ(b.report.blankedCells, expected);
    ASSERT_TRUE(b.nan.nanCells);
    EXPECT_TRUE(b.nan.cellScalars);
    ASSERT_EQ(b.nan.scalars.size(), 8u);
    for (float s : b.nan.scalars)
      EXPECT_TRUE(std::isnan(s));
  }
  // No NaN: no faces. Inf is not NaN: left out, not drawn.
  StructuredInput in = slvtest::boxInput({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 3);
  in.scalars[0] = INFINITY;
  Built b = build(in);
  EXPECT_EQ(b.nan.faces->size(), 0u);
  EXPECT_FALSE(b.nan.nanCells);
  EXPECT_EQ(b.report.nanPoints, 0u);
  // Hidden cells stay hidden, NaN or not; bad sizes give no grid (the
  // finite grid's builder reports them).
  in = slvtest::boxInput({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }, 3);
  in.scalars[0] = kNaN;
  in.cellVisible.assign(8, 1);
  in.cellVisible[0] = 0;
  BuildReport r;
  EXPECT_EQ(buildNanCells(in, r).faces->size(), 0u);
  in.scalars.pop_back();
  EXPECT_EQ(buildNanCells(in, r).faces->size(), 0u);
}

TEST(NanCells, SlabMatchesTheClosedFormForEveryMethod)
{
  // Front: NaN medium over 0.3, back: the table's over 0.3 (unit distance 1).
  const double aN = 0.7, aT = 0.4;
  const double cN[3] = { 1, 1, 0 }, cT[3] = { 0.2, 0.5, 1 };
  TransferTable tf = slvtest::constantTable(float(aT), 0.2f, 0.5f, 1.0f);
  tf.setNan(cN[0], cN[1], cN[2], aN);
  const double front = 1 - std::pow(1 - aN, 0.3), back = 1 - std::pow(1 - aT, 0.3);
  for (bool cellScalars : { false, true })
  {
    Built b = build(twoLayerSlab(cellScalars));
    EXPECT_EQ(b.report.nanCells, 1u);
    for (IntegrationMethod m : { IntegrationMethod::Homogeneous, IntegrationMethod::PreIntegrated,
           IntegrationMethod::Subdivided })
    {
      RenderSettings rs;
      rs.integration = m;
      rs.earlyTerminationOpacity = 1;
      RenderStats stats;
      const Image im =
        slvtest::renderGrids({ &b.finite, &b.nan }, slvtest::orthoCamera(), 8, 8, tf, rs, &stats);
      EXPECT_EQ(stats.stateErrors, 0u);
      const float* px = pixel(im, 4, 4);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(px[c], cN[c] * front + (1 - front) * cT[c] * back, 1e-5)
          << "channel " << c << ", cell scalars " << cellScalars << ", method " << int(m);
      EXPECT_NEAR(px[3], front + (1 - front) * back, 1e-5);
    }
  }
}

TEST(NanCells, NaNEntryEqualToTheTableGivesTheFiniteImage)
{
  // Tetrahedra with NaN at interior and boundary points: the two grids
  // abut without a crack, so with the NaN entry equal to the (constant)
  // table the image is that of the all-finite mesh.
  UnstructuredInput in =
    slvtest::kuhnTetsInput({ -0.6, -0.5, -0.4 }, { 0.5, 0.6, 0.4 }, 4, 0.03, 7);
  const UnstructuredInput finiteIn = in;
  for (std::size_t p : { std::size_t(31), std::size_t(62), std::size_t(0), std::size_t(57) })
    in.scalars[p] = kNaN;
  Built b = build(in);
  ASSERT_GT(b.report.nanCells, 10u);
  BuildReport r;
  const Grid whole = buildUnstructuredGrid(finiteIn, r);
  TransferTable tf = slvtest::constantTable(0.6f, 0.3f, 0.6f, 0.9f);
  tf.setNan(0.3, 0.6, 0.9, 0.6);
  slv::Camera cams[2] = { slvtest::orthoCamera(), slvtest::orthoCamera() };
  cams[1].parallel = false;
  cams[1].position = { 1.2, 0.9, 2.6 };
  for (const slv::Camera& cam : cams)
  {
    RenderStats stats;
    const Image both = slvtest::renderGrids({ &b.finite, &b.nan }, cam, 40, 40, tf, {}, &stats);
    const Image ref = slvtest::renderGrids({ &whole }, cam, 40, 40, tf);
    EXPECT_EQ(stats.stateErrors, 0u);
    EXPECT_LT(slvtest::maxAbsDiff(both, ref), 2e-6);
  }
}

TEST(NanCells, LeftOutWhereTheyCannotShow)
{
  // NaN opacity 0, or a blend mode of extrema or crossings: the NaN grid
  // changes nothing, not even the Average of a grid it overlaps.
  Built b = build(twoLayerSlab(false));
  const Grid other = slvtest::boxGrid(
    { -0.3, -0.3, 0.1 }, { 0.3, 0.3, 0.5 }, 3, [](const Vec3& p) { return 0.3 + p.z; });
  TransferTable tf = slvtest::constantTable(0.5f);
  std::vector<float> rgb, alpha;
  for (int k = 0; k < 16; ++k)
  {
    rgb.insert(rgb.end(), { k / 15.0f, 0.5f, 1 - k / 15.0f });
    alpha.push_back(0.1f + 0.05f * k);
  }
  tf = TransferTable::fromSamples(0, 1, rgb.data(), alpha.data(), 16, 1.0);
  for (BlendMode blend : { BlendMode::Composite, BlendMode::MaximumIntensity,
         BlendMode::MinimumIntensity, BlendMode::Isosurface })
  {
    tf.setNan(1, 0, 0, blend == BlendMode::Composite ? 0.0 : 0.9);
    RenderSettings rs;
    rs.blend = blend;
    rs.isoValues = { 0.45 };
    rs.overlap = OverlapPolicy::Average;
    const Image with =
      slvtest::renderGrids({ &b.finite, &other, &b.nan }, slvtest::orthoCamera(), 16, 16, tf, rs);
    const Image without =
      slvtest::renderGrids({ &b.finite, &other }, slvtest::orthoCamera(), 16, 16, tf, rs);
    EXPECT_EQ(with.rgba, without.rgba) << "blend " << int(blend);
  }
  // Shown, it covers the other grid's part of the NaN cell under Average.
  tf.setNan(1, 0, 0, 0.9);
  RenderSettings rs;
  rs.overlap = OverlapPolicy::Average;
  const Image with =
    slvtest::renderGrids({ &b.finite, &other, &b.nan }, slvtest::orthoCamera(), 16, 16, tf, rs);
  EXPECT_GT(pixel(with, 8, 8)[0], 0.5f);
}

TEST(NanCells, SliceShowsTheNaNColour)
{
  Built b = build(twoLayerSlab(true));
  TransferTable tf = slvtest::constantTable(0.5f, 0, 0, 1);
  tf.setNan(1, 1, 0, 0.8);
  RenderSettings rs;
  rs.blend = BlendMode::Slice;
  for (double z : { 0.45, 0.15 })
  {
    rs.slicePlane = { { 0, 0, z }, { 0, 0, 1 } };
    const Image im =
      slvtest::renderGrids({ &b.finite, &b.nan }, slvtest::orthoCamera(), 8, 8, tf, rs);
    const float* px = pixel(im, 4, 4);
    if (z > 0.3)
    {
      EXPECT_NEAR(px[3], 0.8, 1e-5);
      EXPECT_NEAR(px[0], 0.8, 1e-5);
      EXPECT_NEAR(px[2], 0.0, 1e-6);
    }
    else
    {
      EXPECT_NEAR(px[3], 0.5, 1e-5);
      EXPECT_NEAR(px[2], 0.5, 1e-5);
    }
  }
}
