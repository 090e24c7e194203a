// vtkScanlineFrameSettings and vtkScanlineTransferTables (private to the
// mapper): VTK's frame description turned into the core's, and the tables
// kept across frames. Each case against what VTK's own objects say.
#include "vtkScanlineFrameSettings.h"
#include "vtkScanlineSceneBuilder.h"
#include "vtkScanlineTransferTables.h"
#include "vtkScanlineVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkContourValues.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlane.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolumeProperty.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace fs = vtkScanlineFrameSettings;

TEST(FrameSettings, InvertibleAffineOnlyForFiniteAffineInvertibleMatrices)
{
  std::array<double, 16> m = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  EXPECT_TRUE(fs::InvertibleAffine(m));
  std::array<double, 16> tiny = m;
  for (int k : { 0, 5, 10 })
    tiny[k] = 1e-6; // scale-free: a small uniform scale is invertible
  EXPECT_TRUE(fs::InvertibleAffine(tiny));
  std::array<double, 16> flat = m;
  flat[10] = 0;
  EXPECT_FALSE(fs::InvertibleAffine(flat));
  std::array<double, 16> projective = m;
  projective[14] = 0.5;
  EXPECT_FALSE(fs::InvertibleAffine(projective));
  std::array<double, 16> nan = m;
  nan[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(fs::InvertibleAffine(nan));
}

TEST(FrameSettings, CameraKeepsVtkCameraValuesAndNearPlane)
{
  vtkNew<vtkCamera> cam;
  cam->SetPosition(1, 2, 3);
  cam->SetFocalPoint(0, 0, -1);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(40);
  cam->SetClippingRange(0.25, 100);
  cam->SetParallelScale(7);
  vtkNew<vtkRenderer> ren;
  ren->SetActiveCamera(cam);
  slv::Camera c;
  std::string error;
  ASSERT_TRUE(fs::Camera(ren, 64, 48, c, error)) << error;
  EXPECT_FALSE(c.projection.enabled) << "a plain camera keeps its view angle";
  EXPECT_EQ(c.position.z, 3);
  EXPECT_EQ(c.focalPoint.z, -1);
  EXPECT_EQ(c.viewAngle, 40);
  EXPECT_EQ(c.nearClip, 0.25);
  EXPECT_FALSE(c.parallel);
  EXPECT_EQ(c.parallelScale, 7);
}

TEST(FrameSettings, VolumeMapperSettingsAndTheirErrors)
{
  vtkNew<vtkScanlineSceneBuilder> scene; // identity matrix: the box stays a box
  vtkNew<vtkScanlineVolumeMapper> m;
  slv::RenderSettings rs;
  std::string error;
  ASSERT_TRUE(fs::FromVolumeMapper(m, *scene, rs, error)) << error;
  EXPECT_FALSE(rs.crop);
  EXPECT_TRUE(rs.clipPlanes.empty());
  EXPECT_EQ(rs.blend, slv::BlendMode::Composite);

  m->CroppingOn();
  m->SetCroppingRegionPlanes(-1, 1, -2, 2, -3, 3);
  rs = {};
  ASSERT_TRUE(fs::FromVolumeMapper(m, *scene, rs, error)) << error;
  EXPECT_TRUE(rs.crop);
  EXPECT_EQ(rs.cropBox.lo[1], -2);
  EXPECT_EQ(rs.cropBox.hi[2], 3);

  m->SetCroppingRegionFlagsToFence();
  rs = {};
  EXPECT_FALSE(fs::FromVolumeMapper(m, *scene, rs, error));
  EXPECT_NE(error.find("CroppingRegionFlags"), std::string::npos) << error;
  m->SetCroppingRegionFlagsToSubVolume();
  m->SetCroppingRegionPlanes(1, -1, -2, 2, -3, 3);
  rs = {};
  EXPECT_FALSE(fs::FromVolumeMapper(m, *scene, rs, error));
  EXPECT_NE(error.find("not a box"), std::string::npos) << error;
  m->CroppingOff();

  m->SetBlendMode(vtkVolumeMapper::SLICE_BLEND + 1);
  rs = {};
  EXPECT_FALSE(fs::FromVolumeMapper(m, *scene, rs, error));
  EXPECT_NE(error.find("BlendMode 7"), std::string::npos) << error;
  m->SetBlendModeToSlice();
  rs = {};
  ASSERT_TRUE(fs::FromVolumeMapper(m, *scene, rs, error)) << error;
  EXPECT_EQ(rs.blend, slv::BlendMode::Slice);
  m->SetBlendModeToIsoSurface();
  rs = {};
  ASSERT_TRUE(fs::FromVolumeMapper(m, *scene, rs, error)) << error;
  EXPECT_EQ(rs.blend, slv::BlendMode::Isosurface);
  m->SetBlendModeToMaximumIntensity();
  rs = {};
  ASSERT_TRUE(fs::FromVolumeMapper(m, *scene, rs, error)) << error;
  EXPECT_EQ(rs.blend, slv::BlendMode::MaximumIntensity);

  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0, 0, 1);
  plane->SetNormal(0, 0, -1);
  m->AddClippingPlane(plane);
  rs = {};
  ASSERT_TRUE(fs::FromVolumeMapper(m, *scene, rs, error)) << error;
  ASSERT_EQ(rs.clipPlanes.size(), 1u);
  EXPECT_EQ(rs.clipPlanes[0].normal.z, -1);
  vtkNew<vtkPlane> bad;
  bad->SetNormal(0, 0, 0);
  m->AddClippingPlane(bad);
  rs = {};
  EXPECT_FALSE(fs::FromVolumeMapper(m, *scene, rs, error));
  EXPECT_NE(error.find("Clipping plane 1"), std::string::npos) << error;
}

TEST(FrameSettings, GradientsOnlyWhenShadingOrAGradientOpacityNeedsThem)
{
  vtkNew<vtkVolumeProperty> prop;
  slv::RenderSettings rs;
  std::string warning;
  fs::FromProperty(prop, rs, warning);
  EXPECT_FALSE(fs::NeedsGradients(rs)) << "VTK's default gradient opacity is 1 everywhere";
  prop->ShadeOn();
  prop->SetAmbient(0.3);
  rs = {};
  fs::FromProperty(prop, rs, warning);
  EXPECT_TRUE(rs.shading.enabled);
  EXPECT_EQ(rs.shading.ambient, 0.3);
  EXPECT_TRUE(fs::NeedsGradients(rs));
  prop->ShadeOff();
  vtkNew<vtkPiecewiseFunction> go;
  go->AddPoint(0, 0);
  go->AddPoint(1, 1);
  prop->SetGradientOpacity(go);
  rs = {};
  fs::FromProperty(prop, rs, warning);
  EXPECT_TRUE(fs::NeedsGradients(rs));
  prop->DisableGradientOpacityOn();
  rs = {};
  fs::FromProperty(prop, rs, warning);
  EXPECT_FALSE(fs::NeedsGradients(rs));
}

TEST(FrameSettings, SlicePlaneFromTheVolumeProperty)
{
  vtkNew<vtkVolumeProperty> prop;
  slv::RenderSettings rs;
  std::string error;
  EXPECT_FALSE(fs::SlicePlane(prop, rs, error)) << "VTK's default: no slice function";
  EXPECT_NE(error.find("has none"), std::string::npos) << error;
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(1, 2, 3);
  plane->SetNormal(0, 0.6, 0.8);
  prop->SetSliceFunction(plane);
  ASSERT_TRUE(fs::SlicePlane(prop, rs, error)) << error;
  EXPECT_EQ(rs.slicePlane.origin.y, 2.0);
  EXPECT_EQ(rs.slicePlane.normal.z, 0.8);
  plane->SetOrigin(std::numeric_limits<double>::infinity(), 0, 0);
  EXPECT_FALSE(fs::SlicePlane(prop, rs, error));
}

TEST(FrameSettings, IsoValuesFromTheVolumeProperty)
{
  vtkNew<vtkVolumeProperty> prop;
  slv::RenderSettings rs;
  std::string warning;
  rs.isoValues = { 7.0 }; // a previous frame's: replaced
  fs::FromProperty(prop, rs, warning);
  EXPECT_EQ(rs.isoValues, std::vector<double>{ 0.0 }) << "VTK's default: one value, 0";
  prop->GetIsoSurfaceValues()->SetNumberOfContours(0);
  fs::FromProperty(prop, rs, warning);
  EXPECT_TRUE(rs.isoValues.empty());
  prop->GetIsoSurfaceValues()->SetValue(0, 0.25);
  prop->GetIsoSurfaceValues()->SetValue(1, std::numeric_limits<double>::quiet_NaN());
  prop->GetIsoSurfaceValues()->SetValue(2, -3.0);
  fs::FromProperty(prop, rs, warning);
  ASSERT_EQ(rs.isoValues.size(), 2u) << "a NaN value is crossed nowhere";
  EXPECT_EQ(rs.isoValues[0], 0.25);
  EXPECT_EQ(rs.isoValues[1], -3.0);
  EXPECT_NE(warning.find("1 value(s) that are NaN or infinite"), std::string::npos) << warning;
  prop->GetIsoSurfaceValues()->SetValue(1, 2.0);
  fs::FromProperty(prop, rs, warning);
  EXPECT_TRUE(warning.empty()) << warning;
}

TEST(FrameSettings, WindowDepthsAreOpenGLsForEveryCameraKind)
{
  // The map against vtkCamera's own projection of points on the axis: a
  // plain perspective camera, a parallel one and a shifted window centre
  // (the general projection).
  for (int kind = 0; kind < 3; ++kind)
  {
    vtkNew<vtkRenderWindow> win;
    win->SetSize(64, 48);
    vtkNew<vtkRenderer> ren;
    win->AddRenderer(ren);
    vtkCamera* cam = ren->GetActiveCamera();
    cam->SetPosition(1, 2, 3);
    cam->SetFocalPoint(0, 0, -1);
    cam->SetViewUp(0, 1, 0);
    cam->SetClippingRange(0.5, 20);
    cam->SetParallelProjection(kind == 1);
    if (kind == 2)
      cam->SetWindowCenter(0.3, -0.2);
    fs::WindowDepthMap map;
    ASSERT_TRUE(fs::WindowDepths(ren, map)) << kind;
    EXPECT_EQ(map.parallel, kind == 1);
    vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(64.0 / 48, -1, 1);
    const double* p = cam->GetPosition();
    const double* d = cam->GetDirectionOfProjection();
    for (double ze : { 0.5, 0.7, 2.0, 6.5, 19.0, 20.0 })
    {
      const double x[4] = { p[0] + ze * d[0], p[1] + ze * d[1], p[2] + ze * d[2], 1 };
      double c[4];
      m->MultiplyPoint(x, c);
      EXPECT_NEAR(map(ze), 0.5 * (c[2] / c[3] + 1), 1e-12) << kind << " at " << ze;
    }
    EXPECT_NEAR(map(0.5), 0.0, 1e-12);
    EXPECT_NEAR(map(20.0), 1.0, 1e-12);
  }
}

TEST(FrameSettings, NoLightsMeansAHeadlightAndNoWindowMeansNoDepth)
{
  vtkNew<vtkRenderer> ren;
  ren->GetActiveCamera()->SetPosition(0, 0, 5);
  ren->GetActiveCamera()->SetFocalPoint(0, 0, 0);
  std::vector<slv::Light> lights;
  fs::AddLights(ren, lights);
  ASSERT_EQ(lights.size(), 1u);
  EXPECT_NEAR(lights[0].direction.z, 1, 1e-12);
  EXPECT_EQ(lights[0].colour.x, 1);
  EXPECT_TRUE(fs::OpaqueDepth(ren, 8, 8).empty());
}

TEST(TransferTables, SampledOnChangeAndPreIntegratedOnlyWhenTheSamplesDiffer)
{
  vtkNew<vtkVolumeProperty> prop;
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0);
  opacity->AddPoint(1, 0.5);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(0, 0, 0, 1);
  colour->AddRGBPoint(1, 1, 0, 0);
  prop->SetScalarOpacity(opacity);
  prop->SetColor(colour);
  vtkScanlineTransferTables t;
  t.Update(prop, 64, false, 32);
  EXPECT_EQ(t.GetTable().entries.size(), 64u);
  EXPECT_EQ(t.GetPreIntegration(), nullptr) << "not needed yet";
  t.Update(prop, 64, true, 32);
  EXPECT_EQ(t.GetPreIntegrationBuildCount(), 1);
  ASSERT_NE(t.GetPreIntegration(), nullptr);
  EXPECT_EQ(t.GetPreIntegration()->size(), 32);
  prop->Modified(); // a new time, the same samples
  t.Update(prop, 64, true, 32);
  EXPECT_EQ(t.GetPreIntegrationBuildCount(), 1);
  opacity->AddPoint(0.5, 1.0);
  t.Update(prop, 64, true, 32);
  EXPECT_EQ(t.GetPreIntegrationBuildCount(), 2);
  t.Update(prop, 64, true, 16);
  EXPECT_EQ(t.GetPreIntegrationBuildCount(), 3) << "a new size";
  EXPECT_EQ(t.GetTable().lo, 0);
  EXPECT_EQ(t.GetTable().hi, 1);
}
