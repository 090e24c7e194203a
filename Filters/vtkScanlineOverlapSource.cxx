#include "vtkScanlineOverlapSource.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <string>

vtkStandardNewMacro(vtkScanlineOverlapSource);

namespace
{
// Amplitude of every warp; with it the warp's Lipschitz constant is < 0.8.
constexpr double WarpAmplitude = 0.1;

// Phases of the three warps (one per grid). Each warp is
//   d_x = A b sin(pi y + s0) cos(pi z / 2 + s1)
//   d_y = A b sin(pi z + s2) cos(pi x / 2 + s3)
//   d_z = A b sin(pi x + s4) cos(pi y / 2 + s5)
// with the bubble b = (1-x^2)(1-y^2)(1-z^2), zero on the box faces.
constexpr double WarpPhases[3][6] = {
  { 0.0, 0.0, 0.5, 0.3, 1.0, -0.2 },
  { 1.3, 0.4, -0.7, 0.1, 2.1, 0.5 },
  { 2.2, -0.3, 1.6, -0.4, -1.1, 0.2 },
};

/// A UV sphere with one point per pole, point normals and one RGBA colour.
vtkSmartPointer<vtkPolyData> Sphere(const double c[3], double r, int rings)
{
  const int segments = 2 * rings;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  normals->SetName("Normals");
  const auto add = [&](double nx, double ny, double nz)
  {
    pts->InsertNextPoint(c[0] + r * nx, c[1] + r * ny, c[2] + r * nz);
    normals->InsertNextTuple3(nx, ny, nz);
  };
  add(0, 0, 1);
  for (int j = 1; j < rings; ++j)
    for (int i = 0; i < segments; ++i)
    {
      const double th = vtkMath::Pi() * j / rings, ph = 2 * vtkMath::Pi() * i / segments;
      add(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    }
  add(0, 0, -1);
  const vtkIdType south = pts->GetNumberOfPoints() - 1;
  const auto id = [&](int i, int j) -> vtkIdType {
    return j == 0 ? 0 : j == rings ? south : 1 + vtkIdType(j - 1) * segments + i % segments;
  };
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i)
    {
      if (j > 0)
      {
        const vtkIdType t[3] = { id(i, j), id(i, j + 1), id(i + 1, j) };
        polys->InsertNextCell(3, t);
      }
      if (j + 1 < rings)
      {
        const vtkIdType t[3] = { id(i + 1, j), id(i, j + 1), id(i + 1, j + 1) };
        polys->InsertNextCell(3, t);
      }
    }
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("Colors");
  colours->SetNumberOfComponents(4);
  colours->SetNumberOfTuples(pts->GetNumberOfPoints());
  const unsigned char gold[4] = { 255, 200, 80, 128 };
  for (vtkIdType p = 0; p < colours->GetNumberOfTuples(); ++p)
    colours->SetTypedTuple(p, gold);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  pd->GetPointData()->SetNormals(normals);
  pd->GetPointData()->SetScalars(colours);
  return pd;
}

void Warp(int which, const double p[3], double out[3])
{
  const double pi = vtkMath::Pi();
  const double* s = WarpPhases[which];
  const double x = p[0], y = p[1], z = p[2];
  // Each factor is exactly 0 when its coordinate is exactly +-1.
  const double b = (1.0 - x * x) * (1.0 - y * y) * (1.0 - z * z);
  const double a = WarpAmplitude * b;
  out[0] = x + a * std::sin(pi * y + s[0]) * std::cos(0.5 * pi * z + s[1]);
  out[1] = y + a * std::sin(pi * z + s[2]) * std::cos(0.5 * pi * x + s[3]);
  out[2] = z + a * std::sin(pi * x + s[4]) * std::cos(0.5 * pi * y + s[5]);
}

// Rotation of grid 2: 30 degrees about z, then 25 degrees about x.
void RotateGrid2(const double q[3], double out[3])
{
  const double az = vtkMath::RadiansFromDegrees(30.0);
  const double ax = vtkMath::RadiansFromDegrees(25.0);
  const double x1 = std::cos(az) * q[0] - std::sin(az) * q[1];
  const double y1 = std::sin(az) * q[0] + std::cos(az) * q[1];
  const double z1 = q[2];
  out[0] = x1;
  out[1] = std::cos(ax) * y1 - std::sin(ax) * z1;
  out[2] = std::sin(ax) * y1 + std::cos(ax) * z1;
}

// t in [0,1] -> [lo,hi], exact at both ends.
inline double Lerp(double lo, double hi, double t)
{
  return lo * (1.0 - t) + hi * t;
}
}

//------------------------------------------------------------------------------
vtkScanlineOverlapSource::vtkScanlineOverlapSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
double vtkScanlineOverlapSource::EvaluateField(const double p[3])
{
  const double c1[3] = { -0.35, -0.2, 0.1 };
  const double c2[3] = { 0.4, 0.3, -0.25 };
  const double d1 = vtkMath::Distance2BetweenPoints(p, c1);
  const double d2 = vtkMath::Distance2BetweenPoints(p, c2);
  return std::exp(-3.0 * d1) + 0.8 * std::exp(-5.0 * d2) +
         0.1 * std::sin(2.0 * p[0] + p[1]) * std::cos(1.5 * p[2]);
}

//------------------------------------------------------------------------------
int vtkScanlineOverlapSource::GetNumberOfGrids() const
{
  return this->Mode == SINGLE ? 1 : 3;
}

//------------------------------------------------------------------------------
void vtkScanlineOverlapSource::MapGridPoint(int grid, const double q[3], double p[3])
{
  if (grid == 2)
  {
    double r[3];
    RotateGrid2(q, r);
    Warp(2, r, p);
  }
  else
  {
    Warp(grid == 1 ? 1 : 0, q, p);
  }
}

//------------------------------------------------------------------------------
void vtkScanlineOverlapSource::BuildGrid(
  int grid, const double lo[3], const double hi[3], vtkStructuredGrid* out) const
{
  const int n = this->Resolution;
  const vtkIdType numPoints = static_cast<vtkIdType>(n) * n * n;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(numPoints);
  vtkNew<vtkFloatArray> field;
  field->SetName("Field");
  field->SetNumberOfTuples(numPoints);

  const double inv = 1.0 / (n - 1);
  vtkIdType id = 0;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i, ++id)
      {
        // i == n-1 must give t == 1 exactly so the end planes are exact.
        const double q[3] = { Lerp(lo[0], hi[0], i == n - 1 ? 1.0 : i * inv),
          Lerp(lo[1], hi[1], j == n - 1 ? 1.0 : j * inv),
          Lerp(lo[2], hi[2], k == n - 1 ? 1.0 : k * inv) };
        double p[3];
        MapGridPoint(grid, q, p);
        // Store float points and sample the field at the stored position.
        const float pf[3] = { static_cast<float>(p[0]), static_cast<float>(p[1]),
          static_cast<float>(p[2]) };
        points->SetPoint(id, pf);
        const double ps[3] = { pf[0], pf[1], pf[2] };
        field->SetValue(id, static_cast<float>(EvaluateField(ps)));
      }
    }
  }

  out->SetDimensions(n, n, n);
  out->SetPoints(points);
  out->GetPointData()->SetScalars(field);

  // Cell field: the analytic field at the mean of each cell's corners.
  const vtkIdType numCells = static_cast<vtkIdType>(n - 1) * (n - 1) * (n - 1);
  vtkNew<vtkFloatArray> cellField;
  cellField->SetName("CellField");
  cellField->SetNumberOfTuples(numCells);
  vtkIdType cid = 0;
  for (int k = 0; k < n - 1; ++k)
  {
    for (int j = 0; j < n - 1; ++j)
    {
      for (int i = 0; i < n - 1; ++i, ++cid)
      {
        double c[3] = { 0, 0, 0 };
        for (int corner = 0; corner < 8; ++corner)
        {
          const vtkIdType pid =
            (i + (corner & 1)) +
            static_cast<vtkIdType>(n) *
              ((j + ((corner >> 1) & 1)) + static_cast<vtkIdType>(n) * (k + ((corner >> 2) & 1)));
          double x[3];
          points->GetPoint(pid, x);
          c[0] += x[0] / 8.0;
          c[1] += x[1] / 8.0;
          c[2] += x[2] / 8.0;
        }
        cellField->SetValue(cid, static_cast<float>(EvaluateField(c)));
      }
    }
  }
  out->GetCellData()->AddArray(cellField);
}

//------------------------------------------------------------------------------
int vtkScanlineOverlapSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  if (!output)
  {
    vtkErrorMacro("No output multiblock.");
    return 0;
  }

  struct Domain
  {
    double lo[3];
    double hi[3];
  };
  const Domain single = { { -1, -1, -1 }, { 1, 1, 1 } };
  const Domain overlap[3] = {
    { { -1.0, -1, -1 }, { 0.35, 1, 1 } },
    { { -0.35, -1, -1 }, { 1.0, 1, 1 } },
    { { -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 } },
  };

  const int count = this->GetNumberOfGrids();
  output->SetNumberOfBlocks(count + (this->EmbeddedSurface ? 1 : 0));
  for (int g = 0; g < count; ++g)
  {
    // Every process keeps each block's place and name; its own are built.
    const std::string name = "grid " + std::to_string(g);
    output->GetMetaData(g)->Set(vtkCompositeDataSet::NAME(), name.c_str());
    if (!this->GeneratesBlock(outputVector, g))
      continue;
    const Domain& d = this->Mode == SINGLE ? single : overlap[g];
    vtkNew<vtkStructuredGrid> grid;
    this->BuildGrid(g, d.lo, d.hi, grid);
    output->SetBlock(g, grid);
    this->UpdateProgress(static_cast<double>(g + 1) / count);
  }
  if (this->EmbeddedSurface)
  {
    const double c1[3] = { -0.35, -0.2, 0.1 }; // the field's main peak
    output->GetMetaData(count)->Set(vtkCompositeDataSet::NAME(), "surface");
    if (this->GeneratesBlock(outputVector, count))
      output->SetBlock(count, Sphere(c1, 0.3, 32));
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkScanlineOverlapSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == SINGLE ? "SINGLE" : "OVERLAP") << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "EmbeddedSurface: " << (this->EmbeddedSurface ? "on" : "off") << "\n";
}
