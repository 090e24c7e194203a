#include "vtkScanlineShuttleSource.h"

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
#include "vtkStructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkScanlineShuttleSource);

// The scene is designed in "design" coordinates (vehicle about 1.14 long,
// nose tip at x = -0.72) and mapped to the output by
//   p_out = (p_design - DesignCenter) * DesignScale,
// which puts the union of the grids' x extent at about [-1, 1].
//
// Every grid is a smooth map of the parameter cube t in [0,1]^3 (t_d =
// index_d / (dim_d - 1), exactly 1 at the last index). The box-like grids
// are "triangular" maps (one output coordinate depends on one parameter,
// the next on two, the last on all three), so their Jacobian determinant
// is the product of three one-dimensional derivatives, each of fixed sign;
// the O-grid, nose cap and cockpit sector are radial maps between two
// nested star-shaped surfaces. The index orders are chosen right-handed.
namespace
{
constexpr double DesignCenterX = 0.085;
constexpr double DesignScale = 1.0 / 0.915;

// Table 4.1 of the thesis.
constexpr int ThesisDimensions[vtkScanlineShuttleSource::NumberOfGrids][3] = {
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

// Fuselage: an ellipsoidal nose, a cylinder and a boat tail, of elliptic
// cross-section (semi-axes r along y and ZStretch r along z).
constexpr double XNose = -0.72;
constexpr double NoseLength = 0.24;
constexpr double XNoseEnd = XNose + NoseLength;
constexpr double BodyRadius = 0.095;
constexpr double ZStretch = 1.1;
constexpr double XBoatTail = 0.22;
constexpr double XBase = 0.42;        // the vehicle's base plane
constexpr double XFuselageEnd = 0.46; // end of the fuselage grid
constexpr double EndRadius = 0.62 * BodyRadius;

// Wings: a low delta wing with a little dihedral.
constexpr double WingRootY = 0.095;
constexpr double WingTipY = 0.40;
constexpr double WingGridY = 0.47;

// Tail fin.
constexpr double FinRootZ = 0.08;
constexpr double FinTipZ = 0.38;

// OMS pods: two short bodies of revolution above the aft fuselage.
constexpr double PodY = 0.078;
constexpr double PodZ = 0.095;
constexpr double PodRadius = 0.032;
constexpr double PodNoseX = 0.16;
constexpr double PodNoseLength = 0.06;
constexpr double PodEndX = 0.44;

// Main engines: nozzle exits and plume axes.
constexpr double PlumeX = 0.45;
constexpr double PlumeCenters[3][2] = { { 0.0, 0.06 }, { 0.045, -0.005 }, { -0.045, -0.005 } };

// Body flap: a plate below the base.
constexpr double FlapX0 = 0.40;
constexpr double FlapX1 = 0.51;
constexpr double FlapHalfSpan = 0.085;
constexpr double FlapZ = -0.092;

inline double Square(double x)
{
  return x * x;
}

inline double SmoothStep(double t)
{
  t = std::min(std::max(t, 0.0), 1.0);
  return t * t * (3.0 - 2.0 * t);
}

inline double Sigmoid(double x)
{
  return 1.0 / (1.0 + std::exp(-x));
}

// Smooth max(x, 0), within w log 2 of it.
inline double SoftPlus(double x, double w)
{
  const double u = x / w;
  return u > 0 ? x + w * std::log1p(std::exp(-u)) : w * std::log1p(std::exp(u));
}

// Smooth |y| (never below Eps).
inline double SmoothAbs(double y, double eps)
{
  return std::sqrt(y * y + eps * eps);
}

// Grid-point clustering towards t = 0; exact at t = 0 and t = 1.
inline double Stretch(double t, double beta)
{
  return (std::exp(beta * t) - 1.0) / (std::exp(beta) - 1.0);
}

// Fuselage radius along y at station x (0 ahead of the nose tip).
double FuselageRadius(double x)
{
  if (x <= XNose)
  {
    return 0.0;
  }
  if (x < XNoseEnd)
  {
    return BodyRadius * std::sqrt(std::max(0.0, 1.0 - Square((XNoseEnd - x) / NoseLength)));
  }
  if (x <= XBoatTail)
  {
    return BodyRadius;
  }
  return BodyRadius -
         (BodyRadius - EndRadius) * SmoothStep((x - XBoatTail) / (XFuselageEnd - XBoatTail));
}

// Wing planform and mean surface, as functions of a = smooth |y|.
inline double WingLeadingEdge(double a)
{
  return -0.10 + 1.18 * (a - WingRootY);
}

inline double WingTrailingEdge(double a)
{
  return 0.42 - 0.03 * a / WingTipY;
}

double WingMeanZ(double x, double a)
{
  const double le = WingLeadingEdge(a);
  const double te = WingTrailingEdge(a);
  const double c = std::min(std::max((x - le) / (te - le), 0.0), 1.0);
  return -0.045 + 0.06 * (a - WingRootY) + 0.008 * std::sin(vtkMath::Pi() * c);
}

// Fin planform as a function of height z.
inline double FinLeadingEdge(double z)
{
  return 0.12 + 0.80 * (z - 0.10);
}

inline double FinTrailingEdge(double z)
{
  return 0.44 - 0.04 * (z - 0.10) / 0.28;
}

// Signed distance-like measure to a body of revolution about the x axis
// through (y0, z0) (cross-section semi-axes r(x), zs r(x)) that starts at
// xTip and is cut off at the plane xEnd: negative inside.
template<typename Radius>
double BodyMeasure(
  const double p[3], double y0, double z0, double zs, double xTip, double xEnd, Radius radius)
{
  const double q = std::sqrt(Square(p[1] - y0) + Square((p[2] - z0) / zs));
  const double x = p[0];
  if (x < xTip)
  {
    return std::sqrt(Square(x - xTip) + q * q);
  }
  if (x <= xEnd)
  {
    return std::max(q - radius(x), x - xEnd);
  }
  const double rEnd = radius(xEnd);
  return q <= rEnd ? x - xEnd : std::sqrt(Square(x - xEnd) + Square(q - rEnd));
}

double PodRadiusAt(double x)
{
  if (x <= PodNoseX)
  {
    return 0.0;
  }
  const double xn = PodNoseX + PodNoseLength;
  if (x < xn)
  {
    return PodRadius * std::sqrt(std::max(0.0, 1.0 - Square((xn - x) / PodNoseLength)));
  }
  return PodRadius;
}

// The field in design coordinates.
double DesignField(const double p[3])
{
  const double x = p[0], y = p[1], z = p[2];

  // Solids: the fuselage and the two OMS pods.
  double solid = BodyMeasure(p, 0.0, 0.0, ZStretch, XNose, XBase, FuselageRadius);
  for (double side : { 1.0, -1.0 })
  {
    solid = std::min(solid, BodyMeasure(p, side * PodY, PodZ, 1.0, PodNoseX, PodEndX, PodRadiusAt));
  }
  const double mask = SmoothStep((solid + 0.004) / 0.012);
  const double bodyLayer = std::exp(-SoftPlus(solid, 0.003) / 0.03);

  // Bow shock: the paraboloid x = x0 + r^2 / (2 Rc) ahead of the nose, d a
  // signed distance to it (positive behind it), weakening away from the axis.
  const double r = std::sqrt(y * y + z * z);
  const double x0 = XNose - 0.05;
  const double rc = 0.05;
  const double d = (x - x0 - r * r / (2.0 * rc)) / std::sqrt(1.0 + Square(r / rc));
  const double shell = std::exp(-Square(d / 0.018)) / (1.0 + Square(r / 0.15));
  const double shockLayer =
    Sigmoid(d / 0.006) * std::exp(-Square(d / 0.35)) / (1.0 + Square(r / 0.25));

  // Thin dense layers on the wings, the fin and the body flap.
  const double a = SmoothAbs(y, 0.02);
  const double edge = 0.006;
  const double wing = Sigmoid((x - WingLeadingEdge(a)) / edge) *
                      Sigmoid((WingTrailingEdge(a) - x) / edge) * Sigmoid((WingTipY - a) / edge) *
                      std::exp(-Square((z - WingMeanZ(x, a)) / 0.025));
  const double fin = Sigmoid((x - FinLeadingEdge(z)) / edge) *
                     Sigmoid((FinTrailingEdge(z) - x) / edge) * Sigmoid((FinTipZ - z) / edge) *
                     Sigmoid((z - FinRootZ) / edge) * std::exp(-Square(y / 0.025));
  const double flap = Sigmoid((x - FlapX0) / edge) * Sigmoid((FlapX1 - x) / edge) *
                      Sigmoid((FlapHalfSpan - a) / edge) * std::exp(-Square((z - FlapZ) / 0.015));

  // Wake behind the base, drifting down and widening, and three plumes.
  const double behind = SoftPlus(x - XBase, 0.01);
  const double wakeZ = 0.02 - 0.05 * behind;
  const double wakeWidth = 0.07 + 0.18 * behind;
  const double wake = Sigmoid((x - XBase) / 0.015) *
                      std::exp(-(y * y + Square(z - wakeZ)) / Square(wakeWidth)) *
                      (0.5 + 0.5 * std::exp(-behind / 0.5));
  const double behindExit = SoftPlus(x - PlumeX, 0.01);
  const double plumeWidth = 0.018 + 0.05 * behindExit;
  double plumes = 0;
  for (const auto& c : PlumeCenters)
  {
    plumes += std::exp(-(Square(y - c[0]) + Square(z - c[1])) / Square(plumeWidth));
  }
  plumes *= Sigmoid((x - PlumeX) / 0.008) * std::exp(-behindExit / 0.45);

  // Weighted sum, saturated smoothly into [0, 1).
  const double sum = 0.05 + 0.45 * shell + 0.04 * shockLayer + 0.60 * bodyLayer +
                     0.60 * (wing + fin + flap) + 0.25 * wake + 0.40 * plumes;
  const double f = 1.0 - std::exp(-1.5 * sum);
  return mask * f;
}

// Maps the parameter point t of grid g (0..8) to design coordinates.
void MapGrid(int g, const double t[3], double p[3])
{
  const double pi = vtkMath::Pi();
  switch (g)
  {
    case 0:
    {
      // Fuselage O-grid: i axial (clustered at the nose), j radial from the
      // body surface (clustered at the wall), k once around (seam at k = 0).
      const double x0 = -0.62;
      const double s = t[0] - 0.3 * t[0] * (1.0 - t[0]);
      const double x = x0 + (XFuselageEnd - x0) * s;
      const double w = Stretch(t[1], 2.0);
      const double h = 0.08 + 0.10 * SmoothStep((x - x0) / 0.5);
      const double rb = FuselageRadius(x);
      const double theta = t[2] >= 1.0 ? 0.0 : 2.0 * pi * t[2];
      p[0] = x;
      p[1] = (rb + w * h) * std::cos(theta);
      p[2] = (ZStretch * rb + w * h) * std::sin(theta);
      break;
    }
    case 1:
    {
      // Wing H-grid through both wings (and the lower fuselage): i spanwise
      // from +y to -y, j chordwise, k across the wing's mean surface.
      const double y = WingGridY * (1.0 - 2.0 * t[0]);
      const double a = SmoothAbs(y, 0.02);
      const double le = WingLeadingEdge(a) - 0.06;
      const double chord = WingTrailingEdge(a) - WingLeadingEdge(a) + 0.14;
      const double x = le + chord * t[1];
      const double h = 0.045 - 0.02 * a / WingGridY;
      p[0] = x;
      p[1] = y;
      p[2] = WingMeanZ(x, a) + h * (2.0 * t[2] - 1.0);
      break;
    }
    case 2:
    {
      // Wake box: flares downstream, its centre drifts down and its
      // horizontal planes are bent.
      const double xi = Stretch(t[0], 1.2);
      const double u = 2.0 * t[1] - 1.0;
      p[0] = 0.36 + 0.64 * xi;
      p[1] = (0.30 + 0.22 * xi) * u;
      p[2] = 0.07 - 0.08 * xi * xi + 0.03 * u * u + (0.24 + 0.10 * xi) * (2.0 * t[2] - 1.0);
      break;
    }
    case 3:
    {
      // Nose cap: rays from the nose ellipsoid's centre through a square
      // patch around -x, from the nose surface to a larger ellipsoid.
      const double spread = std::tan(vtkMath::RadiansFromDegrees(48.0));
      double dir[3] = { -1.0, (2.0 * t[0] - 1.0) * spread, (2.0 * t[2] - 1.0) * spread };
      vtkMath::Normalize(dir);
      auto rayLength = [&dir](double ax, double ay, double az)
      { return 1.0 / std::sqrt(Square(dir[0] / ax) + Square(dir[1] / ay) + Square(dir[2] / az)); };
      const double inner = rayLength(NoseLength, BodyRadius, ZStretch * BodyRadius);
      const double outer =
        rayLength(NoseLength + 0.11, BodyRadius + 0.10, ZStretch * BodyRadius + 0.10);
      const double rho = inner + Stretch(t[1], 1.5) * (outer - inner);
      p[0] = XNoseEnd + rho * dir[0];
      p[1] = rho * dir[1];
      p[2] = rho * dir[2];
      break;
    }
    case 4:
    {
      // Tail fin: i chordwise, j up, k across (from +y to -y).
      const double z = 0.075 + 0.37 * t[1];
      const double le = FinLeadingEdge(z) - 0.05;
      const double chord = FinTrailingEdge(z) - FinLeadingEdge(z) + 0.10;
      // Thickest at mid-chord, like the fin's section.
      const double h = (0.05 - 0.02 * t[1]) * (0.6 + 0.4 * std::sin(pi * t[0]));
      p[0] = le + chord * t[0];
      p[1] = -h * (2.0 * t[2] - 1.0);
      p[2] = z;
      break;
    }
    case 5:
    {
      // Main-engine block from the aft fuselage past the base: i spanwise
      // (from +y to -y), j axial, k up; it widens and drops downstream and
      // its horizontal planes sag at the sides.
      const double u = 1.0 - 2.0 * t[0];
      p[0] = 0.33 + 0.35 * t[1];
      p[1] = (0.12 + 0.06 * t[1]) * u;
      p[2] =
        0.025 - 0.03 * t[1] * t[1] - 0.025 * u * u + (0.085 + 0.04 * t[1]) * (2.0 * t[2] - 1.0);
      break;
    }
    case 6:
    {
      // Cockpit sector over the upper forebody: i axial, j around from
      // 155 to 25 degrees, k radial from the body surface; taller over the
      // cockpit, so it stands out of the fuselage grid.
      const double x = -0.60 + 0.40 * t[0];
      const double theta = vtkMath::RadiansFromDegrees(155.0 - 130.0 * t[1]);
      const double s = std::sin(theta);
      const double h = 0.12 + 0.10 * std::exp(-Square((x + 0.40) / 0.09)) * s * s;
      const double w = Stretch(t[2], 1.5);
      const double rb = FuselageRadius(x);
      p[0] = x;
      p[1] = (rb + w * h) * std::cos(theta);
      p[2] = (ZStretch * rb + w * h) * s;
      break;
    }
    case 7:
    {
      // Body flap: i up, j spanwise (from +y to -y), k axial.
      // Its sides curve up like the fuselage's underside.
      const double u = 1.0 - 2.0 * t[1];
      p[0] = 0.34 + 0.22 * t[2];
      p[1] = 0.115 * u * (1.0 - 0.1 * t[2]);
      p[2] = -0.16 + 0.10 * t[0] + 0.02 * t[2] + 0.02 * u * u + 0.01 * std::sin(pi * t[2]);
      break;
    }
    default:
    {
      // OMS-pod box above the aft fuselage: i axial, j up (arched),
      // k spanwise (from +y to -y).
      p[0] = 0.08 + 0.44 * t[0];
      p[1] = -(0.17 + 0.02 * t[1]) * (2.0 * t[2] - 1.0);
      p[2] = 0.02 + (0.18 + 0.03 * std::sin(pi * t[0])) * t[1];
      break;
    }
  }
}
}

//------------------------------------------------------------------------------
vtkScanlineShuttleSource::vtkScanlineShuttleSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
void vtkScanlineShuttleSource::GetThesisDimensions(int grid, int dims[3])
{
  grid = std::min(std::max(grid, 0), NumberOfGrids - 1);
  std::copy(ThesisDimensions[grid], ThesisDimensions[grid] + 3, dims);
}

//------------------------------------------------------------------------------
void vtkScanlineShuttleSource::GetGridDimensions(int grid, int dims[3]) const
{
  GetThesisDimensions(grid, dims);
  for (int d = 0; d < 3; ++d)
  {
    dims[d] = std::max(2, static_cast<int>(std::lround(dims[d] * this->Scale)));
  }
}

//------------------------------------------------------------------------------
double vtkScanlineShuttleSource::EvaluateField(const double p[3])
{
  const double q[3] = { p[0] / DesignScale + DesignCenterX, p[1] / DesignScale,
    p[2] / DesignScale };
  return DesignField(q);
}

//------------------------------------------------------------------------------
void vtkScanlineShuttleSource::BuildGrid(int grid, vtkStructuredGrid* out) const
{
  int dims[3];
  this->GetGridDimensions(grid, dims);
  const vtkIdType numPoints = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];

  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(numPoints);
  vtkNew<vtkFloatArray> density;
  density->SetName("Density");
  density->SetNumberOfTuples(numPoints);

  auto param = [&dims](int d, int i) { return i == dims[d] - 1 ? 1.0 : i / (dims[d] - 1.0); };
  vtkIdType id = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i, ++id)
      {
        const double t[3] = { param(0, i), param(1, j), param(2, k) };
        double q[3];
        MapGrid(grid, t, q);
        // Store float points and sample the field at the stored position.
        const float pf[3] = { static_cast<float>((q[0] - DesignCenterX) * DesignScale),
          static_cast<float>(q[1] * DesignScale), static_cast<float>(q[2] * DesignScale) };
        points->SetPoint(id, pf);
        const double ps[3] = { pf[0], pf[1], pf[2] };
        density->SetValue(id, static_cast<float>(EvaluateField(ps)));
      }
    }
  }

  out->SetDimensions(dims);
  out->SetPoints(points);
  out->GetPointData()->SetScalars(density);
}

//------------------------------------------------------------------------------
int vtkScanlineShuttleSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector, 0);
  if (!output)
  {
    vtkErrorMacro("No output multiblock.");
    return 0;
  }

  output->SetNumberOfBlocks(NumberOfGrids);
  for (int g = 0; g < NumberOfGrids; ++g)
  {
    // Every process keeps each block's place and name; its own are built.
    const std::string name = "grid " + std::to_string(g + 1);
    output->GetMetaData(g)->Set(vtkCompositeDataSet::NAME(), name.c_str());
    if (!this->GeneratesBlock(outputVector, g))
      continue;
    vtkNew<vtkStructuredGrid> grid;
    this->BuildGrid(g, grid);
    output->SetBlock(g, grid);
    this->UpdateProgress(static_cast<double>(g + 1) / NumberOfGrids);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkScanlineShuttleSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scale: " << this->Scale << "\n";
}
