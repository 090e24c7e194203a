// Checks the reference integrator against closed-form results, so that it can
// in turn be trusted as the oracle for the renderer.
#include "OracleTestMeshes.h"
#include "vtkScanlineReference.h"

#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPartitionedDataSet.h>
#include <vtkPartitionedDataSetCollection.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkRectilinearGrid.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVolumeProperty.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace
{
using V3 = std::array<double, 3>;
using Field = std::function<double(double, double, double)>;

const double kTol = 1e-9;
const double kPi = 3.14159265358979323846;

vtkSmartPointer<vtkDoubleArray> NamedArray(const char* name, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}

// Point scalars "s" = f(x, y, z), made the active scalars.
void SetPointField(vtkDataSet* ds, const Field& f)
{
  auto s = NamedArray("s", ds->GetNumberOfPoints());
  for (vtkIdType id = 0; id < ds->GetNumberOfPoints(); ++id)
  {
    double p[3];
    ds->GetPoint(id, p);
    s->SetValue(id, f(p[0], p[1], p[2]));
  }
  ds->GetPointData()->SetScalars(s);
}

vtkSmartPointer<vtkImageData> Box(
  const V3& origin, const V3& spacing, int nx, int ny, int nz, const Field& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetOrigin(origin.data());
  image->SetSpacing(spacing.data());
  SetPointField(image, f);
  return image;
}

Field Constant(double v)
{
  return [v](double, double, double) { return v; };
}

vtkSmartPointer<vtkVolumeProperty> Property(
  const std::vector<std::array<double, 2>>& opacity, const std::vector<std::array<double, 4>>& rgb)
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
  prop->SetScalarOpacityUnitDistance(1.0);
  return prop;
}

// Constant opacity alpha and colour over [0, 1].
vtkSmartPointer<vtkVolumeProperty> ConstantProperty(double alpha, const V3& rgb)
{
  return Property({ { 0, alpha }, { 1, alpha } },
    { { 0, rgb[0], rgb[1], rgb[2] }, { 1, rgb[0], rgb[1], rgb[2] } });
}

double Sigma(double alpha)
{
  return -std::log(1 - alpha);
}

vtkSmartPointer<vtkCamera> Camera(const V3& pos, const V3& focal, const V3& up)
{
  auto cam = vtkSmartPointer<vtkCamera>::New();
  cam->SetPosition(pos.data());
  cam->SetFocalPoint(focal.data());
  cam->SetViewUp(up.data());
  return cam;
}

vtkSmartPointer<vtkCamera> Ortho(const V3& pos, const V3& focal, const V3& up, double scale)
{
  auto cam = Camera(pos, focal, up);
  cam->ParallelProjectionOn();
  cam->SetParallelScale(scale);
  return cam;
}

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
V3 Unit(const V3& a)
{
  const double n = std::sqrt(Dot(a, a));
  return { a[0] / n, a[1] / n, a[2] / n };
}
V3 Axpy(double s, const V3& x, const V3& y)
{
  return { s * x[0] + y[0], s * x[1] + y[1], s * x[2] + y[2] };
}

struct TestRay
{
  V3 origin, dir, view;
};

// The pixel ray exactly as the model defines it.
TestRay PixelRay(vtkCamera* cam, int w, int h, int i, int j)
{
  const V3 eye{ cam->GetPosition()[0], cam->GetPosition()[1], cam->GetPosition()[2] };
  const V3 focal{ cam->GetFocalPoint()[0], cam->GetFocalPoint()[1], cam->GetFocalPoint()[2] };
  const V3 view = Unit(Sub(focal, eye));
  V3 up{ cam->GetViewUp()[0], cam->GetViewUp()[1], cam->GetViewUp()[2] };
  up = Unit(Axpy(-Dot(up, view), view, up));
  const V3 right = Cross(view, up);
  const double x = i + 0.5 - w / 2.0, y = j + 0.5 - h / 2.0;
  if (cam->GetParallelProjection())
  {
    const double s = 2 * cam->GetParallelScale() / h;
    return { Axpy(y * s, up, Axpy(x * s, right, eye)), view, view };
  }
  const double f = (h / 2.0) / std::tan(cam->GetViewAngle() * kPi / 360.0);
  return { eye, Unit(Axpy(y, up, Axpy(x, right, Axpy(f, view, { 0, 0, 0 })))), view };
}

// Length of the ray's chord through an axis-aligned box, 0 when it misses.
double Chord(const TestRay& r, const V3& lo, const V3& hi)
{
  double t0 = 0, t1 = 1e300;
  for (int a = 0; a < 3; ++a)
  {
    double u = (lo[a] - r.origin[a]) / r.dir[a], v = (hi[a] - r.origin[a]) / r.dir[a];
    if (u > v)
      std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
  }
  return t1 > t0 ? t1 - t0 : 0.0;
}

const double* Pixel(const std::vector<double>& image, int w, int i, int j)
{
  return &image[4 * (size_t(j) * w + i)];
}

// Every pixel of a constant box: alpha = 1 - exp(-sigma L), colour = rgb * alpha.
void ExpectConstantBox(const std::vector<double>& image, vtkCamera* cam, int w, int h, const V3& lo,
  const V3& hi, double sigma, const V3& rgb, int* hitPixels = nullptr)
{
  int hits = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
    {
      const double L = Chord(PixelRay(cam, w, h, i, j), lo, hi);
      const double alpha = 1 - std::exp(-sigma * L);
      const double* px = Pixel(image, w, i, j);
      hits += L > 0;
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(px[c], rgb[c] * alpha, kTol) << "pixel " << i << "," << j;
      ASSERT_NEAR(px[3], alpha, kTol) << "pixel " << i << "," << j;
    }
  if (hitPixels)
    *hitPixels = hits;
}

void ExpectSameImage(const std::vector<double>& a, const std::vector<double>& b, double tol)
{
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k)
    ASSERT_NEAR(a[k], b[k], tol) << "value " << k;
}

// Front-to-back compositing of homogeneous pieces {sigma, L, r, g, b}.
std::array<double, 4> Composite(const std::vector<std::array<double, 5>>& pieces)
{
  std::array<double, 4> out{ 0, 0, 0, 0 };
  for (const auto& p : pieces)
  {
    const double a = 1 - std::exp(-p[0] * p[1]);
    for (int c = 0; c < 3; ++c)
      out[c] += (1 - out[3]) * p[2 + c] * a;
    out[3] += (1 - out[3]) * a;
  }
  return out;
}

void ExpectPixel(const double* px, const std::array<double, 4>& expected, double tol)
{
  for (int c = 0; c < 4; ++c)
    EXPECT_NEAR(px[c], expected[c], tol) << "channel " << c;
}

// ------------------------------------------------------------- meshes
using slvoracle::LatticeKind;

// The shared lattice (OracleTestMeshes.h) with constant point scalars.
vtkSmartPointer<vtkUnstructuredGrid> Lattice(int n, LatticeKind kind, double value)
{
  auto grid = slvoracle::Lattice(n, kind);
  SetPointField(grid, Constant(value));
  return grid;
}

// The unit cube as an n^3 structured grid with interior nodes displaced, so
// that its hexahedra have warped faces while the union stays the cube.
vtkSmartPointer<vtkStructuredGrid> WarpedGrid(int n, double value)
{
  vtkNew<vtkPoints> points;
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
      {
        const bool interior = i > 0 && i < n && j > 0 && j < n && k > 0 && k < n;
        const double d = interior ? 0.15 / n : 0.0;
        points->InsertNextPoint(double(i) / n + d * std::sin(1.0 + i * 7 + j * 3 + k),
          double(j) / n + d * std::sin(2.0 + i + j * 5 + k * 11),
          double(k) / n + d * std::sin(3.0 + i * 13 + j + k * 2));
      }
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  grid->SetDimensions(n + 1, n + 1, n + 1);
  grid->SetPoints(points);
  SetPointField(grid, Constant(value));
  return grid;
}

vtkSmartPointer<vtkRectilinearGrid> Rectilinear(const std::vector<double>& coords, double value)
{
  auto axis = [&]()
  {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    for (double x : coords)
      a->InsertNextValue(x);
    return a;
  };
  auto grid = vtkSmartPointer<vtkRectilinearGrid>::New();
  const int n = static_cast<int>(coords.size());
  grid->SetDimensions(n, n, n);
  grid->SetXCoordinates(axis());
  grid->SetYCoordinates(axis());
  grid->SetZCoordinates(axis());
  SetPointField(grid, Constant(value));
  return grid;
}

vtkSmartPointer<vtkMultiBlockDataSet> Blocks(const std::vector<vtkDataObject*>& parts)
{
  auto mb = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  for (size_t b = 0; b < parts.size(); ++b)
    mb->SetBlock(static_cast<unsigned int>(b), parts[b]);
  return mb;
}

const V3 kRgb{ 1.0, 0.5, 0.25 };
} // namespace

// ------------------------------------------------------------- analytic
TEST(ReferenceIntegrator, AnalyticSlabOrthographic)
{
  // A 2 x 1 x 1 box seen along z (chord 1) and along x (chord 2).
  auto box = Box({ 0, 0, 0 }, { 1, 1, 1 }, 3, 2, 2, Constant(0.5));
  auto prop = ConstantProperty(0.3, kRgb);
  const int w = 16, h = 16;
  for (auto cam : { Ortho({ 1, 0.5, 5 }, { 1, 0.5, 0.5 }, { 0, 1, 0 }, 1.5),
         Ortho({ 6, 0.5, 0.5 }, { 1, 0.5, 0.5 }, { 0, 0, 1 }, 1.5) })
  {
    const auto image = slvref::Render(box, prop, cam, w, h, {});
    int hitPixels = 0;
    ExpectConstantBox(image, cam, w, h, { 0, 0, 0 }, { 2, 1, 1 }, Sigma(0.3), kRgb, &hitPixels);
    EXPECT_GT(hitPixels, 20);
    EXPECT_LT(hitPixels, w * h); // some pixels miss and must stay 0
  }
}

TEST(ReferenceIntegrator, AnalyticBoxPerspective)
{
  auto box = Box({ 0, 0, 0 }, { 0.5, 0.5, 0.5 }, 3, 3, 3, Constant(0.5));
  auto prop = ConstantProperty(0.6, kRgb);
  const int w = 32, h = 24;
  // Oblique view, view-up not orthogonal to the view direction.
  auto cam = Camera({ 2.3, 1.9, 3.1 }, { 0.5, 0.5, 0.5 }, { 0.1, 1, 0.2 });
  cam->SetViewAngle(35);
  const auto image = slvref::Render(box, prop, cam, w, h, {});
  int hitPixels = 0;
  ExpectConstantBox(image, cam, w, h, { 0, 0, 0 }, { 1, 1, 1 }, Sigma(0.6), kRgb, &hitPixels);
  EXPECT_GT(hitPixels, 50);

  // The central pixel, spelled out.
  const double L = Chord(PixelRay(cam, w, h, w / 2, h / 2), { 0, 0, 0 }, { 1, 1, 1 });
  ASSERT_GT(L, 1.0);
  EXPECT_NEAR(Pixel(image, w, w / 2, h / 2)[3], 1 - std::exp(-Sigma(0.6) * L), kTol);
}

TEST(ReferenceIntegrator, GrayTransferFunction)
{
  auto box = Box({ 0, 0, 0 }, { 1, 1, 1 }, 2, 2, 2, Constant(0.5));
  auto prop = ConstantProperty(0.4, kRgb);
  vtkNew<vtkPiecewiseFunction> gray;
  gray->AddPoint(0, 0.7);
  gray->AddPoint(1, 0.7);
  prop->SetColor(gray);
  ASSERT_EQ(prop->GetColorChannels(), 1);
  auto cam = Ortho({ 0.5, 0.5, 4 }, { 0.5, 0.5, 0.5 }, { 0, 1, 0 }, 1);
  const auto image = slvref::Render(box, prop, cam, 16, 16, {});
  ExpectConstantBox(image, cam, 16, 16, { 0, 0, 0 }, { 1, 1, 1 }, Sigma(0.4), { 0.7, 0.7, 0.7 });
}

TEST(ReferenceIntegrator, QuadSplitFollowsTheCornersCoordinates)
{
  // One voxel, s = 1 at point 1 = (1,0,0) only, seen along z. The face z=0 is
  // a square: equal diagonals, so the split runs through its least corner in
  // (x, y, z) order, (0,0,0), to (1,1,0); there s = max(x - y, 0), the far
  // face has s = 0, hence the ray's homogeneous value is half of that.
  auto box = Box({ 0, 0, 0 }, { 1, 1, 1 }, 2, 2, 2, Constant(0));
  vtkDataArray::SafeDownCast(box->GetPointData()->GetScalars())->SetComponent(1, 0, 1.0);
  auto prop = Property({ { 0, 0 }, { 1, 0.8 } }, { { 0, 1, 1, 1 }, { 1, 1, 1, 1 } });
  auto cam = Ortho({ 0.5, 0.5, -4 }, { 0.5, 0.5, 0.5 }, { 0, 1, 0 }, 0.5);
  const int w = 8, h = 8;
  const auto image = slvref::Render(box, prop, cam, w, h, {});
  int lit = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
    {
      const TestRay r = PixelRay(cam, w, h, i, j);
      const double s = 0.5 * std::max(r.origin[0] - r.origin[1], 0.0);
      lit += s > 0;
      ASSERT_NEAR(Pixel(image, w, i, j)[3], 1 - std::exp(-Sigma(0.8 * s)), kTol)
        << "pixel " << i << "," << j;
    }
  EXPECT_GT(lit, 10);

  // The same cube as a hexahedron whose smallest id on the face z=0 sits at
  // (1,0,0): the IDs do not move the split, still (0,0)-(1,1); with s = 1 at
  // (0,0,0) that gives s = 1 - max(x, y) there.
  const double corners[8][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 }, { 0, 0, 0 }, { 0, 0, 1 },
    { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
  vtkNew<vtkPoints> points;
  for (const auto& c : corners)
    points->InsertNextPoint(c);
  auto hex = vtkSmartPointer<vtkUnstructuredGrid>::New();
  hex->SetPoints(points);
  const vtkIdType conn[8] = { 3, 0, 2, 1, 4, 5, 6, 7 };
  hex->InsertNextCell(VTK_HEXAHEDRON, 8, conn);
  SetPointField(hex, [](double x, double y, double z) { return x + y + z == 0 ? 1.0 : 0.0; });
  const auto image2 = slvref::Render(hex, prop, cam, w, h, {});
  lit = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
    {
      const TestRay r = PixelRay(cam, w, h, i, j);
      const double s = 0.5 * std::max(1 - std::max(r.origin[0], r.origin[1]), 0.0);
      lit += s > 0;
      ASSERT_NEAR(Pixel(image2, w, i, j)[3], 1 - std::exp(-Sigma(0.8 * s)), kTol)
        << "pixel " << i << "," << j;
    }
  EXPECT_GT(lit, 10);

  // A prism on the parallelogram (0,0) (2,0) (3,1) (1,1): the shorter
  // diagonal is (2,0)-(1,1), so with s = 1 at (0,0,0) the face z=0 has
  // s = max(1 - (x + y) / 2, 0) (through the other diagonal it would be
  // 1 - (x - y) / 2 on the triangle at the origin).
  const double slanted[8][3] = { { 0, 0, 0 }, { 2, 0, 0 }, { 3, 1, 0 }, { 1, 1, 0 }, { 0, 0, 1 },
    { 2, 0, 1 }, { 3, 1, 1 }, { 1, 1, 1 } };
  vtkNew<vtkPoints> sp;
  for (const auto& c : slanted)
    sp->InsertNextPoint(c);
  auto prism = vtkSmartPointer<vtkUnstructuredGrid>::New();
  prism->SetPoints(sp);
  const vtkIdType sconn[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
  prism->InsertNextCell(VTK_HEXAHEDRON, 8, sconn);
  SetPointField(prism, [](double x, double y, double z) { return x + y + z == 0 ? 1.0 : 0.0; });
  // Off the pixel grid by 0.03, so that no ray runs along an edge.
  auto wide = Ortho({ 1.53, 0.5, -4 }, { 1.53, 0.5, 0.5 }, { 0, 1, 0 }, 0.5);
  const int ws = 24;
  const auto image3 = slvref::Render(prism, prop, wide, ws, h, {});
  lit = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < ws; ++i)
    {
      const TestRay r = PixelRay(wide, ws, h, i, j);
      const double x = r.origin[0], y = r.origin[1];
      const bool inside = y > 0 && y < 1 && x > y && x < y + 2;
      const double s = inside ? 0.5 * std::max(1 - 0.5 * (x + y), 0.0) : 0.0;
      lit += s > 0;
      ASSERT_NEAR(Pixel(image3, ws, i, j)[3], 1 - std::exp(-Sigma(0.8 * s)), kTol)
        << "pixel " << i << "," << j;
    }
  EXPECT_GT(lit, 10);
}

// ------------------------------------------------------------- meshes
TEST(ReferenceIntegrator, MeshInvariance)
{
  auto prop = ConstantProperty(0.5, kRgb);
  auto cam = Camera({ 1.9, 2.2, 2.7 }, { 0.5, 0.45, 0.5 }, { 0, 1, 0 });
  cam->SetViewAngle(40);
  const int w = 24, h = 24;
  slvref::Options opt;
  opt.arrayName = "s";
  const auto single =
    slvref::Render(Box({ 0, 0, 0 }, { 1, 1, 1 }, 2, 2, 2, Constant(0.5)), prop, cam, w, h, opt);
  ExpectConstantBox(single, cam, w, h, { 0, 0, 0 }, { 1, 1, 1 }, Sigma(0.5), kRgb);

  std::vector<vtkSmartPointer<vtkDataSet>> meshes = {
    Box({ 0, 0, 0 }, { 0.25, 0.25, 0.25 }, 5, 5, 5, Constant(0.5)),
    Rectilinear({ 0, 0.1, 0.45, 0.8, 1 }, 0.5),
    WarpedGrid(4, 0.5),
    Lattice(4, LatticeKind::Hexahedron, 0.5),
    Lattice(3, LatticeKind::Tetrahedron, 0.5),
    Lattice(3, LatticeKind::Wedge, 0.5),
    Lattice(2, LatticeKind::Pyramid, 0.5),
  };
  for (size_t m = 0; m < meshes.size(); ++m)
  {
    SCOPED_TRACE("mesh " + std::to_string(m));
    ExpectSameImage(slvref::Render(meshes[m], prop, cam, w, h, opt), single, kTol);
  }
}

// ------------------------------------------------------------- linear field
namespace
{
// s = x on [0,1]^3 with n cells along x, seen along +x by an orthographic camera.
struct LinearScene
{
  int n = 16;
  vtkSmartPointer<vtkVolumeProperty> prop =
    Property({ { 0, 0 }, { 1, 0.5 } }, { { 0, 0, 0, 1 }, { 1, 1, 0, 0 } });
  vtkSmartPointer<vtkCamera> cam = Ortho({ -5, 0.5, 0.5 }, { 0.5, 0.5, 0.5 }, { 0, 1, 0 }, 0.3);

  vtkSmartPointer<vtkImageData> PointData() const
  {
    return Box(
      { 0, 0, 0 }, { 1.0 / n, 1, 1 }, n + 1, 2, 2, [](double x, double, double) { return x; });
  }

  // The model on this mesh: one homogeneous segment per cell at its mean value.
  std::array<double, 4> Expected() const
  {
    std::vector<std::array<double, 5>> pieces;
    for (int k = 0; k < n; ++k)
    {
      const double s = (k + 0.5) / n;
      pieces.push_back({ Sigma(0.5 * s), 1.0 / n, s, 0, 1 - s });
    }
    return Composite(pieces);
  }
};
}

TEST(ReferenceIntegrator, LinearFieldAlongRay)
{
  const LinearScene scene;
  const int w = 8, h = 8;
  const auto image = slvref::Render(scene.PointData(), scene.prop, scene.cam, w, h, {});
  const auto expected = scene.Expected();
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      ExpectPixel(Pixel(image, w, i, j), expected, 1e-12);

  // Continuous limit: tau = integral of -ln(1 - x/2) over [0,1] = 1 - ln 2,
  // so alpha = 1 - 2/e; the per-cell midpoint rule is O(1/n^2) away.
  EXPECT_NEAR(Pixel(image, w, 3, 3)[3], 1 - 2 / std::exp(1.0), 1e-3);

  // Reverse direction: the same cells composited in the opposite order.
  auto back = Ortho({ 6, 0.5, 0.5 }, { 0.5, 0.5, 0.5 }, { 0, 1, 0 }, 0.3);
  const auto reversed = slvref::Render(scene.PointData(), scene.prop, back, w, h, {});
  std::vector<std::array<double, 5>> pieces;
  for (int k = scene.n - 1; k >= 0; --k)
  {
    const double s = (k + 0.5) / scene.n;
    pieces.push_back({ Sigma(0.5 * s), 1.0 / scene.n, s, 0, 1 - s });
  }
  ExpectPixel(Pixel(reversed, w, 4, 4), Composite(pieces), 1e-12);
}

TEST(ReferenceIntegrator, LinearFieldDenseQuadrature)
{
  // Oblique perspective rays through s = x + 2y - z on a tetrahedral mesh:
  // linear fields are reproduced exactly, so refining the mesh must converge
  // to the continuous integral, computed here by dense quadrature.
  const Field f = [](double x, double y, double z) { return 0.25 * (x + 2 * y - z + 1); };
  auto prop = Property({ { 0, 0 }, { 1, 0.9 } }, { { 0, 1, 1, 1 }, { 1, 1, 1, 1 } });
  auto cam = Camera({ 2.1, 1.7, 2.9 }, { 0.5, 0.5, 0.5 }, { 0, 1, 0 });
  cam->SetViewAngle(25);
  const int w = 16, h = 16, i = 8, j = 7;
  const TestRay ray = PixelRay(cam, w, h, i, j);
  double t0 = 0, t1 = 1e300;
  for (int a = 0; a < 3; ++a)
  {
    double u = -ray.origin[a] / ray.dir[a], v = (1 - ray.origin[a]) / ray.dir[a];
    t0 = std::max(t0, std::min(u, v));
    t1 = std::min(t1, std::max(u, v));
  }
  ASSERT_GT(t1 - t0, 0.5);
  const int steps = 20000;
  double tau = 0;
  for (int k = 0; k < steps; ++k)
  {
    const V3 p = Axpy(t0 + (k + 0.5) * (t1 - t0) / steps, ray.dir, ray.origin);
    tau += Sigma(0.9 * f(p[0], p[1], p[2])) * (t1 - t0) / steps;
  }
  const double exact = 1 - std::exp(-tau);

  double previous = 1;
  for (int n : { 2, 4, 8 })
  {
    auto mesh = Lattice(n, LatticeKind::Tetrahedron, 0);
    SetPointField(mesh, f);
    const double alpha = Pixel(slvref::Render(mesh, prop, cam, w, h, {}), w, i, j)[3];
    const double error = std::abs(alpha - exact);
    EXPECT_LT(error, 2e-3 / (n * n)) << "n = " << n;
    EXPECT_LT(error, previous);
    previous = error;
  }
}

TEST(ReferenceIntegrator, CellDataMatchesCellMeans)
{
  // Cell scalars equal to the cell-centre x reproduce the point-data result.
  const LinearScene scene;
  auto mesh = scene.PointData();
  auto cs = NamedArray("c", mesh->GetNumberOfCells());
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    cs->SetValue(c, (c % scene.n + 0.5) / scene.n);
  mesh->GetCellData()->AddArray(cs);
  slvref::Options opt;
  opt.arrayName = "c";
  opt.cellData = true;
  const auto image = slvref::Render(mesh, scene.prop, scene.cam, 8, 8, opt);
  ExpectPixel(Pixel(image, 8, 2, 5), scene.Expected(), 1e-12);
}

// ------------------------------------------------------------- overlap
namespace
{
// A = [0,1]^3 and B = [0.5,1.5] x [0,1]^2.
vtkSmartPointer<vtkImageData> BoxA(double value, double spacing = 0.5)
{
  const int n = static_cast<int>(std::lround(1 / spacing)) + 1;
  return Box({ 0, 0, 0 }, { spacing, spacing, spacing }, n, n, n, Constant(value));
}
vtkSmartPointer<vtkImageData> BoxB(double value, double spacing = 0.5)
{
  const int n = static_cast<int>(std::lround(1 / spacing)) + 1;
  return Box({ 0.5, 0, 0 }, { spacing, spacing, spacing }, n, n, n, Constant(value));
}
}

TEST(ReferenceIntegrator, OverlapOfEqualBoxesIsTheUnion)
{
  auto prop = ConstantProperty(0.5, kRgb);
  auto cam = Camera({ 2.6, 1.8, 2.4 }, { 0.75, 0.5, 0.5 }, { 0, 1, 0 });
  const int w = 24, h = 16;
  auto pair = Blocks({ BoxA(0.5), BoxB(0.5, 0.25) });
  auto unionBox = Box({ 0, 0, 0 }, { 0.5, 0.5, 0.5 }, 4, 3, 3, Constant(0.5));
  const auto expected = slvref::Render(unionBox, prop, cam, w, h, {});
  ExpectConstantBox(expected, cam, w, h, { 0, 0, 0 }, { 1.5, 1, 1 }, Sigma(0.5), kRgb);

  for (auto rule : { slvref::PriorityRule::FinestCell, slvref::PriorityRule::BlockOrder })
    for (auto mode : { slvref::Overlap::Average, slvref::Overlap::Priority })
    {
      slvref::Options opt;
      opt.overlap = mode;
      opt.priority = rule;
      ExpectSameImage(slvref::Render(pair, prop, cam, w, h, opt), expected, kTol);
    }
}

TEST(ReferenceIntegrator, SumAddsExtinction)
{
  auto prop = ConstantProperty(0.4, kRgb);
  auto pair = Blocks({ BoxA(0.5), BoxB(0.5) });
  auto cam = Ortho({ 0.75, 0.5, 4 }, { 0.75, 0.5, 0.5 }, { 0, 1, 0 }, 1);
  const int w = 32, h = 16;
  slvref::Options opt;
  opt.overlap = slvref::Overlap::Sum;
  const auto image = slvref::Render(pair, prop, cam, w, h, opt);
  int overlapPixels = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
    {
      const TestRay r = PixelRay(cam, w, h, i, j);
      const double x = r.origin[0], y = r.origin[1];
      const bool inY = y > 0 && y < 1;
      const int layers = inY ? (x > 0 && x < 1) + (x > 0.5 && x < 1.5) : 0;
      overlapPixels += layers == 2;
      const double alpha = 1 - std::exp(-layers * Sigma(0.4));
      const std::array<double, 4> expected{ kRgb[0] * alpha, kRgb[1] * alpha, kRgb[2] * alpha,
        alpha };
      ExpectPixel(Pixel(image, w, i, j), expected, kTol);
    }
  EXPECT_GT(overlapPixels, 10);
}

TEST(ReferenceIntegrator, OverlapRules)
{
  // A (fine, s = 0.2) and B (coarse, s = 0.8) seen along +x: A alone on
  // [0,0.5], both on [0.5,1], B alone on [1,1.5].
  auto prop = Property({ { 0, 0 }, { 1, 0.8 } }, { { 0, 0, 0, 1 }, { 1, 1, 0, 0 } });
  auto cam = Ortho({ -5, 0.5, 0.5 }, { 0.5, 0.5, 0.5 }, { 0, 1, 0 }, 0.3);
  auto piece = [](double s, double L) {
    return std::array<double, 5>{ Sigma(0.8 * s), L, s, 0, 1 - s };
  };
  auto pixel = [&](vtkDataObject* input, slvref::Overlap mode, slvref::PriorityRule rule)
  {
    slvref::Options opt;
    opt.overlap = mode;
    opt.priority = rule;
    const auto image = slvref::Render(input, prop, cam, 8, 8, opt);
    return std::array<double, 4>{ image[4 * 27], image[4 * 27 + 1], image[4 * 27 + 2],
      image[4 * 27 + 3] };
  };
  auto a = BoxA(0.2, 0.25), b = BoxB(0.8, 0.5);
  auto ab = Blocks({ a, b }), ba = Blocks({ b, a });
  const auto fine = Composite({ piece(0.2, 1.0), piece(0.8, 0.5) });
  const auto bFirst = Composite({ piece(0.2, 0.5), piece(0.8, 1.0) });
  const auto average = Composite({ piece(0.2, 0.5), piece(0.5, 0.5), piece(0.8, 0.5) });
  const double sigmaSum = Sigma(0.16) + Sigma(0.64);
  const double sumR = Sigma(0.64) * 0.8 / sigmaSum + Sigma(0.16) * 0.2 / sigmaSum;
  const auto sum =
    Composite({ piece(0.2, 0.5), { sigmaSum, 0.5, sumR, 0, 1 - sumR }, piece(0.8, 0.5) });

  using slvref::Overlap;
  using slvref::PriorityRule;
  for (auto input : { ab.Get(), ba.Get() })
  {
    ExpectPixel(pixel(input, Overlap::Priority, PriorityRule::FinestCell).data(), fine, 1e-12);
    ExpectPixel(pixel(input, Overlap::Average, PriorityRule::FinestCell).data(), average, 1e-12);
    ExpectPixel(pixel(input, Overlap::Sum, PriorityRule::FinestCell).data(), sum, 1e-12);
  }
  ExpectPixel(pixel(ba, Overlap::Priority, PriorityRule::BlockOrder).data(), bFirst, 1e-12);
  ExpectPixel(pixel(ab, Overlap::Priority, PriorityRule::BlockOrder).data(), fine, 1e-12);
}

TEST(ReferenceIntegrator, BlockFieldBetweenItsOwnHits)
{
  // A = one cell with s = x, B = constant 0.2; along +x, B's entry at x = 0.5
  // splits A's cell but A's value there is still interpolated from x=0 and x=1.
  auto prop = Property({ { 0, 0 }, { 1, 0.8 } }, { { 0, 0, 0, 1 }, { 1, 1, 0, 0 } });
  auto cam = Ortho({ -5, 0.5, 0.5 }, { 0.5, 0.5, 0.5 }, { 0, 1, 0 }, 0.3);
  auto a = Box({ 0, 0, 0 }, { 1, 1, 1 }, 2, 2, 2, [](double x, double, double) { return x; });
  auto b = BoxB(0.2);
  auto piece = [](double s, double L) {
    return std::array<double, 5>{ Sigma(0.8 * s), L, s, 0, 1 - s };
  };
  const auto image = slvref::Render(Blocks({ a, b }), prop, cam, 8, 8, {});
  const auto expected =
    Composite({ piece(0.25, 0.5), piece(0.5 * (0.75 + 0.2), 0.5), piece(0.2, 0.5) });
  ExpectPixel(&image[4 * 27], expected, 1e-12);
}

TEST(ReferenceIntegrator, PartitionedCollectionMatchesMultiBlock)
{
  auto prop = ConstantProperty(0.4, kRgb);
  auto cam = Camera({ 2.6, 1.8, 2.4 }, { 0.75, 0.5, 0.5 }, { 0, 1, 0 });
  auto a = BoxA(0.3), b = BoxB(0.7);
  vtkNew<vtkPartitionedDataSetCollection> pdc;
  vtkNew<vtkPartitionedDataSet> p0, p1;
  p0->SetPartition(0, a);
  p1->SetPartition(0, vtkSmartPointer<vtkImageData>::New()); // empty: skipped
  p1->SetPartition(1, b);
  pdc->SetPartitionedDataSet(0, p0);
  pdc->SetPartitionedDataSet(1, p1);
  slvref::Options opt;
  opt.overlap = slvref::Overlap::Sum;
  const auto expected = slvref::Render(Blocks({ a, b }), prop, cam, 16, 16, opt);
  ExpectSameImage(slvref::Render(pdc, prop, cam, 16, 16, opt), expected, 0);
  EXPECT_GT(*std::max_element(expected.begin(), expected.end()), 0.1);
}

// ------------------------------------------------------------- ray limits
TEST(ReferenceIntegrator, ViewDepthLimit)
{
  // Unit box seen from z = 5: the front face is at view depth 4.
  auto box = Box({ 0, 0, 0 }, { 0.25, 0.25, 0.25 }, 5, 5, 5, Constant(0.5));
  auto prop = ConstantProperty(0.7, kRgb);
  const int w = 16, h = 16;
  std::vector<double> depth(w * h, 4.6);
  depth[0] = 3.0;                                     // in front of the volume
  depth[1] = std::numeric_limits<double>::infinity(); // no geometry
  slvref::Options opt;
  opt.viewDepthLimit = &depth;

  auto ortho = Ortho({ 0.5, 0.5, 5 }, { 0.5, 0.5, 0.5 }, { 0, 1, 0 }, 0.4);
  const auto image = slvref::Render(box, prop, ortho, w, h, opt);
  const double cut = 1 - std::exp(-Sigma(0.7) * 0.6), full = 1 - std::exp(-Sigma(0.7));
  EXPECT_NEAR(Pixel(image, w, 0, 0)[3], 0.0, kTol);
  EXPECT_NEAR(Pixel(image, w, 1, 0)[3], full, kTol);
  for (int k = 2; k < w * h; ++k)
    ASSERT_NEAR(image[4 * k + 3], cut, kTol) << "pixel " << k;

  // Perspective: depth is along the view direction, not along the ray.
  auto persp = Camera({ 0.5, 0.5, 5 }, { 0.5, 0.5, 0.5 }, { 0, 1, 0 });
  persp->SetViewAngle(8);
  const auto image2 = slvref::Render(box, prop, persp, w, h, opt);
  const TestRay r = PixelRay(persp, w, h, 3, 12);
  const double L = 0.6 / Dot(r.dir, r.view);
  ASSERT_GT(L, 0.6 + 1e-5);
  EXPECT_NEAR(Pixel(image2, w, 3, 12)[3], 1 - std::exp(-Sigma(0.7) * L), kTol);
}

TEST(ReferenceIntegrator, ViewDepthLimitCutsInsideACell)
{
  // s = x seen from x = -5: depth = x + 5. The cut at x = 0.5 + 0.3/16 ends
  // the ray inside cell 8, whose piece uses the value interpolated at the cut.
  const LinearScene scene;
  const double h = 1.0 / scene.n, xCut = 0.5 + 0.3 * h;
  std::vector<double> depth(16, xCut + 5);
  slvref::Options opt;
  opt.viewDepthLimit = &depth;
  const auto image = slvref::Render(scene.PointData(), scene.prop, scene.cam, 4, 4, opt);
  std::vector<std::array<double, 5>> pieces;
  for (int k = 0; k < scene.n / 2; ++k)
  {
    const double s = (k + 0.5) * h;
    pieces.push_back({ Sigma(0.5 * s), h, s, 0, 1 - s });
  }
  const double s = 0.5 * (0.5 + xCut);
  pieces.push_back({ Sigma(0.5 * s), xCut - 0.5, s, 0, 1 - s });
  ExpectPixel(Pixel(image, 4, 2, 1), Composite(pieces), 1e-12);
}

TEST(ReferenceIntegrator, EarlyTermination)
{
  const LinearScene scene;
  auto prop = ConstantProperty(0.999, kRgb);
  slvref::Options opt;
  opt.earlyTermination = 0.95;
  const auto image = slvref::Render(scene.PointData(), prop, scene.cam, 4, 4, opt);
  // Each cell keeps 0.001^(1/16) of the light; the ray stops after the first
  // cell that brings the accumulated opacity to 0.95 (the full chord gives 0.999).
  const double keep = std::pow(0.001, 1.0 / scene.n);
  double transmit = 1;
  while (1 - transmit < 0.95)
    transmit *= keep;
  EXPECT_NEAR(Pixel(image, 4, 1, 2)[3], 1 - transmit, 1e-12);
  EXPECT_LT(Pixel(image, 4, 1, 2)[3], 0.99);
}

// ------------------------------------------------------------- blanking
namespace
{
// Two unit cells along x seen along x: each present cell adds a chord of 1.
double TwoCellAlpha(vtkDataSet* ds, const slvref::Options& opt = {})
{
  auto prop = ConstantProperty(0.5, kRgb);
  auto cam = Ortho({ -5, 0.5, 0.5 }, { 0.5, 0.5, 0.5 }, { 0, 1, 0 }, 0.3);
  return slvref::Render(ds, prop, cam, 4, 4, opt)[4 * 5 + 3];
}
}

TEST(ReferenceIntegrator, BlankedAndInvalidCells)
{
  const double one = 1 - std::exp(-Sigma(0.5)), two = 1 - std::exp(-2 * Sigma(0.5));
  auto fresh = [] { return Box({ 0, 0, 0 }, { 1, 1, 1 }, 3, 2, 2, Constant(0.5)); };
  EXPECT_NEAR(TwoCellAlpha(fresh()), two, kTol);

  auto hiddenCell = fresh();
  auto cellGhost = vtkSmartPointer<vtkUnsignedCharArray>::New();
  cellGhost->SetName(vtkDataSetAttributes::GhostArrayName());
  cellGhost->SetNumberOfTuples(2);
  cellGhost->SetValue(0, 0);
  cellGhost->SetValue(1, vtkDataSetAttributes::HIDDENCELL);
  hiddenCell->GetCellData()->AddArray(cellGhost);
  EXPECT_NEAR(TwoCellAlpha(hiddenCell), one, kTol);

  // A hidden middle cell: the ray still crosses both of its faces, yet the
  // segment between them is not covered.
  auto three = Box({ 0, 0, 0 }, { 1, 1, 1 }, 4, 2, 2, Constant(0.5));
  auto middleGhost = vtkSmartPointer<vtkUnsignedCharArray>::New();
  middleGhost->SetName(vtkDataSetAttributes::GhostArrayName());
  middleGhost->SetNumberOfTuples(3);
  middleGhost->FillValue(0);
  middleGhost->SetValue(1, vtkDataSetAttributes::HIDDENCELL);
  three->GetCellData()->AddArray(middleGhost);
  EXPECT_NEAR(TwoCellAlpha(three), two, kTol);

  auto hiddenPoint = fresh();
  auto pointGhost = vtkSmartPointer<vtkUnsignedCharArray>::New();
  pointGhost->SetName(vtkDataSetAttributes::GhostArrayName());
  pointGhost->SetNumberOfTuples(12);
  pointGhost->FillValue(0);
  pointGhost->SetValue(2, vtkDataSetAttributes::HIDDENPOINT); // (2,0,0): cell 1 only
  hiddenPoint->GetPointData()->AddArray(pointGhost);
  EXPECT_NEAR(TwoCellAlpha(hiddenPoint), one, kTol);

  auto nanScalar = fresh();
  vtkDataArray::SafeDownCast(nanScalar->GetPointData()->GetScalars())
    ->SetComponent(11, 0, std::nan("")); // (2,1,1)
  EXPECT_NEAR(TwoCellAlpha(nanScalar), one, kTol);

  // Structured grid blanking through the vtkStructuredGrid API, and IBlank.
  vtkNew<vtkPoints> points;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i)
        points->InsertNextPoint(i, j, k);
  auto makeGrid = [&]
  {
    auto sg = vtkSmartPointer<vtkStructuredGrid>::New();
    sg->SetDimensions(3, 2, 2);
    sg->SetPoints(points);
    SetPointField(sg, Constant(0.5));
    return sg;
  };
  auto blanked = makeGrid();
  blanked->BlankCell(0);
  EXPECT_NEAR(TwoCellAlpha(blanked), one, kTol);
  auto iblank = makeGrid();
  auto ib = vtkSmartPointer<vtkDoubleArray>::New();
  ib->SetName("IBlank");
  ib->SetNumberOfTuples(12);
  ib->FillValue(1);
  ib->SetValue(0, 0); // (0,0,0): cell 0 only
  iblank->GetPointData()->AddArray(ib);
  EXPECT_NEAR(TwoCellAlpha(iblank), one, kTol);

  // A missing array leaves the block out.
  slvref::Options missing;
  missing.arrayName = "nope";
  EXPECT_EQ(TwoCellAlpha(fresh(), missing), 0.0);
}
