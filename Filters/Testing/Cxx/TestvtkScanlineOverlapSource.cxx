// Tests of vtkScanlineOverlapSource, the `--demo overlap` scene. No render
// window: runs without an X server.
#include "vtkScanlineOverlapSource.h"

#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkStructuredGrid.h"

#include <gtest/gtest.h>
#include <map>
#include <vtkCellArray.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkMultiBlockDataSet> Make(int mode, int resolution)
{
  vtkNew<vtkScanlineOverlapSource> source;
  source->SetMode(mode);
  source->SetResolution(resolution);
  source->Update();
  vtkSmartPointer<vtkMultiBlockDataSet> out = source->GetOutput();
  return out;
}

vtkStructuredGrid* Block(vtkMultiBlockDataSet* mb, unsigned int i)
{
  return vtkStructuredGrid::SafeDownCast(mb->GetBlock(i));
}

// Point (i,j,k) of an n^3 grid.
std::array<double, 3> At(vtkStructuredGrid* g, int i, int j, int k)
{
  int dims[3];
  g->GetDimensions(dims);
  std::array<double, 3> p;
  g->GetPoint(
    i + static_cast<vtkIdType>(dims[0]) * (j + static_cast<vtkIdType>(dims[1]) * k), p.data());
  return p;
}

bool Intersect(const double a[6], const double b[6], double minWidth)
{
  for (int d = 0; d < 3; ++d)
  {
    const double lo = std::max(a[2 * d], b[2 * d]);
    const double hi = std::min(a[2 * d + 1], b[2 * d + 1]);
    if (hi - lo < minWidth)
    {
      return false;
    }
  }
  return true;
}
}

TEST(vtkScanlineOverlapSource, Defaults)
{
  vtkNew<vtkScanlineOverlapSource> source;
  EXPECT_EQ(source->GetMode(), vtkScanlineOverlapSource::OVERLAP);
  EXPECT_EQ(source->GetResolution(), 17);
  EXPECT_EQ(source->GetNumberOfInputPorts(), 0);
  EXPECT_EQ(source->GetNumberOfGrids(), 3);
  source->SetModeToSingle();
  EXPECT_EQ(source->GetNumberOfGrids(), 1);

  std::ostringstream os;
  source->Print(os);
  EXPECT_NE(os.str().find("Resolution: 17"), std::string::npos);
  EXPECT_NE(os.str().find("Mode: SINGLE"), std::string::npos);
}

TEST(vtkScanlineOverlapSource, BlockCountNamesAndDimensions)
{
  auto mb = Make(vtkScanlineOverlapSource::OVERLAP, 17);
  ASSERT_EQ(mb->GetNumberOfBlocks(), 3u);
  for (unsigned int b = 0; b < 3; ++b)
  {
    vtkStructuredGrid* g = Block(mb, b);
    ASSERT_NE(g, nullptr) << "block " << b;
    int dims[3];
    g->GetDimensions(dims);
    EXPECT_EQ(dims[0], 17);
    EXPECT_EQ(dims[1], 17);
    EXPECT_EQ(dims[2], 17);
    EXPECT_EQ(g->GetNumberOfPoints(), 17 * 17 * 17);
    EXPECT_EQ(g->GetNumberOfCells(), 16 * 16 * 16);
    ASSERT_TRUE(mb->HasMetaData(b));
    const char* name = mb->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
    ASSERT_NE(name, nullptr);
    EXPECT_EQ(std::string(name), "grid " + std::to_string(b));
  }

  auto single = Make(vtkScanlineOverlapSource::SINGLE, 9);
  ASSERT_EQ(single->GetNumberOfBlocks(), 1u);
  ASSERT_NE(Block(single, 0), nullptr);
  EXPECT_EQ(Block(single, 0)->GetNumberOfPoints(), 9 * 9 * 9);
  EXPECT_STREQ(single->GetMetaData(0u)->Get(vtkCompositeDataSet::NAME()), "grid 0");
}

// The field against the formula the class documents, written out here (not
// EvaluateField: a test of the class against itself could not fail), at the
// points for Field and at the mean of each cell's corners for CellField.
TEST(vtkScanlineOverlapSource, FieldEqualsAnalyticField)
{
  const auto formula = [](const double p[3])
  {
    const double a =
      (p[0] + 0.35) * (p[0] + 0.35) + (p[1] + 0.2) * (p[1] + 0.2) + (p[2] - 0.1) * (p[2] - 0.1);
    const double b =
      (p[0] - 0.4) * (p[0] - 0.4) + (p[1] - 0.3) * (p[1] - 0.3) + (p[2] + 0.25) * (p[2] + 0.25);
    return std::exp(-3 * a) + 0.8 * std::exp(-5 * b) +
           0.1 * std::sin(2 * p[0] + p[1]) * std::cos(1.5 * p[2]);
  };
  for (int mode : { 0, 1 })
  {
    auto mb = Make(mode, 13);
    for (unsigned int b = 0; b < mb->GetNumberOfBlocks(); ++b)
    {
      vtkStructuredGrid* g = Block(mb, b);
      vtkDataArray* field = g->GetPointData()->GetArray("Field");
      ASSERT_NE(field, nullptr);
      EXPECT_EQ(field->GetDataType(), VTK_FLOAT);
      EXPECT_EQ(field->GetNumberOfComponents(), 1);
      EXPECT_EQ(field->GetNumberOfTuples(), g->GetNumberOfPoints());
      EXPECT_EQ(g->GetPointData()->GetScalars(), field) << "Field is the active scalars";
      double maxErr = 0, maxEval = 0;
      for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i)
      {
        double p[3];
        g->GetPoint(i, p);
        maxErr = std::max(maxErr, std::abs(field->GetTuple1(i) - formula(p)));
        maxEval =
          std::max(maxEval, std::abs(vtkScanlineOverlapSource::EvaluateField(p) - formula(p)));
      }
      EXPECT_LT(maxErr, 1e-6) << "mode " << mode << " block " << b << ": float storage only";
      EXPECT_LT(maxEval, 1e-12) << "EvaluateField is the documented formula";

      vtkDataArray* cellField = g->GetCellData()->GetArray("CellField");
      ASSERT_NE(cellField, nullptr);
      ASSERT_EQ(cellField->GetNumberOfTuples(), g->GetNumberOfCells());
      double cellErr = 0;
      vtkNew<vtkIdList> ids;
      for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c)
      {
        g->GetCellPoints(c, ids);
        double m[3] = { 0, 0, 0 };
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
        {
          double p[3];
          g->GetPoint(ids->GetId(k), p);
          for (int a = 0; a < 3; ++a)
            m[a] += p[a] / ids->GetNumberOfIds();
        }
        cellErr = std::max(cellErr, std::abs(cellField->GetTuple1(c) - formula(m)));
      }
      EXPECT_LT(cellErr, 1e-5) << "mode " << mode << " block " << b;
    }
  }
  // The field is smooth and not constant.
  const double c[3] = { -0.35, -0.2, 0.1 };
  const double corner[3] = { 1, 1, 1 };
  EXPECT_GT(vtkScanlineOverlapSource::EvaluateField(c), 0.9);
  EXPECT_LT(vtkScanlineOverlapSource::EvaluateField(corner), 0.3);
}

TEST(vtkScanlineOverlapSource, UnionBoundsIsTheBox)
{
  for (int mode : { 0, 1 })
  {
    auto mb = Make(mode, 17);
    double u[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
      VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    for (unsigned int b = 0; b < mb->GetNumberOfBlocks(); ++b)
    {
      double bb[6];
      Block(mb, b)->GetBounds(bb);
      for (int d = 0; d < 3; ++d)
      {
        u[2 * d] = std::min(u[2 * d], bb[2 * d]);
        u[2 * d + 1] = std::max(u[2 * d + 1], bb[2 * d + 1]);
        EXPECT_GE(bb[2 * d], -1.0);
        EXPECT_LE(bb[2 * d + 1], 1.0);
      }
    }
    for (int d = 0; d < 3; ++d)
    {
      EXPECT_EQ(u[2 * d], -1.0) << "mode " << mode;
      EXPECT_EQ(u[2 * d + 1], 1.0) << "mode " << mode;
    }
  }
}

TEST(vtkScanlineOverlapSource, GridsOverlap)
{
  auto mb = Make(vtkScanlineOverlapSource::OVERLAP, 17);
  double b0[6], b1[6], b2[6];
  Block(mb, 0)->GetBounds(b0);
  Block(mb, 1)->GetBounds(b1);
  Block(mb, 2)->GetBounds(b2);
  EXPECT_TRUE(Intersect(b0, b1, 0.4));
  EXPECT_TRUE(Intersect(b0, b2, 0.4));
  EXPECT_TRUE(Intersect(b1, b2, 0.4));
  // Grid 2 lies strictly inside the box.
  for (int d = 0; d < 3; ++d)
  {
    EXPECT_GT(b2[2 * d], -0.95);
    EXPECT_LT(b2[2 * d + 1], 0.95);
  }
}

// Every sample point of the box lies in some grid, and the grids share a
// good part of the volume (cell containment, not just bounds).
TEST(vtkScanlineOverlapSource, GridsCoverTheBoxAndOverlapInVolume)
{
  auto mb = Make(vtkScanlineOverlapSource::OVERLAP, 9);
  std::vector<vtkSmartPointer<vtkStaticCellLocator>> locators;
  for (unsigned int b = 0; b < 3; ++b)
  {
    auto loc = vtkSmartPointer<vtkStaticCellLocator>::New();
    loc->SetDataSet(Block(mb, b));
    loc->BuildLocator();
    locators.push_back(loc);
  }
  vtkNew<vtkGenericCell> cell;
  double pcoords[3], weights[8];
  const int m = 11;
  int uncovered = 0, multiply = 0, in2 = 0, total = 0;
  for (int k = 0; k < m; ++k)
  {
    for (int j = 0; j < m; ++j)
    {
      for (int i = 0; i < m; ++i)
      {
        double x[3] = { -0.98 + 1.96 * i / (m - 1), -0.98 + 1.96 * j / (m - 1),
          -0.98 + 1.96 * k / (m - 1) };
        int covering = 0;
        for (int b = 0; b < 3; ++b)
        {
          if (locators[b]->FindCell(x, 1e-9, cell, pcoords, weights) >= 0)
          {
            ++covering;
            in2 += (b == 2);
          }
        }
        ++total;
        uncovered += (covering == 0);
        multiply += (covering >= 2);
      }
    }
  }
  EXPECT_EQ(uncovered, 0);
  EXPECT_GT(multiply, total / 5) << "grids should overlap substantially";
  EXPECT_GT(in2, 0);
}

TEST(vtkScanlineOverlapSource, BoxFacesArePlanarAndInteriorIsCurved)
{
  const int n = 17;
  auto mb = Make(vtkScanlineOverlapSource::OVERLAP, n);
  vtkStructuredGrid* g0 = Block(mb, 0);
  vtkStructuredGrid* g1 = Block(mb, 1);
  double innerMin0 = 1e9, innerMax0 = -1e9;
  for (int a = 0; a < n; ++a)
  {
    for (int c = 0; c < n; ++c)
    {
      // Grid 0: face i = 0 on x = -1; grid 1: face i = n-1 on x = 1.
      auto p = At(g0, 0, a, c);
      EXPECT_EQ(p[0], -1.0);
      p = At(g1, n - 1, a, c);
      EXPECT_EQ(p[0], 1.0);
      // Faces j = 0, n-1 on y = -1, 1 and k = 0, n-1 on z = -1, 1 for both.
      for (vtkStructuredGrid* g : { g0, g1 })
      {
        EXPECT_EQ(At(g, a, 0, c)[1], -1.0);
        EXPECT_EQ(At(g, a, n - 1, c)[1], 1.0);
        EXPECT_EQ(At(g, a, c, 0)[2], -1.0);
        EXPECT_EQ(At(g, a, c, n - 1)[2], 1.0);
      }
      const double xInner = At(g0, n - 1, a, c)[0];
      innerMin0 = std::min(innerMin0, xInner);
      innerMax0 = std::max(innerMax0, xInner);
    }
  }
  // The inner boundary of grid 0 (parameter plane x = 0.35) is warped.
  EXPECT_GT(innerMax0 - innerMin0, 0.05);

  // Interior points deviate from the regular lattice: genuinely curvilinear.
  double maxDev = 0;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const auto p = At(g1, i, j, k);
        const double q[3] = { -0.35 + 1.35 * i / (n - 1.0), -1 + 2.0 * j / (n - 1.0),
          -1 + 2.0 * k / (n - 1.0) };
        maxDev = std::max(maxDev, std::sqrt(vtkMath::Distance2BetweenPoints(p.data(), q)));
      }
    }
  }
  EXPECT_GT(maxDev, 0.05);
}

// All cells are right-handed and non-degenerate: the forward-difference
// Jacobian at every lattice corner has a positive determinant.
TEST(vtkScanlineOverlapSource, CellsAreValid)
{
  for (int n : { 2, 5, 33 })
  {
    for (int mode : { 0, 1 })
    {
      auto mb = Make(mode, n);
      for (unsigned int b = 0; b < mb->GetNumberOfBlocks(); ++b)
      {
        vtkStructuredGrid* g = Block(mb, b);
        double minDet = VTK_DOUBLE_MAX;
        for (int k = 0; k < n - 1; ++k)
        {
          for (int j = 0; j < n - 1; ++j)
          {
            for (int i = 0; i < n - 1; ++i)
            {
              const auto p = At(g, i, j, k);
              const auto pi = At(g, i + 1, j, k);
              const auto pj = At(g, i, j + 1, k);
              const auto pk = At(g, i, j, k + 1);
              double e[3][3];
              for (int d = 0; d < 3; ++d)
              {
                e[0][d] = pi[d] - p[d];
                e[1][d] = pj[d] - p[d];
                e[2][d] = pk[d] - p[d];
              }
              minDet = std::min(minDet, vtkMath::Determinant3x3(e[0], e[1], e[2]));
            }
          }
        }
        EXPECT_GT(minDet, 0.0) << "n " << n << " mode " << mode << " block " << b;
      }
    }
  }
}

TEST(vtkScanlineOverlapSource, ClampsResolutionAndMode)
{
  vtkNew<vtkScanlineOverlapSource> source;
  source->SetResolution(1);
  EXPECT_EQ(source->GetResolution(), 2);
  source->SetResolution(-5);
  EXPECT_EQ(source->GetResolution(), 2);
  source->SetResolution(1000);
  EXPECT_EQ(source->GetResolution(), 257);
  source->SetResolution(257);
  EXPECT_EQ(source->GetResolution(), 257);
  source->SetMode(7);
  EXPECT_EQ(source->GetMode(), vtkScanlineOverlapSource::SINGLE);
  source->SetMode(-1);
  EXPECT_EQ(source->GetMode(), vtkScanlineOverlapSource::OVERLAP);

  source->SetResolution(0);
  source->Update();
  vtkMultiBlockDataSet* mb = source->GetOutput();
  ASSERT_EQ(mb->GetNumberOfBlocks(), 3u);
  EXPECT_EQ(Block(mb, 0)->GetNumberOfPoints(), 8);
  EXPECT_EQ(Block(mb, 0)->GetNumberOfCells(), 1);
}

TEST(vtkScanlineOverlapSource, ModeChangeReexecutes)
{
  vtkNew<vtkScanlineOverlapSource> source;
  source->SetResolution(5);
  source->Update();
  EXPECT_EQ(source->GetOutput()->GetNumberOfBlocks(), 3u);
  source->SetModeToSingle();
  source->Update();
  EXPECT_EQ(source->GetOutput()->GetNumberOfBlocks(), 1u);
  source->SetResolution(6);
  source->Update();
  EXPECT_EQ(Block(source->GetOutput(), 0)->GetNumberOfPoints(), 216);
}

// EmbeddedSurface adds a closed translucent sphere after the grids: radius
// 0.3 around c1 (double points), outward unit normals, RGBA colours with alpha 128, and the
// grids unchanged.
TEST(vtkScanlineOverlapSource, EmbeddedSurfaceIsATranslucentSphereAfterTheGrids)
{
  vtkNew<vtkScanlineOverlapSource> src;
  src->SetResolution(5);
  src->Update();
  const unsigned int grids = src->GetOutput()->GetNumberOfBlocks();
  EXPECT_EQ(grids, 3u);
  EXPECT_FALSE(src->GetEmbeddedSurface());
  src->EmbeddedSurfaceOn();
  src->Update();
  vtkMultiBlockDataSet* mb = src->GetOutput();
  ASSERT_EQ(mb->GetNumberOfBlocks(), grids + 1);
  EXPECT_STREQ(mb->GetMetaData(grids)->Get(vtkCompositeDataSet::NAME()), "surface");
  auto* pd = vtkPolyData::SafeDownCast(mb->GetBlock(grids));
  ASSERT_NE(pd, nullptr);
  EXPECT_GT(pd->GetNumberOfPolys(), 1000);
  vtkDataArray* n = pd->GetPointData()->GetNormals();
  auto* c = vtkUnsignedCharArray::SafeDownCast(pd->GetPointData()->GetScalars());
  ASSERT_TRUE(n && c);
  EXPECT_EQ(c->GetNumberOfComponents(), 4);
  const double c1[3] = { -0.35, -0.2, 0.1 };
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double p[3], v[3];
    pd->GetPoint(i, p);
    n->GetTuple(i, v);
    const double d[3] = { p[0] - c1[0], p[1] - c1[1], p[2] - c1[2] };
    ASSERT_NEAR(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), 0.3, 1e-12);
    for (int k = 0; k < 3; ++k)
      ASSERT_NEAR(v[k], d[k] / 0.3, 1e-7); // float normals
    ASSERT_EQ(c->GetValue(4 * i + 3), 128);
  }
  // Every edge shared by two triangles: closed.
  std::map<std::pair<vtkIdType, vtkIdType>, int> edges;
  vtkIdType npts;
  const vtkIdType* ids;
  vtkCellArray* polys = pd->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
    for (int k = 0; k < 3; ++k)
      ++edges[std::minmax(ids[k], ids[(k + 1) % 3])];
  for (const auto& e : edges)
    ASSERT_EQ(e.second, 2);
}
