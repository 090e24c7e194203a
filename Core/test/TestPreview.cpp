// Node approximations and the approximate preview (thesis 3.4.3).
#include "CoreTestUtil.h"
#include "slv/KdApproximation.h"
#include "slv/PreviewGrid.h"
#include "slv/SceneIndex.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace slv;
using slvtest::alphaAt;
using slvtest::boxGrid;
using slvtest::maxAbsDiff;
using slvtest::rms;

namespace
{
TransferTable rampTable()
{
  const float rgb[6] = { 1, 0, 0, 0, 0, 1 };
  const float a[2] = { 0.1f, 0.8f };
  return TransferTable::fromSamples(0.0, 1.0, rgb, a, 2, 1.0);
}
Camera view()
{
  Camera c = slvtest::orthoCamera();
  c.position = { 2.5, 1.5, 6 };
  c.parallelScale = 0.9;
  return c;
}
struct Scene
{
  Grid grid;
  KdTree tree;
  KdApproximation approx;
  explicit Scene(const std::function<double(const Vec3&)>& f, int n = 17)
    : grid(boxGrid({ -0.6, -0.6, -0.6 }, { 0.6, 0.6, 0.6 }, n, f))
  {
    const std::vector<const Grid*> grids{ &grid };
    const SceneBoxes sb = sceneBoxes(grids);
    tree.build(sb.triangles, sb.cells, { 32, 30 }, SceneReach(grids, sb));
    approx.build(tree, grid.points, grid.scalars);
  }
  int depth() const
  {
    int d = 0;
    for (const KdNode& n : tree.nodes())
      d = std::max(d, n.depth);
    return d;
  }
  Image preview(
    int depth, double tol, PreviewInfo* info = nullptr, const TransferTable& tf = rampTable()) const
  {
    PreviewOptions o;
    o.depth = depth;
    o.tolerance = tol;
    Grid g = buildPreviewGrid(tree, approx, o, info);
    return slvtest::renderGrids({ &g }, view(), 64, 64, tf);
  }
  Image exact(const TransferTable& tf = rampTable()) const
  {
    return slvtest::renderGrids({ &grid }, view(), 64, 64, tf);
  }
};
} // namespace

TEST(Approximation, ReproducesATrilinearFieldExactly)
{
  const auto f = [](const Vec3& p)
  { return 0.4 + 0.2 * p.x - 0.3 * p.y + 0.1 * p.z + 0.2 * p.x * p.y * p.z - 0.1 * p.y * p.z; };
  Scene s(f, 9);
  for (std::size_t i = 0; i < s.tree.nodes().size(); ++i)
  {
    const KdNode& n = s.tree.nodes()[i];
    EXPECT_LT(s.approx.error(i), 1e-5) << i;
    for (int k = 0; k < 8; ++k)
      EXPECT_NEAR(s.approx.corners(i)[k], f(n.region.corner(k)), 1e-5) << i << " corner " << k;
  }
}

TEST(Approximation, NodesWithoutSamplesInheritTheirParent)
{
  // Two points only: most nodes hold no sample.
  Scene s([](const Vec3&) { return 0.0; }, 5);
  KdApproximation a;
  a.build(s.tree, { Vec3{ -0.5, -0.5, -0.5 }, Vec3{ 0.5, 0.5, 0.5 } }, { 0.2f, 0.8f });
  for (std::size_t i = 0; i < s.tree.nodes().size(); ++i)
    for (int k = 0; k < 8; ++k)
    {
      EXPECT_TRUE(std::isfinite(a.corners(i)[k]));
      EXPECT_GE(a.corners(i)[k], -1.0f);
      EXPECT_LE(a.corners(i)[k], 2.0f);
    }
  std::string why;
  KdApproximation b;
  EXPECT_FALSE(b.assign(a.cornerData(), { 1.0f }, s.tree.nodes().size(), why));
  EXPECT_TRUE(b.assign(a.cornerData(), a.errorData(), s.tree.nodes().size(), why)) << why;
}

TEST(Preview, ErrorShrinksMonotonicallyWithDepth)
{
  const auto wavy = [](const Vec3& p)
  { return 0.5 + 0.4 * std::sin(3 * p.x + 2 * p.y) * std::cos(2.5 * p.z); };
  Scene s(wavy);
  const Image exact = s.exact();
  ASSERT_GE(s.depth(), 5);
  double lastBound = 1e30;
  std::size_t lastBoxes = 0;
  std::vector<double> image;
  for (int d = 0; d <= s.depth(); ++d)
  {
    PreviewInfo info;
    const double e = rms(s.preview(d, 0, &info), exact);
    image.push_back(e);
    // The data-space error (largest deviation of a sample from the drawn
    // approximation) never grows: guaranteed by KdApproximation.
    EXPECT_LE(info.maxError, lastBound) << "depth " << d;
    EXPECT_GE(info.boxes, lastBoxes);
    lastBound = info.maxError;
    lastBoxes = info.boxes;
  }
  // In the image the error need not fall at every step (here 0.034 at
  // depth 0, 0.040 at depth 1: one least-squares box happened to blur the
  // view better than two), but it falls by an order of magnitude overall.
  // Stated tolerance at full depth: RMS below 0.005 of full scale.
  EXPECT_LT(image.back(), 0.005);
  EXPECT_GT(image.front(), 10 * image.back()) << "depth matters";
}

TEST(Preview, FullDepthEqualsTheExactRender)
{
  const auto linear = [](const Vec3& p) { return 0.5 + 0.3 * p.x - 0.2 * p.y + 0.25 * p.z; };
  Scene s(linear);
  // Same geometry: with a constant transfer function only the boxes'
  // extent matters, and the leaves' boxes tile the grid exactly.
  const TransferTable flat = slvtest::constantTable(0.6f);
  EXPECT_LT(maxAbsDiff(s.preview(s.depth(), 0, nullptr, flat), s.exact(flat)), 1e-5);
  // Same field (linear, reproduced exactly): the rest is homogeneous
  // integration over longer segments (boxes of several cells).
  EXPECT_LT(maxAbsDiff(s.preview(s.depth(), 0), s.exact()), 5e-3);
}

TEST(Preview, ToleranceStopsWhereTheApproximationIsGoodEnough)
{
  const auto wavy = [](const Vec3& p)
  { return 0.5 + 0.4 * std::sin(3 * p.x + 2 * p.y) * std::cos(2.5 * p.z); };
  Scene s(wavy);
  PreviewInfo full, coarse;
  s.preview(s.depth(), 0, &full);
  const Image im = s.preview(s.depth(), 0.05, &coarse);
  EXPECT_LT(coarse.boxes, full.boxes);
  EXPECT_LE(coarse.maxError, 0.05);
  EXPECT_LT(rms(im, s.exact()), 0.02);
}
