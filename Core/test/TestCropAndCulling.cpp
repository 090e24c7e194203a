// The restrict box (3.1.5) and k-d tree culling (3.4.2) in the renderer.
#include "CoreTestUtil.h"
#include "slv/SceneIndex.h"

#include <gtest/gtest.h>

#include <array>

#include <cmath>

using namespace slv;
using slvtest::alphaAt;
using slvtest::boxGrid;
using slvtest::maxAbsDiff;
using slvtest::rms;

namespace
{
Box box(Vec3 lo, Vec3 hi)
{
  Box b;
  b.add(lo);
  b.add(hi);
  return b;
}
KdTree treeFor(const std::vector<const Grid*>& grids, std::uint32_t leaf = 16)
{
  const SceneBoxes sb = sceneBoxes(grids);
  KdTree t;
  t.build(sb.triangles, sb.cells, { leaf, 30 }, SceneReach(grids, sb));
  return t;
}
/// Red-to-blue colour, opacity 0.2 to 0.9 over the scalar range [0, 1].
TransferTable rampTable()
{
  const float rgb[6] = { 1, 0, 0, 0, 0, 1 };
  const float a[2] = { 0.2f, 0.9f };
  return TransferTable::fromSamples(0.0, 1.0, rgb, a, 2, 1.0);
}
double wavy(const Vec3& p)
{
  return 0.5 + 0.4 * std::sin(2 * p.x + p.y) * std::cos(1.5 * p.z);
}
Camera tilted(bool parallel)
{
  Camera c = slvtest::orthoCamera();
  c.position = { 2.5, 1.5, 6 };
  c.parallel = parallel;
  c.parallelScale = 1.2;
  c.viewAngle = 25;
  return c;
}
} // namespace

TEST(Crop, SlabCutByTheRestrictBoxMatchesBeerLambert)
{
  Grid g = boxGrid({ -0.5, -0.5, -0.3 }, { 0.5, 0.5, 0.3 }, 5);
  const float alpha = 0.7f;
  RenderSettings rs;
  rs.earlyTerminationOpacity = 1.0;
  rs.crop = true;
  rs.cropBox = box({ -0.2, -2, -0.1 }, { 2, 0.35, 0.25 }); // cuts x, y and both z faces
  RenderStats stats;
  Image im = slvtest::renderGrids(
    { &g }, slvtest::orthoCamera(), 40, 40, slvtest::constantTable(alpha), rs, &stats);
  const double expected = 1 - std::exp(std::log1p(-double(alpha)) * 0.35);
  int inside = 0;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i)
    {
      const double x = -1 + (i + 0.5) / 20, y = -1 + (j + 0.5) / 20;
      const bool in = x > -0.2 && x < 0.5 && y > -0.5 && y < 0.35;
      inside += in;
      EXPECT_NEAR(alphaAt(im, i, j), in ? expected : 0.0, 1e-6) << i << "," << j;
    }
  EXPECT_EQ(inside, 14 * 17);
  EXPECT_EQ(stats.stateErrors, 0u);
}

TEST(Crop, BoxEdgeInsideTwoOverlappingGridsUnderSum)
{
  // Two constant media overlapping in x in [-0.2, 0.3]; under Sum their
  // extinctions add, so alpha = 1 - exp(-(s1 L1 + s2 L2)) with L_i the
  // length of grid i inside the box along the ray. The box's faces at
  // z = -0.15 and z = 0.1 lie inside both grids.
  Grid a = boxGrid({ -0.8, -0.5, -0.4 }, { 0.3, 0.5, 0.4 }, 4, [](const Vec3&) { return 0.0; });
  Grid b = boxGrid({ -0.2, -0.5, -0.3 }, { 0.8, 0.5, 0.3 }, 6, [](const Vec3&) { return 1.0; });
  const TransferTable tf = rampTable();
  const double s1 = -std::log1p(-0.2), s2 = -std::log1p(-0.9);
  RenderSettings rs;
  rs.overlap = OverlapPolicy::Sum;
  rs.earlyTerminationOpacity = 1.0;
  rs.crop = true;
  rs.cropBox = box({ -1, -1, -0.15 }, { 1, 1, 0.1 });
  RenderStats stats;
  Image im = slvtest::renderGrids({ &a, &b }, slvtest::orthoCamera(), 40, 40, tf, rs, &stats);
  for (int i = 0; i < 40; ++i)
  {
    const double x = -1 + (i + 0.5) / 20;
    const double L1 = (x > -0.8 && x < 0.3) ? 0.25 : 0.0;
    const double L2 = (x > -0.2 && x < 0.8) ? 0.25 : 0.0;
    EXPECT_NEAR(alphaAt(im, i, 20), 1 - std::exp(-(s1 * L1 + s2 * L2)), 2e-6) << i;
  }
  EXPECT_EQ(stats.stateErrors, 0u);
}

TEST(Crop, FinerMeshGivesTheSameCroppedImage)
{
  // Mesh invariance with a restrict box: the partial segments at the box
  // faces interpolate the (linear) field exactly however the cells fall.
  const auto linear = [](const Vec3& p) { return 0.5 + 0.3 * p.x - 0.2 * p.y + 0.25 * p.z; };
  Grid coarse = boxGrid({ -0.6, -0.6, -0.6 }, { 0.6, 0.6, 0.6 }, 3, linear);
  Grid fine = boxGrid({ -0.6, -0.6, -0.6 }, { 0.6, 0.6, 0.6 }, 13, linear);
  RenderSettings rs;
  rs.crop = true;
  rs.cropBox = box({ -0.33, -0.41, -0.27 }, { 0.52, 0.38, 0.44 });
  // Extinction is linear in the scalar here, and homogeneous integration
  // of the mean scalar integrates a linear extinction exactly: opacity must
  // not depend on where the cells end (colour would, through the weights).
  for (bool parallel : { true, false })
  {
    Image a = slvtest::renderGrids({ &coarse }, tilted(parallel), 48, 48, rampTable(), rs);
    Image b = slvtest::renderGrids({ &fine }, tilted(parallel), 48, 48, rampTable(), rs);
    double worst = 0, total = 0;
    for (int p = 0; p < 48 * 48; ++p)
    {
      worst = std::max(worst, double(std::abs(a.rgba[4 * p + 3] - b.rgba[4 * p + 3])));
      total += a.rgba[4 * p + 3];
    }
    EXPECT_LT(worst, 2e-6) << (parallel ? "parallel" : "perspective");
    EXPECT_GT(total, 50.0);
  }
}

TEST(Culling, TreeWithACoveringBoxIsBitwiseIdentical)
{
  Grid a = boxGrid({ -0.8, -0.5, -0.4 }, { 0.3, 0.5, 0.4 }, 9, wavy);
  Grid b = boxGrid({ -0.2, -0.6, -0.3 }, { 0.8, 0.4, 0.5 }, 7, wavy);
  const std::vector<const Grid*> grids{ &a, &b };
  const KdTree tree = treeFor(grids);
  for (bool parallel : { true, false })
  {
    RenderSettings plain;
    Image ref = slvtest::renderGrids(grids, tilted(parallel), 64, 64, rampTable(), plain);
    RenderSettings rs;
    rs.tree = &tree;
    rs.crop = true;
    rs.cropBox = box({ -5, -5, -5 }, { 5, 5, 5 });
    RenderStats stats;
    Image im = slvtest::renderGrids(grids, tilted(parallel), 64, 64, rampTable(), rs, &stats);
    EXPECT_FALSE(stats.treeMismatch);
    EXPECT_EQ(im.rgba, ref.rgba) << "bitwise";
  }
}

TEST(Culling, ZoomedViewCullsOffScreenSubtreesBitwiseIdentically)
{
  Grid a = boxGrid({ -0.8, -0.5, -0.4 }, { 0.3, 0.5, 0.4 }, 17, wavy);
  Grid b = boxGrid({ -0.2, -0.6, -0.3 }, { 0.8, 0.4, 0.5 }, 13, wavy);
  const std::vector<const Grid*> grids{ &a, &b };
  const KdTree tree = treeFor(grids, 8);
  Camera zoom = tilted(false);
  zoom.viewAngle = 1.5; // about 16x zoom on the centre
  RenderSettings plain;
  RenderStats s0, s1;
  Image ref = slvtest::renderGrids(grids, zoom, 64, 64, rampTable(), plain, &s0);
  RenderSettings rs;
  rs.tree = &tree;
  Image im = slvtest::renderGrids(grids, zoom, 64, 64, rampTable(), rs, &s1);
  EXPECT_EQ(im.rgba, ref.rgba) << "bitwise";
  EXPECT_GT(s1.culledTriangles, s1.triangles / 2) << "most of the scene is off screen";
  EXPECT_GT(s1.activeTriangles, 100u) << "something is on screen";
  EXPECT_EQ(s1.activeTriangles, s0.activeTriangles);
  EXPECT_EQ(s1.fragments, s0.fragments);
}

TEST(Culling, RestrictBoxCullingMatchesTheUnculledCrop)
{
  // A box that cuts both grids: the tree drops the faces of cells wholly
  // outside it, which changes nothing inside it.
  Grid a = boxGrid({ -0.8, -0.5, -0.4 }, { 0.3, 0.5, 0.4 }, 17, wavy);
  Grid b = boxGrid({ -0.2, -0.6, -0.3 }, { 0.8, 0.4, 0.5 }, 13, wavy);
  const std::vector<const Grid*> grids{ &a, &b };
  const KdTree tree = treeFor(grids, 8);
  for (OverlapPolicy policy :
    { OverlapPolicy::Average, OverlapPolicy::Priority, OverlapPolicy::Sum })
    for (bool parallel : { true, false })
    {
      RenderSettings rs;
      rs.overlap = policy;
      rs.crop = true;
      rs.cropBox = box({ -0.37, -0.23, -0.11 }, { 0.41, 0.29, 0.19 });
      RenderStats s0, s1;
      Image ref = slvtest::renderGrids(grids, tilted(parallel), 64, 64, rampTable(), rs, &s0);
      rs.tree = &tree;
      Image im = slvtest::renderGrids(grids, tilted(parallel), 64, 64, rampTable(), rs, &s1);
      EXPECT_GT(s1.culledTriangles, s1.triangles / 3);
      EXPECT_LT(maxAbsDiff(im, ref), 1e-6) << int(policy) << " " << parallel;
      EXPECT_EQ(s1.stateErrors, 0u);
      EXPECT_EQ(s0.stateErrors, 0u);
      double sum = 0;
      for (float v : ref.rgba)
        sum += v;
      EXPECT_GT(sum, 10.0) << "the box shows something";
    }
}

TEST(Culling, ThreadCountInvariantWithTreeAndCrop)
{
  Grid a = boxGrid({ -0.8, -0.5, -0.4 }, { 0.3, 0.5, 0.4 }, 11, wavy);
  Grid b = boxGrid({ -0.2, -0.6, -0.3 }, { 0.8, 0.4, 0.5 }, 9, wavy);
  const std::vector<const Grid*> grids{ &a, &b };
  const KdTree tree = treeFor(grids, 8);
  RenderSettings rs;
  rs.tree = &tree;
  rs.crop = true;
  rs.cropBox = box({ -0.37, -0.23, -0.11 }, { 0.41, 0.29, 0.19 });
  rs.threads = 1;
  Image one = slvtest::renderGrids(grids, tilted(false), 70, 50, rampTable(), rs);
  for (int t : { 2, 3, 7 })
  {
    rs.threads = t;
    Image im = slvtest::renderGrids(grids, tilted(false), 70, 50, rampTable(), rs);
    EXPECT_EQ(im.rgba, one.rgba) << t << " threads";
  }
}

// A tree may index the first grids only (the mapper's volume input, with
// surfaces of its second input after them): it culls those, keeps the rest,
// and the image is the one without a tree. A tree of more triangles than the
// grids have is not used.
TEST(Culling, TreeOfTheFirstGridsCullsThemAndKeepsTheRest)
{
  Grid a = boxGrid({ -0.8, -0.5, -0.4 }, { 0.3, 0.5, 0.4 }, 5, wavy);
  Grid b = boxGrid({ -0.2, -0.6, -0.3 }, { 0.8, 0.4, 0.5 }, 4, wavy);
  const KdTree onlyA = treeFor({ &a });
  RenderSettings rs;
  rs.crop = true;
  rs.cropBox = Box::fromBounds(std::array<double, 6>{ -0.8, -0.3, -0.5, 0.5, -0.4, 0.4 }.data());
  const Image ref = slvtest::renderGrids({ &a, &b }, tilted(false), 32, 32, rampTable(), rs);
  rs.tree = &onlyA;
  RenderStats stats;
  const Image im = slvtest::renderGrids({ &a, &b }, tilted(false), 32, 32, rampTable(), rs, &stats);
  EXPECT_FALSE(stats.treeMismatch);
  EXPECT_GT(stats.culledTriangles, 0u);
  EXPECT_EQ(im.rgba, ref.rgba);

  const KdTree both = treeFor({ &a, &b });
  rs.tree = &both;
  const Image onlyOne =
    slvtest::renderGrids({ &a }, tilted(false), 32, 32, rampTable(), rs, &stats);
  EXPECT_TRUE(stats.treeMismatch);
  rs.tree = nullptr;
  EXPECT_EQ(
    onlyOne.rgba, slvtest::renderGrids({ &a }, tilted(false), 32, 32, rampTable(), rs).rgba);
}

TEST(Culling, ReachCoversBothCells)
{
  Grid g = boxGrid({ 0, 0, 0 }, { 1, 1, 1 }, 3);
  const std::vector<const Grid*> grids{ &g };
  const SceneBoxes sb = sceneBoxes(grids);
  const SceneReach reach(grids, sb);
  ASSERT_EQ(sb.cells.size(), 8u);
  for (const Box& c : sb.cells)
    for (int a = 0; a < 3; ++a)
      EXPECT_DOUBLE_EQ(c.hi[a] - c.lo[a], 0.5);
  Face f;
  for (std::size_t t = 0; t < g.faces->size(); ++t)
    if (g.faces->face(t, f))
      for (std::int32_t c : { f.cellPos, f.cellNeg })
        if (c >= 0)
        {
          EXPECT_TRUE(reach(t).contains(sb.cells[c]));
          EXPECT_TRUE(reach(t).contains(sb.triangles[t]));
          EXPECT_TRUE(sb.cells[c].contains(sb.triangles[t]));
        }
  EXPECT_NE(gridSignature(g), gridSignature(boxGrid({ 0, 0, 0 }, { 1, 1, 1.001 }, 3)));
  EXPECT_EQ(gridSignature(g), gridSignature(boxGrid({ 0, 0, 0 }, { 1, 1, 1 }, 3)));
}
