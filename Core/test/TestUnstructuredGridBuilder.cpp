#include "CoreTestUtil.h"

#include <gtest/gtest.h>

#include <map>

using namespace slv;

namespace
{
UnstructuredInput unitCubePoints()
{
  UnstructuredInput in;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
      {
        in.points.push_back({ double(i), double(j), double(k) });
        in.scalars.push_back(float(i + j + k));
      }
  in.offsets.push_back(0);
  return in;
}
void addCell(UnstructuredInput& in, CellShape s, std::initializer_list<std::int64_t> ids)
{
  in.shapes.push_back(s);
  in.connectivity.insert(in.connectivity.end(), ids);
  in.offsets.push_back(static_cast<std::int64_t>(in.connectivity.size()));
}
// Counts boundary / interior triangles and checks each points away from cellNeg's centroid.
std::pair<int, int> countFaces(const Grid& g)
{
  int nb = 0, ni = 0;
  const auto& faces = static_cast<const ExplicitFaceSet&>(*g.faces).faces();
  for (const Face& f : faces)
  {
    const Vec3 &a = g.points[f.v[0]], &b = g.points[f.v[1]], &c = g.points[f.v[2]];
    const Vec3 n = cross(b - a, c - a);
    const Vec3 m = (1.0 / 3) * (a + b + c);
    EXPECT_GT(dot(n, m - Vec3{ 0.5, 0.5, 0.5 }) * (f.cellPos < 0 ? 1 : 0), -1e-15);
    (f.cellPos < 0 ? nb : ni)++;
  }
  return { nb, ni };
}
} // namespace

TEST(UnstructuredGridBuilder, HexahedronAndVoxelGiveTwelveBoundaryTriangles)
{
  UnstructuredInput hex = unitCubePoints();
  addCell(hex, CellShape::Hexahedron, { 0, 1, 3, 2, 4, 5, 7, 6 });
  BuildReport r1;
  EXPECT_EQ(countFaces(buildUnstructuredGrid(std::move(hex), r1)), std::make_pair(12, 0));
  UnstructuredInput vox = unitCubePoints();
  addCell(vox, CellShape::Voxel, { 0, 1, 2, 3, 4, 5, 6, 7 });
  BuildReport r2;
  EXPECT_EQ(countFaces(buildUnstructuredGrid(std::move(vox), r2)), std::make_pair(12, 0));
}

TEST(UnstructuredGridBuilder, FiveTetCubeSharesInnerFacesOnce)
{
  UnstructuredInput in = unitCubePoints();
  // The classic 5-tetra split of a cube; some inverted on purpose (orientation
  // is geometric, so VTK's ordering does not matter).
  addCell(in, CellShape::Tetra, { 0, 1, 2, 4 });
  addCell(in, CellShape::Tetra, { 1, 3, 2, 7 });
  addCell(in, CellShape::Tetra, { 1, 4, 5, 7 });
  addCell(in, CellShape::Tetra, { 2, 6, 4, 7 });
  addCell(in, CellShape::Tetra, { 1, 2, 7, 4 }); // inverted
  BuildReport rep;
  Grid g = buildUnstructuredGrid(std::move(in), rep);
  EXPECT_EQ(rep.degenerateCells, 0u);
  EXPECT_EQ(countFaces(g), std::make_pair(12, 4));
}

TEST(UnstructuredGridBuilder, SkipsUnsupportedDegenerateAndHiddenCells)
{
  UnstructuredInput in = unitCubePoints();
  addCell(in, CellShape::Tetra, { 0, 1, 2, 4 });
  addCell(in, CellShape::Unsupported, { 0, 1, 2 });
  addCell(in, CellShape::Tetra, { 0, 1, 1, 4 });   // degenerate: repeated point
  addCell(in, CellShape::Hexahedron, { 0, 1, 2 }); // wrong point count
  addCell(in, CellShape::Tetra, { 7, 6, 5, 3 });
  in.cellVisible = { 1, 1, 1, 1, 0 };
  BuildReport rep;
  Grid g = buildUnstructuredGrid(std::move(in), rep);
  EXPECT_EQ(rep.unsupportedCells, 2u);
  EXPECT_EQ(rep.degenerateCells, 1u);
  EXPECT_EQ(rep.blankedCells, 1u);
  EXPECT_EQ(g.faces->size(), 4u);
}

TEST(UnstructuredGridBuilder, CountsPointIdsOutOfRangeApartFromBlanking)
{
  UnstructuredInput in = unitCubePoints();
  addCell(in, CellShape::Tetra, { 0, 1, 2, 4 });
  addCell(in, CellShape::Tetra, { 0, 1, 2, 8 });  // one past the last point
  addCell(in, CellShape::Tetra, { -1, 1, 2, 4 }); // negative
  BuildReport rep;
  Grid g = buildUnstructuredGrid(std::move(in), rep);
  EXPECT_EQ(rep.badConnectivityCells, 2u);
  EXPECT_EQ(rep.blankedCells, 0u) << "corrupt ids are not blanking";
  EXPECT_EQ(g.faces->size(), 4u);
}
