// Checks the ground-truth integrator against closed forms, against itself
// under step refinement, and against the reference integrator.
#include "OracleTestMeshes.h"
#include "vtkScanlineGroundTruth.h"
#include "vtkScanlineOverlapSource.h"
#include "vtkScanlineReference.h"
#include "vtkScanlineVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkRectilinearGrid.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredGrid.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <vector>

namespace
{
using V3 = std::array<double, 3>;
using Field = std::function<double(const V3&)>;
using Image = std::vector<double>;

const double kPi = 3.14159265358979323846;

V3 Sub(const V3& a, const V3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
double Dot(const V3& a, const V3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
V3 Cross(const V3& a, const V3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
V3 Axpy(double s, const V3& x, const V3& y)
{
  return { s * x[0] + y[0], s * x[1] + y[1], s * x[2] + y[2] };
}
V3 Unit(const V3& a)
{
  const double n = std::sqrt(Dot(a, a));
  return { a[0] / n, a[1] / n, a[2] / n };
}

double MaxDiff(const Image& a, const Image& b)
{
  if (a.size() != b.size())
    return HUGE_VAL;
  double m = 0;
  for (size_t k = 0; k < a.size(); ++k)
    m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

// Pixels whose alpha exceeds a threshold: the image must show the volume.
int Covered(const Image& image, double threshold = 1e-3)
{
  int n = 0;
  for (size_t k = 3; k < image.size(); k += 4)
    n += image[k] > threshold;
  return n;
}

// Point scalars "s" = f(p), the active scalars.
void SetPointField(vtkDataSet* ds, const Field& f)
{
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  s->SetNumberOfTuples(ds->GetNumberOfPoints());
  for (vtkIdType id = 0; id < ds->GetNumberOfPoints(); ++id)
  {
    double p[3];
    ds->GetPoint(id, p);
    s->SetValue(id, f({ p[0], p[1], p[2] }));
  }
  ds->GetPointData()->SetScalars(s);
}

// Colour and opacity piecewise linear through the given points, u = unit distance.
vtkSmartPointer<vtkVolumeProperty> Property(const std::vector<std::array<double, 2>>& opacity,
  const std::vector<std::array<double, 4>>& rgb, double unit)
{
  vtkNew<vtkPiecewiseFunction> o;
  for (const auto& p : opacity)
    o->AddPoint(p[0], p[1]);
  vtkNew<vtkColorTransferFunction> c;
  for (const auto& p : rgb)
    c->AddRGBPoint(p[0], p[1], p[2], p[3]);
  auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
  prop->SetScalarOpacity(o);
  prop->SetColor(c);
  prop->SetScalarOpacityUnitDistance(unit);
  return prop;
}

// A smooth ramp over [lo, hi]: opacity from a0 to a1, colour blue-green-red.
vtkSmartPointer<vtkVolumeProperty> Ramp(double lo, double hi, double a0, double a1, double unit)
{
  return Property({ { lo, a0 }, { hi, a1 } },
    { { lo, 0.1, 0.2, 1.0 }, { 0.5 * (lo + hi), 0.2, 1.0, 0.3 }, { hi, 1.0, 0.3, 0.1 } }, unit);
}

vtkSmartPointer<vtkCamera> Perspective(const V3& pos, const V3& focal, double angle)
{
  auto cam = vtkSmartPointer<vtkCamera>::New();
  cam->SetPosition(pos.data());
  cam->SetFocalPoint(focal.data());
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(angle);
  return cam;
}

struct TestRay
{
  V3 origin, dir;
};

// The pixel ray as the integrators define it (their header conventions).
TestRay PixelRay(vtkCamera* cam, int w, int h, int i, int j)
{
  const V3 eye{ cam->GetPosition()[0], cam->GetPosition()[1], cam->GetPosition()[2] };
  const V3 focal{ cam->GetFocalPoint()[0], cam->GetFocalPoint()[1], cam->GetFocalPoint()[2] };
  const V3 view = Unit(Sub(focal, eye));
  V3 up{ cam->GetViewUp()[0], cam->GetViewUp()[1], cam->GetViewUp()[2] };
  up = Unit(Axpy(-Dot(up, view), view, up));
  const V3 right = Cross(view, up);
  const double x = i + 0.5 - w / 2.0, y = j + 0.5 - h / 2.0;
  const double f = (h / 2.0) / std::tan(cam->GetViewAngle() * kPi / 360.0);
  return { eye, Unit(Axpy(y, up, Axpy(x, right, Axpy(f, view, { 0, 0, 0 })))) };
}

// Milliseconds spent in f.
double Millis(const std::function<void()>& f)
{
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

// ------------------------------------------------------------ tetrahedron
// One tetrahedron with the linear field s(p) = s0 + g.p.
struct Tetrahedron
{
  std::array<V3, 4> p{ { { 0.05, 0.0, 0.1 }, { 1.0, 0.15, 0.0 }, { 0.2, 1.05, 0.15 },
    { 0.3, 0.25, 1.0 } } };
  double s0 = 0.2;
  V3 g{ 0.3, -0.2, 0.5 };

  double Value(const V3& x) const { return this->s0 + Dot(this->g, x); }

  vtkSmartPointer<vtkUnstructuredGrid> Grid() const
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (const V3& q : this->p)
      points->InsertNextPoint(q.data());
    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    grid->SetPoints(points);
    const vtkIdType ids[4] = { 0, 1, 2, 3 };
    grid->InsertNextCell(VTK_TETRA, 4, ids);
    SetPointField(grid, [this](const V3& x) { return this->Value(x); });
    return grid;
  }

  // The chord [t0, t1] of the ray in the tetrahedron: where all four
  // barycentric coordinates (affine in t) are >= 0. False if it misses.
  bool Chord(const TestRay& r, double& t0, double& t1) const
  {
    const V3 e1 = Sub(this->p[1], this->p[0]), e2 = Sub(this->p[2], this->p[0]),
             e3 = Sub(this->p[3], this->p[0]);
    const double det = Dot(e1, Cross(e2, e3));
    // Barycentric lambda_k(x) = (n_k . (x - p0)) / det for k = 1..3.
    const std::array<V3, 3> n{ { Cross(e2, e3), Cross(e3, e1), Cross(e1, e2) } };
    const V3 rel = Sub(r.origin, this->p[0]);
    std::array<double, 4> a, b; // lambda_k(t) = a_k + b_k t
    a[0] = 1;
    b[0] = 0;
    for (int k = 0; k < 3; ++k)
    {
      a[k + 1] = Dot(n[k], rel) / det;
      b[k + 1] = Dot(n[k], r.dir) / det;
      a[0] -= a[k + 1];
      b[0] -= b[k + 1];
    }
    t0 = 0;
    t1 = HUGE_VAL;
    for (int k = 0; k < 4; ++k)
    {
      if (b[k] == 0)
      {
        if (a[k] < 0)
          return false;
        continue;
      }
      const double t = -a[k] / b[k];
      if (b[k] > 0)
        t0 = std::max(t0, t);
      else
        t1 = std::min(t1, t);
    }
    return t1 > t0;
  }
};

// Optical depth of the chord [t0, t1] when opacity is linear in s over
// [sLo, sHi] from aLo to aHi (no clamping on the chord) and u = unit:
// tau = (1/u) int -ln(1 - alpha(t)) dt with alpha affine in t, in closed
// form through F(alpha) = (1 - alpha) ln(1 - alpha) - (1 - alpha), F' = -ln(1 - alpha).
double LinearOpacityDepth(double alphaBegin, double alphaEnd, double length, double unit)
{
  auto F = [](double a) { return (1 - a) * std::log(1 - a) - (1 - a); };
  if (std::abs(alphaEnd - alphaBegin) < 1e-9)
    return -std::log(1 - 0.5 * (alphaBegin + alphaEnd)) * length / unit;
  return (F(alphaEnd) - F(alphaBegin)) / (alphaEnd - alphaBegin) * length / unit;
}

// Bound of the composite midpoint rule's error on tau: sum h^3/24 max sigma''
// <= step^2/24 L max sigma'', with sigma'' = alpha'^2 / (u (1 - alpha)^2).
double MidpointErrorBound(
  double alphaBegin, double alphaEnd, double length, double unit, double step)
{
  const double slope = (alphaEnd - alphaBegin) / length;
  const double worst = 1 - std::max(alphaBegin, alphaEnd);
  return step * step / 24 * length * slope * slope / (unit * worst * worst);
}

const V3 kRgb{ 1.0, 0.5, 0.25 };

// One rendering of the tetrahedron: opacity linear in s from aLo at s = 0 to
// aHi at s = 1 (the field stays inside [0, 1] on the tetrahedron), constant
// colour kRgb.
struct TetCase
{
  double step, aLo, aHi, unit;
  double tolerance;      // on alpha and colour, per pixel
  bool addMidpointBound; // plus the midpoint rule's error bound of the pixel
};

struct TetResult
{
  double worst = 0; // max |alpha - closed form| over the checked pixels
  int checked = 0;  // pixels whose chord is at least one step long
};

// Renders the case and compares every pixel with the closed form. A chord
// shorter than a step may fall between samples: such pixels are only
// checked not to exceed the closed form.
TetResult RenderTetrahedron(const TetCase& tc)
{
  const Tetrahedron tet;
  const int w = 16, h = 16;
  auto cam = Perspective({ 2.1, 1.7, 2.6 }, { 0.38, 0.36, 0.31 }, 30);
  auto prop = Property({ { 0, tc.aLo }, { 1, tc.aHi } },
    { { 0, kRgb[0], kRgb[1], kRgb[2] }, { 1, kRgb[0], kRgb[1], kRgb[2] } }, tc.unit);
  slvgt::Options opt;
  opt.step = tc.step;
  const Image image = slvgt::Render(tet.Grid(), prop, cam, w, h, opt);
  auto alphaAt = [&](const TestRay& r, double t)
  { return tc.aLo + (tc.aHi - tc.aLo) * tet.Value(Axpy(t, r.dir, r.origin)); };
  TetResult result;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
    {
      const double* px = &image[4 * (size_t(j) * w + i)];
      const TestRay r = PixelRay(cam, w, h, i, j);
      double t0, t1, alpha = 0, tolerance = tc.tolerance;
      const bool hit = tet.Chord(r, t0, t1);
      if (hit)
      {
        const double a0 = alphaAt(r, t0), a1 = alphaAt(r, t1);
        alpha = 1 - std::exp(-LinearOpacityDepth(a0, a1, t1 - t0, tc.unit));
        if (tc.addMidpointBound)
          tolerance += MidpointErrorBound(a0, a1, t1 - t0, tc.unit, tc.step);
      }
      // Constant colour: C = colour * A by the compositing itself.
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(px[c], kRgb[c] * px[3], 1e-14) << "pixel " << i << "," << j;
      if (hit && t1 - t0 < tc.step)
      {
        EXPECT_LE(px[3], alpha + tolerance) << "pixel " << i << "," << j;
        continue;
      }
      result.checked += hit;
      result.worst = std::max(result.worst, std::abs(px[3] - alpha));
      EXPECT_NEAR(px[3], alpha, tolerance) << "pixel " << i << "," << j << " step " << tc.step;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(px[c], kRgb[c] * alpha, tolerance) << "pixel " << i << "," << j;
    }
  return result;
}

// ------------------------------------------------------------ grids
// The unit cube as an n^3 structured grid whose interior is bent by a
// smooth warp vanishing on the cube's faces.
vtkSmartPointer<vtkStructuredGrid> WarpedCube(int n, const Field& f)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
      {
        const double x = double(i) / n, y = double(j) / n, z = double(k) / n;
        const double bubble = std::sin(kPi * x) * std::sin(kPi * y) * std::sin(kPi * z);
        points->InsertNextPoint(x + 0.12 * bubble * std::cos(2 * y),
          y + 0.1 * bubble * std::sin(3 * z), z - 0.08 * bubble * std::cos(x));
      }
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  grid->SetDimensions(n + 1, n + 1, n + 1);
  grid->SetPoints(points);
  SetPointField(grid, f);
  return grid;
}

using slvoracle::LatticeKind;

// The shared lattice (OracleTestMeshes.h) with point scalars f.
vtkSmartPointer<vtkUnstructuredGrid> Lattice(int n, LatticeKind kind, const Field& f)
{
  auto grid = slvoracle::Lattice(n, kind);
  SetPointField(grid, f);
  return grid;
}

// The unit cube as vtkImageData with n cells along each axis.
vtkSmartPointer<vtkImageData> ImageCube(int n, const Field& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n + 1, n + 1, n + 1);
  image->SetSpacing(1.0 / n, 1.0 / n, 1.0 / n);
  SetPointField(image, f);
  return image;
}

// The unit cube as a vtkRectilinearGrid with uneven spacing.
vtkSmartPointer<vtkRectilinearGrid> RectilinearCube(const Field& f)
{
  auto axis = []()
  {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    for (double x : { 0.0, 0.15, 0.4, 0.5, 0.8, 1.0 })
      a->InsertNextValue(x);
    return a;
  };
  auto grid = vtkSmartPointer<vtkRectilinearGrid>::New();
  grid->SetDimensions(6, 6, 6);
  grid->SetXCoordinates(axis());
  grid->SetYCoordinates(axis());
  grid->SetZCoordinates(axis());
  SetPointField(grid, f);
  return grid;
}

// The ray's chord [t0, t1] through the box [lo, hi], t >= 0; false if none.
bool BoxChord(const TestRay& r, const V3& lo, const V3& hi, double& t0, double& t1)
{
  t0 = 0;
  t1 = HUGE_VAL;
  for (int a = 0; a < 3; ++a)
  {
    double u = (lo[a] - r.origin[a]) / r.dir[a], v = (hi[a] - r.origin[a]) / r.dir[a];
    if (u > v)
      std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
  }
  return t1 > t0;
}

double SmoothField(const V3& p)
{
  return 0.5 + 0.3 * std::sin(2 * p[0] + p[1]) * std::cos(1.5 * p[2]) + 0.2 * p[2];
}

struct Convergence
{
  std::vector<double> steps, changes, millis;
};

// Renders with steps first, first/2, ... (count of them) and records the max
// abs RGBA change between consecutive ones.
Convergence Refine(vtkDataObject* data, vtkVolumeProperty* prop, vtkCamera* cam, int size,
  slvgt::Options opt, double first, int count)
{
  Convergence out;
  Image previous;
  for (int k = 0; k < count; ++k)
  {
    opt.step = first / std::pow(2.0, k);
    Image image;
    out.millis.push_back(Millis([&] { image = slvgt::Render(data, prop, cam, size, size, opt); }));
    EXPECT_GT(Covered(image), size * size / 8) << "the view must see the volume";
    if (k > 0)
    {
      out.steps.push_back(opt.step);
      out.changes.push_back(MaxDiff(previous, image));
    }
    previous = std::move(image);
  }
  return out;
}

void Print(const char* what, const Convergence& c)
{
  std::cout << what << ":\n";
  for (size_t k = 0; k < c.changes.size(); ++k)
    std::cout << "  step " << c.steps[k] << "  max|I(2h) - I(h)| " << c.changes[k]
              << (k > 0 ? "  ratio " + std::to_string(c.changes[k - 1] / c.changes[k]) : "")
              << "  (" << c.millis[k + 1] << " ms)\n";
}

void ExpectShrinking(const Convergence& c, double finest)
{
  for (size_t k = 1; k < c.changes.size(); ++k)
    EXPECT_LT(c.changes[k], c.changes[k - 1]) << "halving " << k;
  EXPECT_LT(c.changes.back(), finest);
}
} // namespace

// ------------------------------------------------------------ closed form
// Constant opacity and colour: the integrand is constant on the chord, so
// the midpoint rule is exact on every piece and, with the steps split at the
// tetrahedron's faces, even a coarse step gives the closed form to rounding
// (and to the 1e-12 containment tolerance at the faces).
TEST(GroundTruth, TetrahedronConstantOpacityExactAtCoarseStep)
{
  const TetResult r = RenderTetrahedron({ 0.05, 0.4, 0.4, 0.7, 1e-11, false });
  std::cout << "constant opacity, step 0.05: max |alpha - closed form| " << r.worst << " over "
            << r.checked << " pixels\n";
  EXPECT_GT(r.checked, 40);
}

// Opacity linear in the scalar, scalar linear in the tetrahedron: sigma =
// -ln(1 - alpha)/u is not linear along the chord, so the midpoint rule is
// not exact. Its error stays within step^2/24 L max sigma'', falls by 4 per
// halving, and is below 1e-9 at step 1e-4.
TEST(GroundTruth, TetrahedronLinearOpacityMatchesClosedForm)
{
  const double aLo = 0.05, aHi = 0.45, unit = 0.8;
  std::vector<double> errors;
  for (double step : { 0.02, 0.01 })
  {
    const TetResult r = RenderTetrahedron({ step, aLo, aHi, unit, 1e-11, true });
    errors.push_back(r.worst);
    std::cout << "linear opacity, step " << step << ": max |alpha - closed form| " << r.worst
              << " over " << r.checked << " pixels\n";
    EXPECT_GT(r.checked, 40);
  }
  EXPECT_GT(errors[0] / errors[1], 3.5) << "O(step^2)";
  EXPECT_LT(errors[0] / errors[1], 4.5) << "O(step^2)";
  const TetResult fine = RenderTetrahedron({ 1e-4, aLo, aHi, unit, 1e-9, false });
  std::cout << "linear opacity, step 1e-4: max |alpha - closed form| " << fine.worst << " over "
            << fine.checked << " pixels\n";
  EXPECT_GT(fine.checked, 40);
}

// Every isoparametric cell reproduces a linear field exactly (the weights
// sum to one and interpolate the coordinates), so on the unit cube cut into
// any cell type, warped or not, the image is the closed form of a linear
// field, to within the midpoint rule's bound (the cube is the data bounds,
// so the steps end on its faces).
TEST(GroundTruth, ReproducesLinearFieldInEveryCellType)
{
  const V3 g{ 0.3, -0.2, 0.4 }; // s in [0.05, 0.95]: no clamping by the transfer function
  const double s0 = 0.25, aLo = 0.1, aHi = 0.5, unit = 0.6, step = 0.01;
  const Field linear = [&](const V3& p) { return s0 + Dot(g, p); };
  auto prop =
    Property({ { 0, aLo }, { 1, aHi } }, { { 0, 0.2, 0.4, 1.0 }, { 1, 0.2, 0.4, 1.0 } }, unit);
  auto cam = Perspective({ 2.1, 1.6, 2.7 }, { 0.5, 0.5, 0.5 }, 35);
  const int n = 16;
  const std::vector<std::pair<const char*, vtkSmartPointer<vtkDataSet>>> grids = {
    { "vtkImageData", ImageCube(3, linear) },
    { "vtkRectilinearGrid", RectilinearCube(linear) },
    { "warped vtkStructuredGrid", WarpedCube(3, linear) },
    { "hexahedra", Lattice(2, LatticeKind::Hexahedron, linear) },
    { "tetrahedra", Lattice(2, LatticeKind::Tetrahedron, linear) },
    { "wedges", Lattice(2, LatticeKind::Wedge, linear) },
    { "pyramids", Lattice(2, LatticeKind::Pyramid, linear) },
  };
  for (const auto& named : grids)
  {
    slvgt::Options opt;
    opt.step = step;
    const Image image = slvgt::Render(named.second, prop, cam, n, n, opt);
    double worst = 0;
    int hits = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const TestRay r = PixelRay(cam, n, n, i, j);
        double t0, t1, alpha = 0, bound = 1e-11;
        if (BoxChord(r, { 0, 0, 0 }, { 1, 1, 1 }, t0, t1))
        {
          const double a0 = aLo + (aHi - aLo) * linear(Axpy(t0, r.dir, r.origin));
          const double a1 = aLo + (aHi - aLo) * linear(Axpy(t1, r.dir, r.origin));
          alpha = 1 - std::exp(-LinearOpacityDepth(a0, a1, t1 - t0, unit));
          bound += MidpointErrorBound(a0, a1, t1 - t0, unit, step);
          hits += t1 - t0 > step;
        }
        const double got = image[4 * (size_t(j) * n + i) + 3];
        worst = std::max(worst, std::abs(got - alpha));
        EXPECT_NEAR(got, alpha, bound) << named.first << " pixel " << i << "," << j;
      }
    std::cout << named.first << ": max |alpha - closed form| " << worst << "\n";
    EXPECT_GT(hits, n * n / 4) << named.first;
  }
}

// The clip box and the depth limit cut rays exactly; early termination
// stops a ray within one step of the threshold.
TEST(GroundTruth, ClipBoxDepthLimitAndEarlyTermination)
{
  const double sigma = 1.2, step = 0.05;
  auto prop = Property({ { 0, 1 - std::exp(-sigma) }, { 1, 1 - std::exp(-sigma) } },
    { { 0, 1, 1, 1 }, { 1, 1, 1, 1 } }, 1.0);
  auto cube = ImageCube(2, [](const V3&) { return 0.5; });
  auto cam = Perspective({ 2.1, 1.6, 2.7 }, { 0.5, 0.5, 0.5 }, 35);
  const int n = 16;
  const double clip[6] = { 0.2, 0.7, -1, 2, 0.1, 0.9 };
  const V3 view = Unit(Sub({ 0.5, 0.5, 0.5 }, { 2.1, 1.6, 2.7 }));
  std::vector<double> depth(size_t(n) * n);
  for (size_t k = 0; k < depth.size(); ++k)
    depth[k] = k % 3 == 0 ? std::numeric_limits<double>::infinity() : 2.6 + 0.4 * (k % 5) / 4.0;

  slvgt::Options clipped, limited, early;
  clipped.step = limited.step = early.step = step;
  clipped.clipBox = clip;
  limited.viewDepthLimit = &depth;
  early.earlyTermination = 0.5;
  const Image a = slvgt::Render(cube, prop, cam, n, n, clipped);
  const Image b = slvgt::Render(cube, prop, cam, n, n, limited);
  const Image c = slvgt::Render(cube, prop, cam, n, n, early);
  const double stepAlpha = 1 - std::exp(-sigma * step);
  int cut = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const size_t pixel = size_t(j) * n + i;
      const TestRay r = PixelRay(cam, n, n, i, j);
      double t0, t1, u0, u1;
      const bool hit = BoxChord(r, { 0, 0, 0 }, { 1, 1, 1 }, t0, t1);
      const bool inClip = BoxChord(r, { 0.2, -1, 0.1 }, { 0.7, 2, 0.9 }, u0, u1);
      const double clipLength =
        hit && inClip ? std::max(0.0, std::min(t1, u1) - std::max(t0, u0)) : 0.0;
      EXPECT_NEAR(a[4 * pixel + 3], 1 - std::exp(-sigma * clipLength), 1e-11) << i << "," << j;
      const double tLimit = depth[pixel] / Dot(r.dir, view);
      const double limitedLength = hit ? std::max(0.0, std::min(t1, tLimit) - t0) : 0.0;
      cut += hit && tLimit < t1;
      EXPECT_NEAR(b[4 * pixel + 3], 1 - std::exp(-sigma * limitedLength), 1e-11) << i << "," << j;
      const double full = hit ? 1 - std::exp(-sigma * (t1 - t0)) : 0.0;
      if (full < 0.5)
        EXPECT_NEAR(c[4 * pixel + 3], full, 1e-11) << i << "," << j;
      else
        EXPECT_TRUE(c[4 * pixel + 3] >= 0.5 && c[4 * pixel + 3] < 0.5 + stepAlpha) << i << "," << j;
    }
  EXPECT_GT(cut, 20);
  EXPECT_GT(Covered(a), 20);
}

// ------------------------------------------------------------ convergence
TEST(GroundTruth, ConvergesOnWarpedStructuredGrid)
{
  auto grid = WarpedCube(6, SmoothField);
  auto prop = Ramp(0.1, 1.0, 0.05, 0.6, 0.5);
  auto cam = Perspective({ 2.0, 1.6, 2.8 }, { 0.5, 0.5, 0.5 }, 32);
  const double first = slvgt::DefaultStep(grid, {}) * 8;
  const Convergence c = Refine(grid, prop, cam, 16, {}, first, 6);
  Print("warped structured grid, 16x16", c);
  ExpectShrinking(c, 1e-5);
}

// The demo's grids intersect along curved surfaces inside the box: split
// steps converge under every policy, plain midpoint sampling only as O(step).
TEST(GroundTruth, ConvergesOnOverlapDemo)
{
  vtkNew<vtkScanlineOverlapSource> source;
  source->SetResolution(5);
  source->Update();
  auto prop = Ramp(0, 1.2, 0.02, 0.5, 0.5);
  auto cam = Perspective({ 2.6, 2.0, 3.6 }, { 0, 0, 0 }, 38);
  const double first = slvgt::DefaultStep(source->GetOutput(), {}) * 2;
  for (slvgt::Overlap policy :
    { slvgt::Overlap::Average, slvgt::Overlap::Priority, slvgt::Overlap::Sum })
  {
    slvgt::Options opt;
    opt.overlap = policy;
    const Convergence c = Refine(source->GetOutput(), prop, cam, 16, opt, first, 5);
    Print(("overlap demo, policy " + std::to_string(int(policy)) + ", split steps").c_str(), c);
    ExpectShrinking(c, 1e-5);
  }
  slvgt::Options plain;
  plain.splitAtDiscontinuities = false;
  const Convergence c = Refine(source->GetOutput(), prop, cam, 16, plain, first, 3);
  Print("overlap demo, policy 0, plain midpoint", c);
  EXPECT_GT(c.changes.back(), 1e-4) << "plain sampling is O(step) at the grids' boundaries";
  EXPECT_LT(c.changes[0] / c.changes[1], 3.0) << "plain sampling is O(step)";
}

// ------------------------------------------------------------ reference
// The reference integrates the same piecewise-linear field (linear in each
// tetrahedron) but holds colour and extinction constant on each segment (at
// the segment's mean scalar); the ground truth varies them per sample. They
// differ by that approximation only, O(cell size^2): halving the cells
// divides the difference by about 4.
TEST(GroundTruth, AgreesWithReferenceOnTetrahedra)
{
  auto prop =
    Property({ { 0, 0.0 }, { 1.2, 0.6 } }, { { 0, 0.1, 0.3, 1.0 }, { 1.2, 1.0, 0.5, 0.1 } }, 0.5);
  auto cam = Perspective({ 2.0, 1.6, 2.8 }, { 0.5, 0.5, 0.5 }, 32);
  const int n = 24;
  std::vector<double> diffs;
  for (int cells : { 4, 8 })
  {
    vtkNew<vtkDataSetTriangleFilter> tets;
    tets->SetInputData(WarpedCube(cells, SmoothField));
    tets->Update();
    vtkUnstructuredGrid* mesh = tets->GetOutput();
    Image truth, reference;
    const double tTruth = Millis([&] { truth = slvgt::Render(mesh, prop, cam, n, n, {}); });
    const double tRef = Millis([&] { reference = slvref::Render(mesh, prop, cam, n, n, {}); });
    diffs.push_back(MaxDiff(truth, reference));
    std::cout << mesh->GetNumberOfCells() << " tetrahedra, " << n << "x" << n
              << ": max |truth - reference| " << diffs.back() << " (truth " << tTruth
              << " ms, reference " << tRef << " ms)\n";
    EXPECT_GT(Covered(truth), n * n / 4);
    EXPECT_LT(diffs.back(), 1e-3);
  }
  EXPECT_LT(diffs[1], diffs[0] / 2.5);
}

// Two overlapping tetrahedral blocks: the policies combine as in the reference.
TEST(GroundTruth, AgreesWithReferenceUnderEveryPolicy)
{
  auto toTets = [](vtkDataSet* ds)
  {
    vtkNew<vtkDataSetTriangleFilter> tets;
    tets->SetInputData(ds);
    tets->Update();
    return vtkSmartPointer<vtkUnstructuredGrid>(tets->GetOutput());
  };
  auto coarse = toTets(WarpedCube(3, SmoothField));
  auto shifted = WarpedCube(5, SmoothField);
  vtkPoints* points = shifted->GetPoints();
  for (vtkIdType id = 0; id < points->GetNumberOfPoints(); ++id)
  {
    double p[3];
    points->GetPoint(id, p);
    points->SetPoint(id, 0.4 + 0.7 * p[0], 0.3 + 0.6 * p[1], 0.2 + 0.8 * p[2]);
  }
  SetPointField(shifted, [](const V3& p) { return 1.1 - SmoothField(p); });
  auto fine = toTets(shifted);
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetBlock(0, coarse);
  blocks->SetBlock(1, fine);
  auto prop =
    Property({ { 0, 0.0 }, { 1.2, 0.5 } }, { { 0, 0.1, 0.3, 1.0 }, { 1.2, 1.0, 0.5, 0.1 } }, 0.5);
  auto cam = Perspective({ 2.2, 1.8, 3.0 }, { 0.6, 0.5, 0.5 }, 34);
  const int n = 16;
  for (int policy = 0; policy < 3; ++policy)
    for (int rule = 0; rule < 2; ++rule)
    {
      if (policy != 1 && rule == 1)
        continue;
      slvgt::Options opt;
      opt.overlap = static_cast<slvgt::Overlap>(policy);
      opt.priority = static_cast<slvgt::PriorityRule>(rule);
      slvref::Options ref;
      ref.overlap = static_cast<slvref::Overlap>(policy);
      ref.priority = static_cast<slvref::PriorityRule>(rule);
      const Image truth = slvgt::Render(blocks, prop, cam, n, n, opt);
      const Image reference = slvref::Render(blocks, prop, cam, n, n, ref);
      const double diff = MaxDiff(truth, reference);
      std::cout << "two tetrahedral blocks, policy " << policy << " rule " << rule
                << ": max |truth - reference| " << diff << "\n";
      EXPECT_GT(Covered(truth), n * n / 4);
      EXPECT_LT(diff, 2e-3) << "policy " << policy << " rule " << rule;
    }
}

// Cell data is piecewise constant: the reference's homogeneous segments are
// exact for it, and so are the ground truth's steps split at every cell
// face, whatever the step. (Tetrahedra: planar faces in both models.)
TEST(GroundTruth, CellDataMatchesReferenceExactly)
{
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(WarpedCube(3, SmoothField));
  tets->Update();
  vtkUnstructuredGrid* mesh = tets->GetOutput();
  vtkNew<vtkDoubleArray> values;
  values->SetName("c");
  values->SetNumberOfTuples(mesh->GetNumberOfCells());
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    values->SetValue(c, 0.1 + 0.8 * std::abs(std::sin(1.7 * c)));
  mesh->GetCellData()->AddArray(values);
  auto prop = Ramp(0, 1, 0.05, 0.6, 0.5);
  auto cam = Perspective({ 2.0, 1.6, 2.8 }, { 0.5, 0.5, 0.5 }, 32);
  const int n = 16;
  slvgt::Options opt;
  opt.arrayName = "c";
  opt.cellData = true;
  opt.step = 0.1;
  slvref::Options ref;
  ref.arrayName = "c";
  ref.cellData = true;
  const Image truth = slvgt::Render(mesh, prop, cam, n, n, opt);
  const Image reference = slvref::Render(mesh, prop, cam, n, n, ref);
  const double diff = MaxDiff(truth, reference);
  std::cout << mesh->GetNumberOfCells()
            << " tetrahedra, cell data, step 0.1: max |truth - reference| " << diff << "\n";
  EXPECT_GT(Covered(truth), n * n / 4);
  EXPECT_LT(diff, 1e-9);
}

// Same camera model as the engine and the reference: a constant box, which
// all three integrate exactly, matches pixel for pixel.
TEST(GroundTruth, AlignsWithMapperRenderToImage)
{
  vtkNew<vtkImageData> box;
  box->SetDimensions(3, 3, 3);
  box->SetOrigin(-0.5, -0.4, -0.3);
  box->SetSpacing(0.5, 0.4, 0.3);
  SetPointField(box, [](const V3&) { return 0.5; });
  auto prop = Ramp(0, 1, 0.5, 0.5, 1.0);
  auto cam = Perspective({ 1.5, 1.1, 2.2 }, { 0, 0, 0 }, 35);
  const int w = 24, h = 20;

  vtkNew<vtkScanlineVolumeMapper> mapper;
  vtkNew<vtkVolume> volume;
  vtkNew<vtkRenderer> renderer;
  volume->SetMapper(mapper);
  volume->SetProperty(prop);
  mapper->SetEarlyTerminationOpacity(1.0);
  mapper->SetInputDataObject(box);
  renderer->GetActiveCamera()->DeepCopy(cam);
  vtkNew<vtkImageData> out;
  ASSERT_TRUE(mapper->RenderToImage(renderer, volume, w, h, out));
  auto* a = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
  ASSERT_NE(a, nullptr);
  const Image engine(a->GetPointer(0), a->GetPointer(0) + 4 * w * h);
  const Image truth = slvgt::Render(box, prop, cam, w, h, {});
  const double diff = MaxDiff(engine, truth);
  const double reference = MaxDiff(truth, slvref::Render(box, prop, cam, w, h, {}));
  std::cout << "constant box: max |engine - truth| " << diff << ", |reference - truth| "
            << reference << "\n";
  EXPECT_GT(Covered(truth), 50);
  EXPECT_LT(reference, 1e-12);
  // The engine works in float (depths, scalars, output): 8e-5 measured. A
  // ray offset by a fraction of a pixel changes silhouette pixels by > 1e-2.
  EXPECT_LT(diff, 5e-4);
}

// ------------------------------------------------------------ bad input
TEST(GroundTruth, BadInputGivesEmptyOrZeroImage)
{
  auto prop = Ramp(0, 1, 0.1, 0.5, 1.0);
  auto cam = Perspective({ 2, 2, 3 }, { 0.5, 0.5, 0.5 }, 30);
  const int n = 8;
  const Image zero(4 * n * n, 0.0);
  auto grid = WarpedCube(2, SmoothField);

  EXPECT_TRUE(slvgt::Render(grid, prop, cam, 0, n, {}).empty());
  EXPECT_TRUE(slvgt::Render(grid, prop, cam, n, -1, {}).empty());
  EXPECT_EQ(slvgt::Render(nullptr, prop, cam, n, n, {}), zero);
  EXPECT_EQ(slvgt::Render(grid, nullptr, cam, n, n, {}), zero);
  EXPECT_EQ(slvgt::Render(grid, prop, nullptr, n, n, {}), zero);

  vtkNew<vtkUnstructuredGrid> empty;
  EXPECT_EQ(slvgt::Render(empty, prop, cam, n, n, {}), zero);
  vtkNew<vtkMultiBlockDataSet> emptyBlocks;
  emptyBlocks->SetBlock(0, empty);
  emptyBlocks->SetBlock(2, nullptr);
  EXPECT_EQ(slvgt::Render(emptyBlocks, prop, cam, n, n, {}), zero);
  EXPECT_EQ(slvgt::DefaultStep(emptyBlocks, {}), 0.0);

  slvgt::Options missing;
  missing.arrayName = "no such array";
  EXPECT_EQ(slvgt::Render(grid, prop, cam, n, n, missing), zero);
  slvgt::Options cells;
  cells.cellData = true; // the grid has point data only
  EXPECT_EQ(slvgt::Render(grid, prop, cam, n, n, cells), zero);

  // Every point non-finite: every cell absent.
  auto blank = WarpedCube(2, [](const V3&) { return std::numeric_limits<double>::quiet_NaN(); });
  EXPECT_EQ(slvgt::Render(blank, prop, cam, n, n, {}), zero);
  // Every point IBlank = 0: every cell absent.
  vtkNew<vtkDoubleArray> iblank;
  iblank->SetName("IBlank");
  iblank->SetNumberOfTuples(grid->GetNumberOfPoints());
  iblank->Fill(0);
  auto hidden = WarpedCube(2, SmoothField);
  hidden->GetPointData()->AddArray(iblank);
  EXPECT_EQ(slvgt::Render(hidden, prop, cam, n, n, {}), zero);
  // One non-finite scalar leaves the other cells, and a finite image.
  auto holed = WarpedCube(2, SmoothField);
  holed->GetPointData()->GetScalars()->SetComponent(0, 0, std::nan(""));
  const Image image = slvgt::Render(holed, prop, cam, n, n, {});
  EXPECT_TRUE(std::all_of(image.begin(), image.end(), [](double v) { return std::isfinite(v); }));
  EXPECT_GT(Covered(image), 0);
}
