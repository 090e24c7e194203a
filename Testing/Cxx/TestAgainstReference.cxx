// The engine against the independent brute-force reference (Testing/Reference).
#include "ScanlineTestUtil.h"

#include "vtkScanlineOverlapSource.h"

#include <vtkDataSetTriangleFilter.h>
#include <vtkMath.h>
#include <vtkMinimalStandardRandomSequence.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

using namespace slvt;

namespace
{
void perspective(vtkCamera* cam, double x, double y, double z)
{
  cam->SetPosition(x, y, z);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(35);
}

/// A warped curvilinear grid with random interior jitter (fixed seed).
vtkSmartPointer<vtkStructuredGrid> warpedGrid(int n, int seed)
{
  vtkNew<vtkMinimalStandardRandomSequence> rng;
  rng->SetSeed(seed);
  auto sg = vtkSmartPointer<vtkStructuredGrid>::New();
  sg->SetDimensions(n, n, n);
  vtkNew<vtkPoints> pts;
  vtkNew<vtkDoubleArray> s;
  s->SetName("s");
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        double p[3] = { -0.6 + 1.2 * i / (n - 1), -0.6 + 1.2 * j / (n - 1),
          -0.6 + 1.2 * k / (n - 1) };
        const double w = 0.15 * std::sin(2 * p[1]) * std::cos(1.5 * p[2]);
        p[0] += w;
        if (i > 0 && i < n - 1 && j > 0 && j < n - 1 && k > 0 && k < n - 1)
          for (double& c : p)
          {
            rng->Next();
            c += (rng->GetValue() - 0.5) * 0.3 / (n - 1);
          }
        pts->InsertNextPoint(p);
        s->InsertNextValue(0.5 + 0.4 * std::sin(3 * p[0]) * std::cos(2 * p[1]) + 0.3 * p[2]);
      }
  sg->SetPoints(pts);
  sg->GetPointData()->SetScalars(s);
  return sg;
}

void compare(vtkDataObject* data, vtkVolumeProperty* prop, vtkCamera* cam, int policy, double tol,
  const char* what)
{
  Render r;
  r.renderer->GetActiveCamera()->DeepCopy(cam);
  r.mapper->SetOverlapPolicy(policy);
  const int n = 32;
  const auto& img = r.run(data, prop, n, n);
  ASSERT_FALSE(img.empty()) << what;
  slvref::Options opt;
  opt.overlap = static_cast<slvref::Overlap>(policy);
  const std::vector<double> ref = slvref::Render(data, prop, cam, n, n, opt);
  EXPECT_LT(maxDiff(img, ref), tol) << what << " policy " << policy;
  EXPECT_EQ(r.mapper->GetLastStateErrors(), 0u) << what;
  double covered = 0;
  for (std::size_t k = 3; k < ref.size(); k += 4)
    covered += ref[k] > 1e-3;
  EXPECT_GT(covered, 50) << what << ": the comparison must see the volume";
}
} // namespace

// Tolerance: both integrate the same piecewise-linear field with the same
// homogeneous rule and triangulation; the engine samples the transfer
// function from a 4096-entry table and stores scalars and output in float,
// so agreement is at the 1e-4 level, far below any crack, mis-sort or
// double-count (those change a pixel by > 1e-2).
constexpr double kTol = 1e-3;

TEST(AgainstReference, WarpedCurvilinearGridInPerspective)
{
  auto g = warpedGrid(7, 1234);
  auto prop = rampProperty(0, 1.2, 0.7, 0.4);
  vtkNew<vtkCamera> cam;
  perspective(cam, 1.5, 1.0, 2.5);
  compare(g, prop, cam, vtkScanlineVolumeMapper::AVERAGE, kTol, "warped grid");
}

TEST(AgainstReference, TetrahedralisedGridOrthographic)
{
  auto g = warpedGrid(5, 99);
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(g);
  tets->Update();
  auto prop = rampProperty(0, 1.2, 0.7, 0.4);
  vtkNew<vtkCamera> cam;
  const double dir[3] = { -0.3, -0.5, -1 }, up[3] = { 0, 1, 0 }, c[3] = { 0, 0, 0 };
  orthoCamera(cam, dir, up, 0.9, c);
  compare(tets->GetOutput(), prop, cam, vtkScanlineVolumeMapper::AVERAGE, kTol, "tetrahedra");
}

TEST(AgainstReference, IntersectingDemoGridsUnderEveryPolicy)
{
  vtkNew<vtkScanlineOverlapSource> src;
  src->SetResolution(9);
  src->Update();
  auto prop = rampProperty(0, 1.5, 0.8, 0.5);
  vtkNew<vtkCamera> cam;
  perspective(cam, 2.2, 1.6, 3.0);
  for (int policy : { vtkScanlineVolumeMapper::AVERAGE, vtkScanlineVolumeMapper::PRIORITY,
         vtkScanlineVolumeMapper::SUM })
    compare(src->GetOutput(), prop, cam, policy, kTol, "overlap demo");
}
