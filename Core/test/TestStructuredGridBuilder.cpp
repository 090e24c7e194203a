#include "CoreTestUtil.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace slv;

namespace
{
/// Every triangle's normal must point away from cellNeg and towards cellPos.
void expectOutward(const Grid& g, std::size_t& boundary, std::size_t& interior)
{
  boundary = interior = 0;
  Face f;
  for (std::size_t id = 0; id < g.faces->size(); ++id)
  {
    if (!g.faces->face(id, f))
      continue;
    const Vec3 &a = g.points[f.v[0]], &b = g.points[f.v[1]], &c = g.points[f.v[2]];
    const Vec3 n = cross(b - a, c - a);
    ASSERT_GT(dot(n, n), 0.0);
    if (f.cellPos < 0 || f.cellNeg < 0)
    {
      ++boundary;
      // Compare with the direction from the grid centre (convex test grids).
      const Vec3 m = (1.0 / 3) * (a + b + c);
      const double side = dot(n, m - Vec3{ 0.5, 0.5, 0.5 });
      if (f.cellPos < 0)
        EXPECT_GT(side, 0) << "boundary face " << id << " points inward";
      else
        EXPECT_LT(side, 0) << "boundary face " << id << " points outward but is inward-owned";
    }
    else
      ++interior;
  }
}
} // namespace

TEST(StructuredGridBuilder, SingleCellHasTwelveOutwardBoundaryTriangles)
{
  Grid g = slvtest::boxGrid({ 0, 0, 0 }, { 1, 1, 1 }, 2);
  EXPECT_EQ(g.faces->size(), 12u);
  EXPECT_EQ(g.numberOfCells(), 1u);
  std::size_t nb, ni;
  expectOutward(g, nb, ni);
  EXPECT_EQ(nb, 12u);
  EXPECT_EQ(ni, 0u);
}

TEST(StructuredGridBuilder, LeftHandedGridIsStillOutward)
{
  // Mirror x: the index space becomes left-handed.
  Grid g = slvtest::boxGrid({ 1, 0, 0 }, { 0, 1, 1 }, 3);
  std::size_t nb, ni;
  expectOutward(g, nb, ni);
  EXPECT_EQ(nb, 6u * 4 * 2);
  EXPECT_EQ(ni, 3u * 1 * 4 * 2) << "3 directions x 1 inner plane x 4 quads x 2 triangles";
}

TEST(StructuredGridBuilder, BlankedAndNaNPointsRemoveCellsAndExposeFaces)
{
  StructuredInput in;
  in.dims = { 3, 2, 2 };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i)
      {
        in.points.push_back({ double(i) * 0.5, double(j), double(k) });
        in.scalars.push_back(1.0f);
      }
  in.scalars[2] = std::numeric_limits<float>::quiet_NaN(); // point (2,0,0)
  BuildReport rep;
  Grid g = buildStructuredGrid(std::move(in), rep);
  EXPECT_EQ(rep.invalidPoints, 1u);
  EXPECT_EQ(rep.blankedCells, 1u);
  // The remaining cell (i = 0) is a closed box: 6 quads, 12 triangles.
  std::size_t count = 0;
  Face f;
  for (std::size_t id = 0; id < g.faces->size(); ++id)
    if (g.faces->face(id, f))
    {
      ++count;
      EXPECT_TRUE(f.cellPos == 0 || f.cellNeg == 0);
      EXPECT_TRUE(f.cellPos < 0 || f.cellNeg < 0);
    }
  EXPECT_EQ(count, 12u);
}

TEST(StructuredGridBuilder, QuadsSplitThroughTheLowestIdCorner)
{
  Grid g = slvtest::boxGrid({ 0, 0, 0 }, { 1, 1, 1 }, 2);
  Face f;
  for (std::size_t id = 0; id < g.faces->size(); ++id)
  {
    ASSERT_TRUE(g.faces->face(id, f));
    const std::uint32_t lowest = std::min({ f.v[0], f.v[1], f.v[2] });
    EXPECT_EQ(f.v[0], lowest);
  }
}

TEST(StructuredGridBuilder, SaysWhatTheBlockLimitIs)
{
  // 2000 x 2000 x 1100 points: past 2^32 - 2. Refused before any array is
  // read (none is given), with the limit in the message.
  StructuredInput in;
  in.dims = { 2000, 2000, 1100 };
  BuildReport rep;
  Grid g = buildStructuredGrid(std::move(in), rep);
  EXPECT_NE(rep.error.find("exceed a block's limit of 2^32 - 2 points"), std::string::npos)
    << rep.error;
  EXPECT_EQ(g.faces->size(), 0u);
}
