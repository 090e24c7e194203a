// The integration methods against the ground truth (Testing/GroundTruth):
// where the engine's model (a scalar linear along each interval) is the
// dataset's own interpolant, pre-integration is exact up to its table.
#include "ScanlineTestUtil.h"

#include "ScanlineReportScenes.h"
#include "vtkScanlineGroundTruth.h"

#include <vtkDataSetTriangleFilter.h>
#include <vtkDoubleArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>
#include <vtkTransform.h>
#include <vtkTransformFilter.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

using namespace slvt;

namespace
{
/// A tetrahedralised warped grid with a smooth field in [0.1, 0.9].
vtkSmartPointer<vtkUnstructuredGrid> tetMesh(int n)
{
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
        p[0] += 0.1 * std::sin(2 * p[1]) * std::cos(1.5 * p[2]);
        pts->InsertNextPoint(p);
        s->InsertNextValue(0.5 + 0.4 * std::sin(2.5 * p[0] + p[1]) * std::cos(2 * p[2]));
      }
  sg->SetPoints(pts);
  sg->GetPointData()->SetScalars(s);
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(sg);
  tets->Update();
  return tets->GetOutput();
}

/// A sharp transfer function: a thin opaque band around s = 0.55 on a faint
/// background, colour changing across it.
vtkSmartPointer<vtkVolumeProperty> sharpProperty()
{
  auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> c;
  c->AddRGBPoint(0.0, 0.1, 0.2, 1.0);
  c->AddRGBPoint(0.5, 0.2, 1.0, 0.3);
  c->AddRGBPoint(0.6, 1.0, 0.3, 0.1);
  c->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> o;
  o->AddPoint(0.0, 0.02);
  o->AddPoint(0.5, 0.02);
  o->AddPoint(0.55, 0.9);
  o->AddPoint(0.6, 0.02);
  o->AddPoint(1.0, 0.02);
  prop->SetColor(c);
  prop->SetScalarOpacity(o);
  prop->SetScalarOpacityUnitDistance(0.2);
  return prop;
}

double rmsAgainst(const std::vector<float>& a, const std::vector<double>& b)
{
  double s = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    s += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s / a.size());
}
} // namespace

TEST(IntegrationAccuracy, PreIntegratedMatchesTheGroundTruthOnTetrahedra)
{
  auto mesh = tetMesh(7);
  auto prop = sharpProperty();
  vtkNew<vtkCamera> cam;
  cam->SetPosition(1.6, 1.1, 2.4);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(35);
  const int n = 24;
  slvgt::Options gt;
  gt.earlyTermination = 1.0;
  gt.step = 1e-3;
  const std::vector<double> truth = slvgt::Render(mesh, prop, cam, n, n, gt);
  double covered = 0;
  for (std::size_t k = 3; k < truth.size(); k += 4)
    covered += truth[k] > 1e-2;
  ASSERT_GT(covered, 100) << "the comparison must see the volume";

  std::vector<double> rms, worst;
  for (int method :
    { vtkScanlineVolumeMapper::HOMOGENEOUS, vtkScanlineVolumeMapper::PRE_INTEGRATED })
  {
    Render r;
    r.renderer->GetActiveCamera()->DeepCopy(cam);
    r.mapper->SetIntegrationMethod(method);
    r.mapper->SetPreIntegrationTableSize(512);
    r.mapper->SetTransferFunctionSamples(8192);
    const auto& img = r.run(mesh, prop, n, n);
    ASSERT_FALSE(img.empty());
    rms.push_back(rmsAgainst(img, truth));
    worst.push_back(maxDiff(img, truth));
    EXPECT_EQ(r.mapper->GetLastStateErrors(), 0u);
  }
  // The linear model is exact in tetrahedra; what remains is the psi table
  // (its error bound 2.3e-4 at 512^2), the sampled transfer function, float
  // arithmetic and the ground truth's own 1e-3 steps. Measured: homogeneous
  // RMS 0.0324, max 0.313; pre-integrated RMS 2.1e-5, max 1.0e-4.
  std::printf("homogeneous rms %.3g max %.3g; pre-integrated rms %.3g max %.3g\n", rms[0], worst[0],
    rms[1], worst[1]);
  EXPECT_LT(rms[1], 0.2 * rms[0]) << "pre-integration is at least 5x closer";
  EXPECT_LT(worst[1], 2.5e-4) << "beyond the psi table's own bound";
  EXPECT_LT(rms[1], 5e-5);
}

// The camera inside the volume (case 7 of Testing/Stability.md), at the
// ground truth's level. The eye is inside a warped tetrahedral mesh, and then
// inside it and a rotated, shifted copy that overlaps it (AVERAGE, PRIORITY
// and SUM), looking towards the centre and away from it; the camera's near
// plane (0.02) cuts the cells around the eye. The ground truth starts its
// rays on the same plane. Pre-integration is exact for the linear model in
// tetrahedra: what remains is the psi table, the sampled transfer function
// and float arithmetic and the ground truth's own step (2e-3): bound 5e-4,
// measured at most 2.2e-4 (16x16; SUM subdivided into 64). Before the
// near-plane clip, the faces crossing the plane were skipped and these views
// were wrong by whole cells.
TEST(IntegrationAccuracy, CameraInsideOverlappingGridsMatchesTheGroundTruth)
{
  auto mesh = tetMesh(7);
  vtkNew<vtkTransform> move;
  move->Translate(0.15, -0.1, 0.05);
  move->RotateWXYZ(25, 0.3, 1, 0.2);
  vtkNew<vtkTransformFilter> copy;
  copy->SetInputData(mesh);
  copy->SetTransform(move);
  copy->Update();
  auto two = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  two->SetNumberOfBlocks(2);
  two->SetBlock(0, mesh);
  two->SetBlock(1, copy->GetOutput());
  auto prop = sharpProperty();
  const int n = 16;
  struct View
  {
    double focal[3];
  };
  for (const View& v : { View{ { 0.6, -0.3, -1 } }, View{ { -0.9, 0.5, 1.2 } } })
    for (int policy = -1; policy <= vtkScanlineVolumeMapper::SUM; ++policy)
    {
      vtkDataObject* data = policy < 0 ? static_cast<vtkDataObject*>(mesh) : two.Get();
      vtkNew<vtkCamera> cam;
      cam->SetPosition(0.1, 0.05, 0.15);
      cam->SetFocalPoint(v.focal[0], v.focal[1], v.focal[2]);
      cam->SetViewUp(0, 1, 0);
      cam->SetViewAngle(60);
      cam->SetClippingRange(0.02, 10);
      slvgt::Options gt;
      gt.earlyTermination = 1.0;
      gt.step = 2e-3;
      if (policy >= 0)
        gt.overlap = static_cast<slvgt::Overlap>(policy);
      const std::vector<double> truth = slvgt::Render(data, prop, cam, n, n, gt);
      double covered = 0;
      for (std::size_t k = 3; k < truth.size(); k += 4)
        covered += truth[k] > 1e-2;
      ASSERT_GT(covered, 0.9 * n * n) << "the eye is inside: every ray sees the volume";

      Render r;
      r.renderer->GetActiveCamera()->DeepCopy(cam);
      r.mapper->SetIntegrationMethod(vtkScanlineVolumeMapper::PRE_INTEGRATED);
      r.mapper->SetPreIntegrationTableSize(512);
      r.mapper->SetTransferFunctionSamples(8192);
      if (policy >= 0)
        r.mapper->SetOverlapPolicy(policy);
      // Under SUM pre-integration falls back to SUBDIVIDED (a sum of media
      // is not linear in one scalar): fine enough for the same bound.
      r.mapper->SetSubdivisions(64);
      const auto& img = r.run(data, prop, n, n);
      ASSERT_FALSE(img.empty());
      const double worst = maxDiff(img, truth);
      std::printf("eye inside %s, policy %d, focal (%g, %g, %g): rms %.3g max %.3g, %llu faces "
                  "cut\n",
        policy < 0 ? "one mesh" : "two meshes", policy, v.focal[0], v.focal[1], v.focal[2],
        rmsAgainst(img, truth), worst,
        static_cast<unsigned long long>(r.mapper->GetLastNearClippedCount()));
      EXPECT_LT(worst, 5e-4) << policy;
      EXPECT_GT(r.mapper->GetLastNearClippedCount(), 0u);
      EXPECT_EQ(r.mapper->GetLastStateErrors(), 0u);
    }
}

// Clipping planes against the clipped ground truth (its rays cut by the same
// planes), on the warped tetrahedral mesh where pre-integration is exact for
// the linear model: one plane, then a wedge of two, under perspective. Bound
// 5e-4 as for CameraInsideOverlappingGridsMatchesTheGroundTruth.
TEST(IntegrationAccuracy, ClippingPlanesMatchTheClippedGroundTruth)
{
  auto mesh = tetMesh(7);
  auto prop = sharpProperty();
  const int n = 16;
  vtkNew<vtkCamera> cam;
  cam->SetPosition(1.6, 1.1, 2.4);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(35);
  vtkNew<vtkPlane> first, second;
  first->SetOrigin(0.1, 0, 0);
  first->SetNormal(-1, 0.3, 0.2);
  second->SetOrigin(0, -0.2, 0.1);
  second->SetNormal(0.1, 1, -0.4);
  vtkNew<vtkPlaneCollection> planes;
  for (vtkPlane* p : { first.Get(), second.Get() })
  {
    planes->AddItem(p);
    slvgt::Options gt;
    gt.earlyTermination = 1.0;
    gt.step = 2e-3;
    gt.clipPlanes = planes;
    const std::vector<double> truth = slvgt::Render(mesh, prop, cam, n, n, gt);
    Render r;
    r.renderer->GetActiveCamera()->DeepCopy(cam);
    r.mapper->SetIntegrationMethod(vtkScanlineVolumeMapper::PRE_INTEGRATED);
    r.mapper->SetPreIntegrationTableSize(512);
    r.mapper->SetTransferFunctionSamples(8192);
    r.mapper->SetClippingPlanes(planes);
    const auto& img = r.run(mesh, prop, n, n);
    ASSERT_FALSE(img.empty());
    const double worst = maxDiff(img, truth);
    std::printf("%d clipping plane(s): rms %.3g max %.3g (%s kernel)\n", planes->GetNumberOfItems(),
      rmsAgainst(img, truth), worst, r.mapper->GetLastKernel());
    EXPECT_LT(worst, 5e-4);
    EXPECT_STREQ(r.mapper->GetLastKernel(), "generic");
    // The unclipped view differs: the planes cut what the camera sees.
    slvgt::Options whole = gt;
    whole.clipPlanes = nullptr;
    EXPECT_GT(maxDiff(img, slvgt::Render(mesh, prop, cam, n, n, whole)), 0.05);
  }
}

namespace
{
/// The ratio RMSE(pre-integrated) / RMSE(homogeneous) against the ground
/// truth that each report scene must beat with the sharp transfer function,
/// measured at 32x32 (printed by the test) with about 1.7x to 2x margin. 1 means
/// "the two methods must agree": with cell data the scalar is constant in
/// each cell and both are exact.
struct SceneBound
{
  const char* scene;
  double maxRatio;
};

class PreIntegrationOnReportScenes : public ::testing::TestWithParam<SceneBound>
{
};
} // namespace

// Pre-integration, the default, beats the homogeneous approximation against
// the ground truth on every scene of the accuracy-vs-time report in
// Testing/Benchmarks, with the sharp transfer function (a thin opaque band,
// where 3.1.6's mean of the two end values misses the band inside a cell).
// The remaining error is the linear-along-the-ray model against trilinear
// hexahedra, which neither method removes.
TEST_P(PreIntegrationOnReportScenes, BeatsHomogeneousWithASharpTransferFunction)
{
  const SceneBound bound = GetParam();
  slvscenes::Scene s;
  ASSERT_TRUE(slvscenes::loadScene(bound.scene, s)) << "data in " << slvscenes::dataDir();
  auto prop = slvscenes::transferFunction(s, "sharp");
  vtkNew<vtkCamera> cam;
  slvscenes::frameScene(s, cam);
  const int n = 32;
  slvgt::Options gt;
  gt.arrayName = s.array;
  gt.cellData = s.cellData;
  gt.step = slvgt::DefaultStep(s.data, gt) / 8;
  const std::vector<double> truth = slvgt::Render(s.data, prop, cam, n, n, gt);
  double covered = 0;
  for (std::size_t k = 3; k < truth.size(); k += 4)
    covered += truth[k] > 1e-2;
  std::printf(
    "[ %s ] %g of %d pixels have ground-truth opacity > 0.01\n", bound.scene, covered, n * n);
  // The crushed can is a thin shell: 68 of 1024 pixels at the time of writing.
  ASSERT_GT(covered, n * n / 25) << "the comparison must see the volume";

  std::vector<std::vector<float>> img;
  std::vector<double> rms;
  for (int method :
    { vtkScanlineVolumeMapper::HOMOGENEOUS, vtkScanlineVolumeMapper::PRE_INTEGRATED })
  {
    Render r;
    r.renderer->GetActiveCamera()->DeepCopy(cam);
    r.mapper->SelectScalarArray(s.array.c_str());
    if (s.cellData)
      r.mapper->SetScalarModeToUseCellFieldData();
    else
      r.mapper->SetScalarModeToUsePointFieldData();
    r.mapper->SetIntegrationMethod(method);
    img.push_back(r.run(s.data, prop, n, n));
    ASSERT_FALSE(img.back().empty());
    rms.push_back(rmsAgainst(img.back(), truth));
  }
  std::printf("[ %s ] RMSE vs ground truth: homogeneous %.3g, pre-integrated %.3g (ratio %.3f)\n",
    bound.scene, rms[0], rms[1], rms[1] / rms[0]);
  if (bound.maxRatio == 1)
  {
    EXPECT_LT(maxDiff(img[0], img[1]), 1e-5) << "constant per cell: both methods are exact";
    EXPECT_LT(rms[0], 1e-3);
  }
  else
    EXPECT_LT(rms[1], bound.maxRatio * rms[0]);
}

INSTANTIATE_TEST_SUITE_P(ReportScenes, PreIntegrationOnReportScenes,
  // Measured ratios: bluntfin 0.472, combustor 0.205, loxpost 0.096,
  // overlap 0.145, posttets 0.255 (tetrahedra, where the linear model is
  // exact: what remains comes from a handful of pixels, 3 of 9,216 off by
  // more than 0.02 at 96x96, in one spot; post.vtk has a non-conforming seam
  // where its field is two-valued, see TestRealData's PostTetsPressure).
  ::testing::Values(SceneBound{ "bluntfin", 0.8 }, SceneBound{ "combustor", 0.4 },
    SceneBound{ "loxpost", 0.2 }, SceneBound{ "overlap", 0.3 }, SceneBound{ "can", 1 },
    SceneBound{ "posttets", 0.5 }),
  [](const ::testing::TestParamInfo<SceneBound>& info) { return std::string(info.param.scene); });
