// Tests of vtkScanlineShuttleSource, the `--demo shuttle` benchmark scene
// (Tarantino 1996, Table 4.1). No render window: runs without an X server.
#include "vtkScanlineShuttleSource.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkStructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace
{
// Table 4.1 of the thesis, written out independently of the source.
const int Table41[9][3] = {
  { 88, 39, 60 },
  { 92, 57, 28 },
  { 98, 77, 48 },
  { 24, 33, 23 },
  { 33, 33, 22 },
  { 25, 40, 21 },
  { 75, 37, 33 },
  { 14, 25, 30 },
  { 53, 23, 50 },
};

// The density the class documents, written out here from its definition
// (not EvaluateField: a test of the class against itself could not fail).
// Design coordinates: p_out = (p_design - (0.085, 0, 0)) / 0.915.
double Sq(double x)
{
  return x * x;
}
double Smooth(double t)
{
  t = std::min(std::max(t, 0.0), 1.0);
  return t * t * (3 - 2 * t);
}
double Logistic(double x)
{
  return 1 / (1 + std::exp(-x));
}
double SoftMax0(double x, double w) // smooth max(x, 0)
{
  return x > 0 ? x + w * std::log1p(std::exp(-x / w)) : w * std::log1p(std::exp(x / w));
}
// Distance-like measure to a body of revolution about an x-parallel axis
// through (y0, z0), z stretched by zs, from its tip xTip to the cut xEnd.
template<typename R>
double Body(
  double x, double y, double z, double y0, double z0, double zs, double xTip, double xEnd, R radius)
{
  const double q = std::hypot(y - y0, (z - z0) / zs);
  if (x < xTip)
    return std::hypot(x - xTip, q);
  if (x <= xEnd)
    return std::max(q - radius(x), x - xEnd);
  const double re = radius(xEnd);
  return q <= re ? x - xEnd : std::hypot(x - xEnd, q - re);
}
double ShuttleDensity(const double out[3])
{
  const double x = out[0] * 0.915 + 0.085, y = out[1] * 0.915, z = out[2] * 0.915;
  const auto fuselage = [](double s)
  {
    if (s <= -0.72)
      return 0.0;
    if (s < -0.48) // ellipsoidal nose, 0.24 long
      return 0.095 * std::sqrt(std::max(0.0, 1 - Sq((-0.48 - s) / 0.24)));
    if (s <= 0.22)
      return 0.095;
    return 0.095 - (0.095 - 0.62 * 0.095) * Smooth((s - 0.22) / (0.46 - 0.22)); // boat tail
  };
  const auto pod = [](double s)
  {
    if (s <= 0.16)
      return 0.0;
    return s < 0.22 ? 0.032 * std::sqrt(std::max(0.0, 1 - Sq((0.22 - s) / 0.06))) : 0.032;
  };
  const double solid = std::min({ Body(x, y, z, 0, 0, 1.1, -0.72, 0.42, fuselage),
    Body(x, y, z, 0.078, 0.095, 1, 0.16, 0.44, pod),
    Body(x, y, z, -0.078, 0.095, 1, 0.16, 0.44, pod) });
  const double mask = Smooth((solid + 0.004) / 0.012);
  const double body = std::exp(-SoftMax0(solid, 0.003) / 0.03);

  const double r = std::hypot(y, z);
  const double d = (x - (-0.77) - r * r / 0.1) / std::sqrt(1 + Sq(r / 0.05));
  const double shell = std::exp(-Sq(d / 0.018)) / (1 + Sq(r / 0.15));
  const double shock = Logistic(d / 0.006) * std::exp(-Sq(d / 0.35)) / (1 + Sq(r / 0.25));

  const double a = std::sqrt(y * y + 0.02 * 0.02);
  const double le = -0.10 + 1.18 * (a - 0.095), te = 0.42 - 0.03 * a / 0.40;
  const double chord = std::min(std::max((x - le) / (te - le), 0.0), 1.0);
  const double meanZ = -0.045 + 0.06 * (a - 0.095) + 0.008 * std::sin(vtkMath::Pi() * chord);
  const double wing = Logistic((x - le) / 0.006) * Logistic((te - x) / 0.006) *
                      Logistic((0.40 - a) / 0.006) * std::exp(-Sq((z - meanZ) / 0.025));
  const double finLe = 0.12 + 0.80 * (z - 0.10), finTe = 0.44 - 0.04 * (z - 0.10) / 0.28;
  const double fin = Logistic((x - finLe) / 0.006) * Logistic((finTe - x) / 0.006) *
                     Logistic((0.38 - z) / 0.006) * Logistic((z - 0.08) / 0.006) *
                     std::exp(-Sq(y / 0.025));
  const double flap = Logistic((x - 0.40) / 0.006) * Logistic((0.51 - x) / 0.006) *
                      Logistic((0.085 - a) / 0.006) * std::exp(-Sq((z + 0.092) / 0.015));

  const double behind = SoftMax0(x - 0.42, 0.01);
  const double wake =
    Logistic((x - 0.42) / 0.015) *
    std::exp(-(y * y + Sq(z - (0.02 - 0.05 * behind))) / Sq(0.07 + 0.18 * behind)) *
    (0.5 + 0.5 * std::exp(-behind / 0.5));
  const double pastExit = SoftMax0(x - 0.45, 0.01);
  const double width = 0.018 + 0.05 * pastExit;
  const double plumes = (std::exp(-(Sq(y) + Sq(z - 0.06)) / Sq(width)) +
                          std::exp(-(Sq(y - 0.045) + Sq(z + 0.005)) / Sq(width)) +
                          std::exp(-(Sq(y + 0.045) + Sq(z + 0.005)) / Sq(width))) *
                        Logistic((x - 0.45) / 0.008) * std::exp(-pastExit / 0.45);

  const double sum = 0.05 + 0.45 * shell + 0.04 * shock + 0.60 * body + 0.60 * (wing + fin + flap) +
                     0.25 * wake + 0.40 * plumes;
  return mask * (1 - std::exp(-1.5 * sum));
}

vtkSmartPointer<vtkMultiBlockDataSet> Make(double scale)
{
  vtkNew<vtkScanlineShuttleSource> source;
  source->SetScale(scale);
  source->Update();
  vtkSmartPointer<vtkMultiBlockDataSet> out = source->GetOutput();
  return out;
}

vtkStructuredGrid* Block(vtkMultiBlockDataSet* mb, unsigned int i)
{
  return vtkStructuredGrid::SafeDownCast(mb->GetBlock(i));
}

using Vec = std::array<double, 3>;

// Point (i,j,k) of a structured grid.
Vec At(vtkStructuredGrid* g, const int dims[3], int i, int j, int k)
{
  Vec p;
  g->GetPoint(
    i + static_cast<vtkIdType>(dims[0]) * (j + static_cast<vtkIdType>(dims[1]) * k), p.data());
  return p;
}

// Jacobian determinant of the trilinear map of the hexahedron c (corners
// in (i,j,k) lexicographic order, i fastest) at local coordinates r, s, t.
double TrilinearJacobian(const Vec c[8], double r, double s, double t)
{
  double d[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } }; // d[param][coord]
  for (int n = 0; n < 8; ++n)
  {
    const int a = n & 1, b = (n >> 1) & 1, e = (n >> 2) & 1;
    const double wr = a ? r : 1 - r, ws = b ? s : 1 - s, wt = e ? t : 1 - t;
    const double sr = a ? 1 : -1, ss = b ? 1 : -1, st = e ? 1 : -1;
    for (int x = 0; x < 3; ++x)
    {
      d[0][x] += sr * ws * wt * c[n][x];
      d[1][x] += wr * ss * wt * c[n][x];
      d[2][x] += wr * ws * st * c[n][x];
    }
  }
  return vtkMath::Determinant3x3(d[0], d[1], d[2]);
}

struct CellCheck
{
  vtkIdType cells = 0;
  vtkIdType badCorner = 0; ///< cells with a corner Jacobian <= 0
  vtkIdType badVolume = 0; ///< cells with a Gauss-point Jacobian or volume <= 0
  double minCornerJacobian = VTK_DOUBLE_MAX;
};

// Checks every cell: the Jacobian of the trilinear map at the 8 corners and
// at the 2x2x2 Gauss points (which also integrate the volume exactly).
CellCheck CheckCells(vtkStructuredGrid* g)
{
  int dims[3];
  g->GetDimensions(dims);
  CellCheck check;
  const double gp[2] = { 0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0) };
  for (int k = 0; k + 1 < dims[2]; ++k)
  {
    for (int j = 0; j + 1 < dims[1]; ++j)
    {
      for (int i = 0; i + 1 < dims[0]; ++i)
      {
        Vec c[8];
        for (int n = 0; n < 8; ++n)
        {
          c[n] = At(g, dims, i + (n & 1), j + ((n >> 1) & 1), k + ((n >> 2) & 1));
        }
        ++check.cells;
        double minCorner = VTK_DOUBLE_MAX;
        for (int n = 0; n < 8; ++n)
        {
          minCorner = std::min(minCorner, TrilinearJacobian(c, n & 1, (n >> 1) & 1, (n >> 2) & 1));
        }
        check.minCornerJacobian = std::min(check.minCornerJacobian, minCorner);
        check.badCorner += (minCorner <= 0);
        double volume = 0, minGauss = VTK_DOUBLE_MAX;
        for (int n = 0; n < 8; ++n)
        {
          const double jac = TrilinearJacobian(c, gp[n & 1], gp[(n >> 1) & 1], gp[(n >> 2) & 1]);
          minGauss = std::min(minGauss, jac);
          volume += jac / 8.0;
        }
        check.badVolume += (minGauss <= 0 || volume <= 0);
      }
    }
  }
  return check;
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

// Pairs of grids (0-based block indices) that must overlap in volume.
const std::vector<std::pair<int, int>> OverlappingPairs = {
  { 3, 0 }, // nose cap - fuselage
  { 6, 0 }, // cockpit sector - fuselage
  { 1, 0 }, // wing - fuselage
  { 4, 0 }, // fin - fuselage
  { 8, 0 }, // OMS box - fuselage
  { 7, 0 }, // body flap - fuselage
  { 4, 8 }, // fin - OMS box
  { 2, 0 }, // wake - fuselage
  { 2, 1 }, // wake - wing
  { 2, 4 }, // wake - fin
  { 5, 2 }, // engines - wake
  { 7, 2 }, // body flap - wake
  { 7, 1 }, // body flap - wing
  { 5, 0 }, // engines - fuselage
};
}

TEST(vtkScanlineShuttleSource, Defaults)
{
  vtkNew<vtkScanlineShuttleSource> source;
  EXPECT_EQ(source->GetScale(), 1.0);
  EXPECT_EQ(source->GetNumberOfInputPorts(), 0);
  EXPECT_EQ(vtkScanlineShuttleSource::NumberOfGrids, 9);
  for (int g = 0; g < 9; ++g)
  {
    int dims[3], thesis[3];
    source->GetGridDimensions(g, dims);
    vtkScanlineShuttleSource::GetThesisDimensions(g, thesis);
    for (int d = 0; d < 3; ++d)
    {
      EXPECT_EQ(dims[d], Table41[g][d]);
      EXPECT_EQ(thesis[d], Table41[g][d]);
    }
  }
  std::ostringstream os;
  source->Print(os);
  EXPECT_NE(os.str().find("Scale: 1"), std::string::npos);
}

TEST(vtkScanlineShuttleSource, ThesisDimensionsNamesAndPointCount)
{
  auto mb = Make(1.0);
  ASSERT_EQ(mb->GetNumberOfBlocks(), 9u);
  vtkIdType points = 0;
  for (unsigned int b = 0; b < 9; ++b)
  {
    vtkStructuredGrid* g = Block(mb, b);
    ASSERT_NE(g, nullptr) << "block " << b;
    int dims[3];
    g->GetDimensions(dims);
    EXPECT_EQ(dims[0], Table41[b][0]) << "grid " << b + 1;
    EXPECT_EQ(dims[1], Table41[b][1]) << "grid " << b + 1;
    EXPECT_EQ(dims[2], Table41[b][2]) << "grid " << b + 1;
    EXPECT_EQ(
      g->GetNumberOfCells(), static_cast<vtkIdType>(dims[0] - 1) * (dims[1] - 1) * (dims[2] - 1));
    points += g->GetNumberOfPoints();
    ASSERT_TRUE(mb->HasMetaData(b));
    const char* name = mb->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
    ASSERT_NE(name, nullptr);
    EXPECT_EQ(std::string(name), "grid " + std::to_string(b + 1));
  }
  EXPECT_EQ(points, 941159);
}

TEST(vtkScanlineShuttleSource, ScaleRoundsAndClamps)
{
  vtkNew<vtkScanlineShuttleSource> source;
  source->SetScale(0.0);
  EXPECT_EQ(source->GetScale(), 0.1);
  source->SetScale(100.0);
  EXPECT_EQ(source->GetScale(), 4.0);

  for (double scale : { 0.1, 0.37, 0.5 })
  {
    source->SetScale(scale);
    source->Update();
    vtkMultiBlockDataSet* mb = source->GetOutput();
    ASSERT_EQ(mb->GetNumberOfBlocks(), 9u);
    for (unsigned int b = 0; b < 9; ++b)
    {
      int dims[3];
      Block(mb, b)->GetDimensions(dims);
      for (int d = 0; d < 3; ++d)
      {
        const int expected = std::max(2, static_cast<int>(std::lround(Table41[b][d] * scale)));
        EXPECT_EQ(dims[d], expected) << "scale " << scale << " grid " << b + 1 << " axis " << d;
      }
    }
  }
  // Scale 0.1: 14 * 0.1 rounds to 1, raised to 2.
  source->SetScale(0.1);
  source->Update();
  int dims[3];
  Block(source->GetOutput(), 7)->GetDimensions(dims);
  EXPECT_EQ(dims[0], 2);
}

// Every cell of every grid is valid: the trilinear map's Jacobian is
// positive at the 8 corners and at the Gauss points, so its volume is
// positive and it does not fold. All cells, at several scales.
TEST(vtkScanlineShuttleSource, AllCellsHavePositiveVolume)
{
  for (double scale : { 0.1, 0.3, 1.0 })
  {
    auto mb = Make(scale);
    for (unsigned int b = 0; b < 9; ++b)
    {
      const CellCheck c = CheckCells(Block(mb, b));
      EXPECT_EQ(c.cells, Block(mb, b)->GetNumberOfCells());
      EXPECT_EQ(c.badCorner, 0) << "scale " << scale << " grid " << b + 1 << " min corner Jacobian "
                                << c.minCornerJacobian;
      EXPECT_EQ(c.badVolume, 0) << "scale " << scale << " grid " << b + 1;
    }
  }
}

// The grids are curvilinear: interior points are far from the trilinear
// interpolant of the block's own 8 corners (an affine or box grid would
// match it exactly).
TEST(vtkScanlineShuttleSource, GridsAreCurvilinear)
{
  auto mb = Make(0.5);
  for (unsigned int b = 0; b < 9; ++b)
  {
    vtkStructuredGrid* g = Block(mb, b);
    int dims[3];
    g->GetDimensions(dims);
    Vec c[8];
    for (int n = 0; n < 8; ++n)
    {
      c[n] = At(g, dims, (n & 1) ? dims[0] - 1 : 0, ((n >> 1) & 1) ? dims[1] - 1 : 0,
        ((n >> 2) & 1) ? dims[2] - 1 : 0);
    }
    double maxDev = 0;
    for (int k = 0; k < dims[2]; ++k)
    {
      for (int j = 0; j < dims[1]; ++j)
      {
        for (int i = 0; i < dims[0]; ++i)
        {
          const double r = i / (dims[0] - 1.0), s = j / (dims[1] - 1.0), t = k / (dims[2] - 1.0);
          double q[3] = { 0, 0, 0 };
          for (int n = 0; n < 8; ++n)
          {
            const double w =
              ((n & 1) ? r : 1 - r) * (((n >> 1) & 1) ? s : 1 - s) * (((n >> 2) & 1) ? t : 1 - t);
            for (int x = 0; x < 3; ++x)
            {
              q[x] += w * c[n][x];
            }
          }
          const Vec p = At(g, dims, i, j, k);
          maxDev = std::max(maxDev, std::sqrt(vtkMath::Distance2BetweenPoints(p.data(), q)));
        }
      }
    }
    EXPECT_GT(maxDev, 0.01) << "grid " << b + 1;
  }
}

TEST(vtkScanlineShuttleSource, SceneSpansAboutMinusOneToOne)
{
  auto mb = Make(1.0);
  double u[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX };
  for (unsigned int b = 0; b < 9; ++b)
  {
    double bb[6];
    Block(mb, b)->GetBounds(bb);
    for (int d = 0; d < 3; ++d)
    {
      u[2 * d] = std::min(u[2 * d], bb[2 * d]);
      u[2 * d + 1] = std::max(u[2 * d + 1], bb[2 * d + 1]);
    }
  }
  EXPECT_NEAR(u[0], -1.0, 0.05);
  EXPECT_NEAR(u[1], 1.0, 0.05);
  for (int d = 1; d < 3; ++d)
  {
    EXPECT_LT(u[2 * d + 1] - u[2 * d], u[1] - u[0]) << "x is the largest axis";
    EXPECT_GT(u[2 * d], -1.0);
    EXPECT_LT(u[2 * d + 1], 1.0);
  }
}

TEST(vtkScanlineShuttleSource, BoundingBoxesOverlap)
{
  auto mb = Make(0.5);
  for (const auto& pair : OverlappingPairs)
  {
    double a[6], b[6];
    Block(mb, pair.first)->GetBounds(a);
    Block(mb, pair.second)->GetBounds(b);
    EXPECT_TRUE(Intersect(a, b, 0.01)) << "grids " << pair.first + 1 << " and " << pair.second + 1;
  }
  // Not everything overlaps everything: the nose cap is far from the wake.
  double nose[6], wake[6];
  Block(mb, 3)->GetBounds(nose);
  Block(mb, 2)->GetBounds(wake);
  EXPECT_FALSE(Intersect(nose, wake, 0.0));
}

// The grids intersect in volume: points of one grid lie inside cells of
// another (found with a cell locator), as in an overset (Chimera) layout.
TEST(vtkScanlineShuttleSource, PointsOfOneGridLieInsideAnother)
{
  auto mb = Make(0.35);
  std::vector<vtkSmartPointer<vtkStaticCellLocator>> locators(9);
  auto locator = [&](int b)
  {
    if (!locators[b])
    {
      locators[b] = vtkSmartPointer<vtkStaticCellLocator>::New();
      locators[b]->SetDataSet(Block(mb, b));
      locators[b]->BuildLocator();
    }
    return locators[b].Get();
  };
  vtkNew<vtkGenericCell> cell;
  double pcoords[3], weights[8];
  for (const auto& pair : OverlappingPairs)
  {
    vtkStructuredGrid* a = Block(mb, pair.first);
    vtkStaticCellLocator* loc = locator(pair.second);
    vtkIdType inside = 0;
    for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
    {
      double x[3];
      a->GetPoint(i, x);
      inside += loc->FindCell(x, 1e-9, cell, pcoords, weights) >= 0;
    }
    EXPECT_GT(inside, 0) << "no point of grid " << pair.first + 1 << " inside grid "
                         << pair.second + 1;
    EXPECT_LT(inside, a->GetNumberOfPoints())
      << "grid " << pair.first + 1 << " lies wholly inside grid " << pair.second + 1;
  }
  // A FindCell on the structured grid itself agrees for one point of the
  // nose cap inside the fuselage grid.
  vtkStructuredGrid* fuselage = Block(mb, 0);
  vtkStructuredGrid* nose = Block(mb, 3);
  bool found = false;
  for (vtkIdType i = 0; i < nose->GetNumberOfPoints() && !found; ++i)
  {
    double x[3];
    nose->GetPoint(i, x);
    if (locator(0)->FindCell(x, 1e-9, cell, pcoords, weights) >= 0)
    {
      int sub = 0;
      const vtkIdType c = fuselage->FindCell(x, nullptr, cell, -1, 1e-9, sub, pcoords, weights);
      EXPECT_GE(c, 0);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

// Overlapping, not conforming: no point of one grid coincides exactly with a
// point of another (a grid's own periodic seam repeats its points).
TEST(vtkScanlineShuttleSource, NoPointsSharedBetweenGrids)
{
  auto mb = Make(1.0);
  struct Key
  {
    float x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct Hash
  {
    std::size_t operator()(const Key& k) const
    {
      std::uint32_t b[3];
      std::memcpy(b, &k, sizeof(b));
      return (static_cast<std::size_t>(b[0]) * 73856093u) ^
             (static_cast<std::size_t>(b[1]) * 19349663u) ^
             (static_cast<std::size_t>(b[2]) * 83492791u);
    }
  };
  std::unordered_map<Key, int, Hash> owner;
  owner.reserve(1000000);
  vtkIdType shared = 0;
  for (unsigned int b = 0; b < 9; ++b)
  {
    auto* pts = vtkFloatArray::SafeDownCast(Block(mb, b)->GetPoints()->GetData());
    ASSERT_NE(pts, nullptr) << "float points";
    for (vtkIdType i = 0; i < pts->GetNumberOfTuples(); ++i)
    {
      const float* p = pts->GetPointer(3 * i);
      const auto inserted = owner.emplace(Key{ p[0], p[1], p[2] }, static_cast<int>(b));
      shared += (!inserted.second && inserted.first->second != static_cast<int>(b));
    }
  }
  EXPECT_EQ(shared, 0);
}

// Every point's stored density against the formula written out above, at
// the stored (float) point: interior points and, counted apart, the
// points on each block's faces, edges and corners; the tolerance is the
// float storage (values below 1: half an ulp is 3e-8).
TEST(vtkScanlineShuttleSource, DensityEqualsAnalyticField)
{
  auto mb = Make(1.0);
  double lo = VTK_DOUBLE_MAX, hi = -VTK_DOUBLE_MAX, maxEval = 0;
  for (unsigned int b = 0; b < 9; ++b)
  {
    vtkStructuredGrid* g = Block(mb, b);
    vtkDataArray* density = g->GetPointData()->GetArray("Density");
    ASSERT_NE(density, nullptr);
    EXPECT_EQ(density->GetDataType(), VTK_FLOAT);
    EXPECT_EQ(density->GetNumberOfComponents(), 1);
    EXPECT_EQ(density->GetNumberOfTuples(), g->GetNumberOfPoints());
    EXPECT_EQ(g->GetPointData()->GetScalars(), density) << "Density is the active scalars";
    EXPECT_EQ(g->GetPointData()->GetNumberOfArrays(), 1);
    int dims[3];
    g->GetDimensions(dims);
    double maxErr[2] = { 0, 0 }; // interior, boundary
    vtkIdType boundary = 0, corners = 0, nonzero = 0;
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i)
        {
          const vtkIdType id = i + dims[0] * (j + static_cast<vtkIdType>(dims[1]) * k);
          const int onFaces = (i == 0 || i == dims[0] - 1) + (j == 0 || j == dims[1] - 1) +
                              (k == 0 || k == dims[2] - 1);
          double p[3];
          g->GetPoint(id, p);
          const double v = density->GetTuple1(id), f = ShuttleDensity(p);
          double& err = maxErr[onFaces > 0];
          err = std::max(err, std::abs(v - f));
          boundary += onFaces > 0;
          corners += onFaces == 3;
          nonzero += f > 1e-3;
          maxEval = std::max(maxEval, std::abs(vtkScanlineShuttleSource::EvaluateField(p) - f));
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
    EXPECT_LT(maxErr[0], 1e-7) << "grid " << b + 1 << ", interior points";
    EXPECT_LT(maxErr[1], 1e-7) << "grid " << b + 1 << ", boundary points";
    EXPECT_EQ(corners, 8) << "grid " << b + 1;
    EXPECT_GT(boundary, 0) << "grid " << b + 1;
    EXPECT_GT(nonzero, g->GetNumberOfPoints() / 2) << "grid " << b + 1 << ": mostly outside solids";
  }
  // The shape checks below use EvaluateField: it is the same formula.
  EXPECT_LT(maxEval, 1e-12);
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(lo, 0.02) << "about 0 inside the vehicle";
  EXPECT_LE(hi, 1.05);
  EXPECT_GT(hi, 0.8);
}

// Visible structure: a bow shock ahead of the nose, nothing inside the
// body, a wake behind it.
TEST(vtkScanlineShuttleSource, FieldHasShockBodyAndWake)
{
  auto f = [](double x, double y, double z)
  {
    const double p[3] = { x, y, z };
    return vtkScanlineShuttleSource::EvaluateField(p);
  };
  // Along the axis ahead of the nose: free stream, then a shock peak.
  EXPECT_GT(f(-1.0, 0, 0), 0.02);
  EXPECT_LT(f(-1.0, 0, 0), 0.15);
  double peak = 0, peakX = 0;
  for (double x = -1.0; x < -0.85; x += 0.001)
  {
    if (f(x, 0, 0) > peak)
    {
      peak = f(x, 0, 0);
      peakX = x;
    }
  }
  EXPECT_GT(peak, 0.6);
  EXPECT_GT(peakX, -0.97);
  EXPECT_LT(peakX, -0.9);
  // Inside the fuselage.
  EXPECT_LT(f(0.0, 0, 0), 1e-6);
  EXPECT_LT(f(-0.4, 0, 0), 1e-6);
  // The wake behind the base is denser on its axis than beside it.
  EXPECT_GT(f(0.6, 0, 0.0), f(0.6, 0.2, 0.0) + 0.1);
  // Smooth: nearby points have nearby values.
  EXPECT_NEAR(f(0.2, 0.3, 0.1), f(0.2 + 1e-6, 0.3, 0.1), 1e-3);
}

TEST(vtkScanlineShuttleSource, Deterministic)
{
  auto a = Make(1.0);
  auto b = Make(1.0);
  for (unsigned int i = 0; i < 9; ++i)
  {
    auto* pa = vtkFloatArray::SafeDownCast(Block(a, i)->GetPoints()->GetData());
    auto* pb = vtkFloatArray::SafeDownCast(Block(b, i)->GetPoints()->GetData());
    ASSERT_NE(pa, nullptr);
    ASSERT_NE(pb, nullptr);
    ASSERT_EQ(pa->GetNumberOfValues(), pb->GetNumberOfValues());
    EXPECT_EQ(std::memcmp(pa->GetPointer(0), pb->GetPointer(0),
                sizeof(float) * static_cast<std::size_t>(pa->GetNumberOfValues())),
      0)
      << "grid " << i + 1;
    auto* da = vtkFloatArray::SafeDownCast(Block(a, i)->GetPointData()->GetArray("Density"));
    auto* db = vtkFloatArray::SafeDownCast(Block(b, i)->GetPointData()->GetArray("Density"));
    ASSERT_NE(da, nullptr);
    ASSERT_NE(db, nullptr);
    EXPECT_EQ(std::memcmp(da->GetPointer(0), db->GetPointer(0),
                sizeof(float) * static_cast<std::size_t>(da->GetNumberOfValues())),
      0)
      << "grid " << i + 1;
  }
}

TEST(vtkScanlineShuttleSource, ScaleChangeReexecutes)
{
  vtkNew<vtkScanlineShuttleSource> source;
  source->SetScale(0.2);
  source->Update();
  const vtkIdType small = Block(source->GetOutput(), 0)->GetNumberOfPoints();
  source->SetScale(0.4);
  source->Update();
  EXPECT_GT(Block(source->GetOutput(), 0)->GetNumberOfPoints(), small);
}
