// Renderings against analytic answers and mesh invariance.
#include "ScanlineTestUtil.h"

#include <vtkDataSetTriangleFilter.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

using namespace slvt;

namespace
{
vtkSmartPointer<vtkStructuredGrid> asStructured(vtkImageData* im)
{
  auto sg = vtkSmartPointer<vtkStructuredGrid>::New();
  sg->SetDimensions(im->GetDimensions());
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < im->GetNumberOfPoints(); ++i)
    pts->InsertNextPoint(im->GetPoint(i));
  sg->SetPoints(pts);
  sg->GetPointData()->ShallowCopy(im->GetPointData());
  return sg;
}

vtkSmartPointer<vtkUnstructuredGrid> asTetrahedra(vtkImageData* im)
{
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(im);
  tets->Update();
  return tets->GetOutput();
}
} // namespace

TEST(Analytic, OrthographicSlabAlphaIsBeerLambert)
{
  // Along each axis: alpha = 1 - exp(-tau L) with tau = -ln(1 - 0.6) per unit.
  const double lo[3] = { -0.5, -0.4, -0.3 }, hi[3] = { 0.5, 0.4, 0.3 };
  auto im = box(lo, hi, 2);
  auto prop = constantProperty(0.6);
  const double tau = -std::log(1 - 0.6);
  const double dirs[3][3] = { { 0, 0, -1 }, { -1, 0, 0 }, { 0, 1, 0 } };
  const double ups[3][3] = { { 0, 1, 0 }, { 0, 0, 1 }, { 0, 0, 1 } };
  const double centre[3] = { 0, 0, 0 };
  for (int a = 0; a < 3; ++a)
  {
    Render r;
    orthoCamera(r.renderer->GetActiveCamera(), dirs[a], ups[a], 1.0, centre);
    const int n = 64;
    const auto& img = r.run(im, prop, n, n);
    ASSERT_EQ(img.size(), 4u * n * n);
    const int axis = a == 0 ? 2 : (a == 1 ? 0 : 1);
    const double L = hi[axis] - lo[axis];
    const double expected = 1 - std::exp(-tau * L);
    int covered = 0;
    for (std::size_t k = 0; k < img.size() / 4; ++k)
      if (img[4 * k + 3] > 0)
      {
        ++covered;
        ASSERT_NEAR(img[4 * k + 3], expected, 1e-4) << "axis " << axis << " pixel " << k;
        // Premultiplied colour: the constant colour times alpha.
        ASSERT_NEAR(img[4 * k + 1], 0.5 * expected, 1e-4);
      }
    // Coverage: exactly the pixel centres inside the projected rectangle
    // (no centre lies on its edges at this size).
    const int u = a == 1 ? 1 : 0, v = a == 0 ? 1 : 2; // screen x, y axes
    const auto inside = [&](int axis)
    {
      int count = 0;
      for (int i = 0; i < n; ++i)
      {
        const double c = (i + 0.5) * 2.0 / n - 1.0;
        count += c > lo[axis] && c < hi[axis];
      }
      return count;
    };
    EXPECT_EQ(covered, inside(u) * inside(v)) << "axis " << axis;
    EXPECT_EQ(r.mapper->GetLastStateErrors(), 0u);
  }
}

TEST(Analytic, MeshInvarianceWithVerticesOnPixelCentres)
{
  // 64 px across [-1, 1]: pixel centres at -1 + (i + 0.5) / 32. A spacing of
  // 6/32 starting on a centre puts every grid line of the 10-point grid on
  // pixel centres (x) and scan-lines (y).
  const double c0 = -1 + 0.5 / 32, s = 6.0 / 32;
  const double lo[3] = { c0, c0, -0.4 }, hi[3] = { c0 + 9 * s, c0 + 9 * s, 0.5 };
  auto f = [](double x, double y, double z) { return 1.0 + 0.3 * x - 0.2 * y + 0.4 * z; };
  auto one = box(lo, hi, 2, f);
  auto fine = box(lo, hi, 10, f);
  auto curvi = asStructured(fine);
  auto tets = asTetrahedra(fine);
  auto tetsOne = asTetrahedra(one);
  auto prop = constantProperty(0.5, 0, 3);
  const double views[3][3] = { { 0, 0, -1 }, { 0.3, -0.2, -1 }, { 1, 1, -1 } };
  const double up[3] = { 0, 1, 0 };
  const double centre[3] = { 0, 0, 0 };
  for (const auto& dir : views)
  {
    Render a, b, c, d;
    for (Render* r : { &a, &b, &c, &d })
      orthoCamera(r->renderer->GetActiveCamera(), dir, up, 1.0, centre);
    const auto& i1 = a.run(one, prop, 64, 64);
    const auto& i2 = b.run(curvi, prop, 64, 64);
    const auto& i3 = c.run(tets, prop, 64, 64);
    const auto& i4 = d.run(tetsOne, prop, 64, 64);
    // Constant opacity: the image depends on path lengths only, which any
    // subdivision preserves; cracks or double counts would show as O(0.1).
    EXPECT_LT(maxDiff(i1, i2), 1e-5);
    EXPECT_LT(maxDiff(i1, i3), 1e-5);
    EXPECT_LT(maxDiff(i1, i4), 1e-5);
    const char* names[] = { "one cell", "curvilinear", "tetrahedra", "tetrahedra of one cell" };
    Render* all[] = { &a, &b, &c, &d };
    for (int k = 0; k < 4; ++k)
      EXPECT_EQ(all[k]->mapper->GetLastStateErrors(), 0u)
        << names[k] << ", view " << dir[0] << "," << dir[1] << "," << dir[2];
  }
}

TEST(Analytic, PerspectiveSlabUsesTruePathLength)
{
  const double lo[3] = { -0.5, -0.5, -0.05 }, hi[3] = { 0.5, 0.5, 0.05 };
  auto im = box(lo, hi, 3);
  auto prop = constantProperty(0.4);
  Render r;
  vtkCamera* cam = r.renderer->GetActiveCamera();
  cam->SetPosition(0, 0, 4);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(30);
  const int n = 48;
  const auto& img = r.run(im, prop, n, n);
  const double f = 0.5 * n / std::tan(15 * M_PI / 180);
  const double tau = -std::log(0.6);
  for (int i = 0; i < n; i += 5)
    for (int j = 0; j < n; j += 7)
    {
      const double dx = (i + 0.5 - 0.5 * n) / f, dy = (j + 0.5 - 0.5 * n) / f;
      // Ray from the eye through the slab: both slab faces are hit when the
      // ray's x, y at the far face are inside the square.
      const bool through = std::abs(dx * 4.05) < 0.5 && std::abs(dy * 4.05) < 0.5;
      if (!through)
        continue;
      const double L = 0.1 * std::sqrt(1 + dx * dx + dy * dy);
      EXPECT_NEAR(img[4 * (j * n + i) + 3], 1 - std::exp(-tau * L), 1e-5) << i << "," << j;
    }
}
