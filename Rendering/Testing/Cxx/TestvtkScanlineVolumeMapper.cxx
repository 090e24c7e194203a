// Class test of vtkScanlineVolumeMapper: settings, inputs, statistics, caching
// and the real render path with opaque geometry (needs an X server).
#include "ScanlineTestUtil.h"

#include "vtkScanlineKdTreeFilter.h"

#include <vtkActor.h>
#include <vtkAutoInit.h>
#include <vtkColorTransferFunction.h>
#include <vtkCompositeDataDisplayAttributes.h>
#include <vtkContourValues.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkDummyController.h>
#include <vtkMatrix4x4.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkPartitionedDataSet.h>
#include <vtkPartitionedDataSetCollection.h>
#include <vtkPlane.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkSphere.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformFilter.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <limits>
#include <sstream>

VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingVolumeOpenGL2);

using namespace slvt;

TEST(vtkScanlineVolumeMapper, SettingsHaveDocumentedDefaultsAndClamp)
{
  vtkNew<vtkScanlineVolumeMapper> m;
  EXPECT_EQ(m->GetOverlapPolicy(), vtkScanlineVolumeMapper::AVERAGE);
  EXPECT_EQ(m->GetPriorityRule(), vtkScanlineVolumeMapper::FINEST_CELL);
  EXPECT_DOUBLE_EQ(m->GetEarlyTerminationOpacity(), 0.99);
  EXPECT_DOUBLE_EQ(m->GetImageSampleDistance(), 1.0);
  m->SetOverlapPolicy(17);
  EXPECT_EQ(m->GetOverlapPolicy(), vtkScanlineVolumeMapper::SUM);
  m->SetEarlyTerminationOpacity(-3);
  EXPECT_DOUBLE_EQ(m->GetEarlyTerminationOpacity(), 0.0);
  m->SetImageSampleDistance(1e9);
  EXPECT_DOUBLE_EQ(m->GetImageSampleDistance(), 32.0);
  m->SetTransferFunctionSamples(0);
  EXPECT_EQ(m->GetTransferFunctionSamples(), 2);
  std::ostringstream os;
  m->Print(os);
  EXPECT_NE(os.str().find("OverlapPolicy: Sum"), std::string::npos);
}

TEST(vtkScanlineVolumeMapper, AcceptsDataSetsMultiblocksAndPartitionedCollections)
{
  const double lo[3] = { -0.5, -0.5, -0.5 }, hi[3] = { 0.5, 0.5, 0.5 };
  auto im = box(lo, hi, 3);
  auto prop = constantProperty(0.5);
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetBlock(0, im);
  vtkNew<vtkPartitionedDataSet> pds;
  pds->SetPartition(0, im);
  vtkNew<vtkPartitionedDataSetCollection> pdc;
  pdc->SetPartitionedDataSet(0, pds);
  std::vector<float> first;
  for (vtkDataObject* input : std::initializer_list<vtkDataObject*>{ im, mb, pdc })
  {
    Render r;
    r.renderer->GetActiveCamera()->SetPosition(1, 2, 3);
    const auto& img = r.run(input, prop, 16, 16);
    ASSERT_EQ(img.size(), 16u * 16 * 4) << input->GetClassName();
    EXPECT_EQ(r.mapper->GetNumberOfGrids(), 1);
    if (first.empty())
      first = img;
    EXPECT_EQ(maxDiff(first, img), 0.0) << input->GetClassName();
    EXPECT_GT(r.mapper->GetLastFragmentCount(), 0u);
    EXPECT_EQ(r.mapper->GetLastTriangleCount(), 3u * 3 * 2 * 2 * 2)
      << "3 directions x 3 planes x 2x2 quads x 2";
    EXPECT_GT(r.mapper->GetLastActiveTriangleCount(), 0u);
  }
}

TEST(vtkScanlineVolumeMapper, CameraChangesNeverRebuildTheTriangles)
{
  const double lo[3] = { -0.5, -0.5, -0.5 }, hi[3] = { 0.5, 0.5, 0.5 };
  auto im = box(lo, hi, 4);
  auto prop = constantProperty(0.5);
  Render r;
  r.run(im, prop, 16, 16);
  EXPECT_EQ(r.mapper->GetSceneBuildCount(), 1);
  const double built = r.mapper->GetLastSceneBuildTime();
  EXPECT_GT(built, 0.0);
  r.renderer->GetActiveCamera()->Azimuth(30);
  r.run(im, prop, 16, 16);
  r.renderer->GetActiveCamera()->Elevation(20);
  r.run(im, prop, 20, 12);
  EXPECT_EQ(r.mapper->GetSceneBuildCount(), 1);
  EXPECT_EQ(r.mapper->GetLastSceneBuildTime(), built) << "no build, no new build time";
  // A new array selection or modified data does rebuild.
  r.mapper->SelectScalarArray("s");
  r.mapper->SetScalarModeToUsePointFieldData();
  r.run(im, prop, 16, 16);
  EXPECT_EQ(r.mapper->GetSceneBuildCount(), 2);
  im->Modified();
  r.run(im, prop, 16, 16);
  EXPECT_EQ(r.mapper->GetSceneBuildCount(), 3);
}

TEST(vtkScanlineVolumeMapper, PreIntegrationTableSurvivesASecondVolume)
{
  // vtkVolume::SetProperty calls the property's UpdateMTimes(), which moves
  // its MTime although no transfer function changed (found by
  // accuracy-vs-time: every volume given the property made every earlier
  // mapper rebuild its table); the table must follow the sampled values, not
  // the MTime.
  const double lo[3] = { -0.5, -0.5, -0.5 }, hi[3] = { 0.5, 0.5, 0.5 };
  auto im =
    box(lo, hi, 5, [](double x, double y, double z) { return 0.5 + 0.3 * x + 0.2 * y * z; });
  auto prop = rampProperty(0, 1, 0.8, 0.5);
  struct View
  {
    vtkNew<vtkScanlineVolumeMapper> mapper;
    vtkNew<vtkVolume> vol;
    vtkNew<vtkRenderer> ren;
    vtkNew<vtkRenderWindow> win;
  };
  View views[2];
  for (View& v : views)
  {
    v.mapper->SetInputDataObject(im);
    v.mapper->SetIntegrationMethod(vtkScanlineVolumeMapper::PRE_INTEGRATED);
    v.vol->SetMapper(v.mapper);
    v.ren->AddVolume(v.vol);
    v.win->SetOffScreenRendering(1);
    v.win->SetSize(32, 32);
    v.win->AddRenderer(v.ren);
    v.ren->GetActiveCamera()->SetPosition(1.5, 1, 2.5);
    v.ren->ResetCamera();
  }
  views[0].vol->SetProperty(prop);
  views[0].win->Render();
  const vtkMTimeType before = prop->GetMTime();
  views[1].vol->SetProperty(prop);
  views[1].win->Render();
  for (int frame = 0; frame < 3; ++frame)
  {
    views[0].ren->GetActiveCamera()->Azimuth(10);
    views[0].win->Render();
  }
  EXPECT_GT(prop->GetMTime(), before) << "the case this test is about no longer arises";
  EXPECT_EQ(views[0].mapper->GetPreIntegrationBuildCount(), 1);
  EXPECT_EQ(views[1].mapper->GetPreIntegrationBuildCount(), 1);
  prop->GetScalarOpacity()->AddPoint(0.5, 0.05);
  views[0].win->Render();
  EXPECT_EQ(views[0].mapper->GetPreIntegrationBuildCount(), 2);
}

TEST(vtkScanlineVolumeMapper, PreIntegrationTableFollowsTheTransferFunctionNotTheCamera)
{
  const double lo[3] = { -0.5, -0.5, -0.5 }, hi[3] = { 0.5, 0.5, 0.5 };
  auto im =
    box(lo, hi, 5, [](double x, double y, double z) { return 0.5 + 0.4 * x * y + 0.3 * z; });
  auto prop = rampProperty(0, 1, 0.8, 0.5);
  {
    // The defaults (PRE_INTEGRATED chosen from the accuracy-vs-time report in
    // Testing/Benchmarks).
    vtkNew<vtkScanlineVolumeMapper> fresh;
    EXPECT_EQ(fresh->GetIntegrationMethod(), vtkScanlineVolumeMapper::PRE_INTEGRATED);
    EXPECT_EQ(fresh->GetSubdivisions(), 8);
    EXPECT_EQ(fresh->GetPreIntegrationTableSize(), 256);
  }
  Render r; // the test helper selects HOMOGENEOUS, the reference's model
  r.mapper->SetIntegrationMethod(99);
  EXPECT_EQ(r.mapper->GetIntegrationMethod(), vtkScanlineVolumeMapper::SUBDIVIDED);
  r.mapper->SetIntegrationMethod(vtkScanlineVolumeMapper::PRE_INTEGRATED);
  r.renderer->GetActiveCamera()->SetPosition(1.5, 1, 2.5);
  const std::vector<float> first = r.run(im, prop, 24, 24);
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(r.mapper->GetPreIntegrationBuildCount(), 1);
  EXPECT_GT(r.mapper->GetPreIntegrationTableError(), 0.0);
  EXPECT_LT(r.mapper->GetPreIntegrationTableError(), 1e-3);
  // Camera changes: no rebuild.
  r.renderer->GetActiveCamera()->Azimuth(40);
  r.run(im, prop, 24, 24);
  r.renderer->GetActiveCamera()->Elevation(-25);
  r.run(im, prop, 32, 16);
  EXPECT_EQ(r.mapper->GetPreIntegrationBuildCount(), 1);
  // A transfer-function edit, and a new table size: rebuilt.
  prop->GetScalarOpacity()->AddPoint(0.5, 0.1);
  r.run(im, prop, 24, 24);
  EXPECT_EQ(r.mapper->GetPreIntegrationBuildCount(), 2);
  r.mapper->SetPreIntegrationTableSize(64);
  r.run(im, prop, 24, 24);
  EXPECT_EQ(r.mapper->GetPreIntegrationBuildCount(), 3);
  // Subdivided converges to it.
  r.mapper->SetPreIntegrationTableSize(512);
  const std::vector<float> pre = r.run(im, prop, 24, 24);
  r.mapper->SetIntegrationMethod(vtkScanlineVolumeMapper::SUBDIVIDED);
  r.mapper->SetSubdivisions(1);
  const double d1 = maxDiff(r.run(im, prop, 24, 24), pre);
  r.mapper->SetSubdivisions(64);
  const double d64 = maxDiff(r.run(im, prop, 24, 24), pre);
  EXPECT_LT(d64, 0.1 * d1);
  EXPECT_LT(d64, 2e-4);
}

TEST(vtkScanlineVolumeMapper, QuadSplitRebuildsTheSceneAndKeepsLinearFieldsExact)
{
  const double lo[3] = { -0.5, -0.5, -0.5 }, hi[3] = { 0.5, 0.5, 0.5 };
  auto im =
    box(lo, hi, 4, [](double x, double y, double z) { return 0.5 + 0.3 * x - 0.2 * y + 0.4 * z; });
  auto prop = rampProperty(0, 1, 0.8, 0.5);
  Render r;
  r.renderer->GetActiveCamera()->SetPosition(1.5, 1, 2.5);
  EXPECT_EQ(r.mapper->GetQuadSplit(), 2);
  const std::vector<float> two = r.run(im, prop, 24, 24);
  const vtkTypeUInt64 triangles = r.mapper->GetLastTriangleCount();
  r.mapper->SetQuadSplit(3);
  EXPECT_EQ(r.mapper->GetQuadSplit(), 4);
  const std::vector<float> four = r.run(im, prop, 24, 24);
  EXPECT_EQ(r.mapper->GetSceneBuildCount(), 2);
  EXPECT_EQ(r.mapper->GetLastTriangleCount(), 2 * triangles);
  EXPECT_EQ(r.mapper->GetLastStateErrors(), 0u);
  EXPECT_LT(maxDiff(two, four), 1e-5) << "a linear field is exact with either split";
  r.mapper->SetQuadSplit(-7);
  EXPECT_EQ(r.mapper->GetQuadSplit(), 2);
}

TEST(vtkScanlineVolumeMapper, OpaqueSphereOccludesExactlyWhatLiesBehindIt)
{
  // Box [-1,1]^3 of constant medium, an opaque sphere of radius 0.4 at the
  // centre, orthographic view along -z. Behind-sphere rays end at the sphere:
  // alpha = 1 - exp(-tau (1 - zs)) with zs the sphere's front surface height.
  const double lo[3] = { -1, -1, -1 }, hi[3] = { 1, 1, 1 };
  auto im = box(lo, hi, 2);
  auto prop = constantProperty(0.5);
  vtkNew<vtkScanlineVolumeMapper> mapper;
  mapper->SetInputData(im);
  mapper->SetEarlyTerminationOpacity(1.0);
  vtkNew<vtkVolume> vol;
  vol->SetMapper(mapper);
  vol->SetProperty(prop);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.4);
  sphere->SetThetaResolution(256);
  sphere->SetPhiResolution(256);
  vtkNew<vtkPolyDataMapper> pm;
  pm->SetInputConnection(sphere->GetOutputPort());

  vtkNew<vtkActor> actor;
  actor->SetMapper(pm);
  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  ren->AddVolume(vol);
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  // With multisampling the depth buffer read back holds one sample, taken off
  // the pixel centre (1/8 pixel for llvmpipe's 4x pattern), so near the
  // silhouette it is not the depth on the pixel's ray. The analytic check
  // needs single-sample depth.
  win->SetMultiSamples(0);
  win->SetSize(64, 64);
  win->AddRenderer(ren);
  const double dir[3] = { 0, 0, -1 }, up[3] = { 0, 1, 0 }, c[3] = { 0, 0, 0 };
  orthoCamera(ren->GetActiveCamera(), dir, up, 1.2, c);
  ren->ResetCameraClippingRange();
  win->Render();
  vtkNew<vtkImageData> out;
  ASSERT_TRUE(mapper->GetLastImage(out));
  auto* a = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
  ASSERT_NE(a, nullptr);
  const double tau = -std::log(0.5);
  int checked = 0;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i)
    {
      const double x = -1.2 + 2.4 * (i + 0.5) / 64, y = -1.2 + 2.4 * (j + 0.5) / 64;
      const double r2 = x * x + y * y;
      const double alpha = a->GetComponent(j * 64 + i, 3);
      if (std::abs(x) >= 1 || std::abs(y) >= 1)
      {
        EXPECT_EQ(alpha, 0.0);
        continue;
      }
      // Skip the rim, where the tessellated sphere and the true one differ.
      if (std::abs(std::sqrt(r2) - 0.4) < 0.03)
        continue;
      const double L = r2 < 0.16 ? 1 - std::sqrt(0.16 - r2) : 2.0;
      // The depth buffer is 24-bit over the clipping range (~20 units): its
      // quantisation plus the polygonal sphere (256 segments) bound the error.
      EXPECT_NEAR(alpha, 1 - std::exp(-tau * L), 2e-3) << i << "," << j;
      ++checked;
    }
  EXPECT_GT(checked, 2000);
}

namespace
{
struct WindowScene
{
  vtkNew<vtkScanlineVolumeMapper> mapper;
  vtkNew<vtkVolume> volume;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  WindowScene(vtkDataObject* data, vtkVolumeProperty* prop, int w, int h)
  {
    mapper->SetInputDataObject(data);
    volume->SetMapper(mapper);
    volume->SetProperty(prop);
    renderer->AddVolume(volume);
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(w, h);
    window->AddRenderer(renderer);
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->SetPosition(2.0, 1.5, 3.0);
    cam->SetFocalPoint(0, 0, 0);
    cam->SetViewUp(0, 1, 0);
    renderer->ResetCameraClippingRange();
  }
};
} // namespace

TEST(vtkScanlineVolumeMapper, ImageSampleDistanceTracesTheSameRaysAtLowerResolution)
{
  const double lo[3] = { -0.6, -0.5, -0.4 }, hi[3] = { 0.6, 0.5, 0.4 };
  auto im = box(lo, hi, 5, [](double x, double y, double z) { return 1 + x * y - z; });
  auto prop = rampProperty(0, 2, 0.8, 0.5);
  WindowScene s(im, prop, 64, 48);
  s.mapper->SetImageSampleDistance(2);
  s.window->Render();
  vtkNew<vtkImageData> lowRes;
  ASSERT_TRUE(s.mapper->GetLastImage(lowRes));
  EXPECT_EQ(lowRes->GetDimensions()[0], 32);
  EXPECT_EQ(lowRes->GetDimensions()[1], 24);
  // Pixel (i, j) at sample distance 2 is the ray through viewport point
  // (2i + 1, 2j + 1): the same ray as pixel (i, j) of a 32x24 render.
  vtkNew<vtkImageData> direct;
  ASSERT_TRUE(s.mapper->RenderToImage(s.renderer, s.volume, 32, 24, direct));
  auto* a = vtkFloatArray::SafeDownCast(lowRes->GetPointData()->GetScalars());
  auto* b = vtkFloatArray::SafeDownCast(direct->GetPointData()->GetScalars());
  double m = 0, sum = 0;
  for (vtkIdType k = 0; k < 4 * 32 * 24; ++k)
  {
    m = std::max(m, double(std::abs(a->GetValue(k) - b->GetValue(k))));
    sum += b->GetValue(k);
  }
  EXPECT_EQ(m, 0.0);
  EXPECT_GT(sum, 10.0);
}

TEST(vtkScanlineVolumeMapper, DrawsThePremultipliedImageOverTheBackground)
{
  const double lo[3] = { -0.6, -0.5, -0.4 }, hi[3] = { 0.6, 0.5, 0.4 };
  auto im = box(lo, hi, 5, [](double x, double y, double z) { return 1 + x * y - z; });
  auto prop = rampProperty(0, 2, 0.8, 0.5);
  WindowScene s(im, prop, 64, 48);
  s.renderer->SetBackground(0.2, 0.4, 0.6);
  s.window->Render();
  vtkNew<vtkImageData> vol;
  ASSERT_TRUE(s.mapper->GetLastImage(vol));
  auto* rgba = vtkFloatArray::SafeDownCast(vol->GetPointData()->GetScalars());
  vtkNew<vtkUnsignedCharArray> pixels;
  s.window->GetPixelData(0, 0, 63, 47, 0, pixels);
  ASSERT_EQ(pixels->GetNumberOfValues(), 64 * 48 * 3);
  const double bg[3] = { 0.2, 0.4, 0.6 };
  double worst = 0;
  int opaqueish = 0;
  for (int j = 2; j < 46; ++j)
    for (int i = 2; i < 62; ++i)
    {
      const vtkIdType p = j * 64 + i;
      const double A = rgba->GetComponent(p, 3);
      opaqueish += A > 0.3;
      for (int c = 0; c < 3; ++c)
      {
        // Premultiplied "over": C + (1 - A) * background.
        const double expected = rgba->GetComponent(p, c) + (1 - A) * bg[c];
        worst = std::max(worst, std::abs(pixels->GetValue(3 * p + c) / 255.0 - expected));
      }
    }
  EXPECT_GT(opaqueish, 100);
  // Texel centres land on pixel centres, so only the 8-bit framebuffer's
  // rounding remains: half a level per stored value, the background included.
  // Non-premultiplied blending would be off by C * (1 - A), up to ~0.2 here,
  // and a half-texel inset (vtkRayCastImageDisplayHelper) by ~9 levels at
  // the silhouette.
  EXPECT_LT(worst, 1.5 / 255) << "worst " << worst * 255 << " levels";
}

TEST(vtkScanlineVolumeMapper, NumberOfThreadsNeverChangesTheImage)
{
  // VTK's fixed-point ray caster warns it is not deterministic across thread
  // counts; this mapper must be, bit for bit.
  const double lo[3] = { -0.6, -0.5, -0.4 }, hi[3] = { 0.6, 0.5, 0.4 };
  auto im = box(lo, hi, 9, [](double x, double y, double z) { return 1 + x * y - z; });
  auto prop = rampProperty(0, 2, 0.8, 0.5);
  std::vector<float> first;
  for (int threads : { 1, 2, 5, 0 })
  {
    Render r;
    r.renderer->GetActiveCamera()->SetPosition(1.5, 1.1, 2.2);
    r.mapper->SetNumberOfThreads(threads);
    const auto& img = r.run(im, prop, 45, 37);
    ASSERT_FALSE(img.empty());
    if (first.empty())
      first = img;
    EXPECT_EQ(img, first) << threads << " threads";
  }
  vtkNew<vtkScanlineVolumeMapper> m;
  EXPECT_EQ(m->GetNumberOfThreads(), 0);
  m->SetNumberOfThreads(-4);
  EXPECT_EQ(m->GetNumberOfThreads(), 0);
}

// A controller of one process (a plain VTK app, pvbatch without MPI) renders
// serially, without the sort-first exchange: the same image, nothing
// exchanged. The parallel path itself is tested under mpirun
// (ScanlineVolumePlugin.Parallel).
TEST(vtkScanlineVolumeMapper, OneProcessControllerRendersSerially)
{
  const double lo[3] = { -0.6, -0.5, -0.4 }, hi[3] = { 0.6, 0.5, 0.4 };
  auto im = box(lo, hi, 7, [](double x, double y, double z) { return 1 + x * y - z; });
  auto prop = rampProperty(0, 2, 0.8, 0.5);
  std::vector<float> serial;
  for (bool controller : { false, true })
  {
    Render r;
    r.renderer->GetActiveCamera()->SetPosition(1.5, 1.1, 2.2);
    vtkNew<vtkDummyController> one;
    if (controller)
      r.mapper->SetController(one);
    EXPECT_EQ(r.mapper->GetController(), controller ? one.GetPointer() : nullptr);
    const auto& img = r.run(im, prop, 40, 33);
    ASSERT_FALSE(img.empty());
    if (!controller)
      serial = img;
    else
      EXPECT_EQ(img, serial);
    EXPECT_EQ(r.mapper->GetLastBytesSent(), 0);
    EXPECT_EQ(r.mapper->GetLastBytesReceived(), 0);
    // Serial bounds are the data's, in parallel (none here) too.
    const double* b = r.mapper->GetBounds();
    EXPECT_DOUBLE_EQ(b[0], lo[0]);
    EXPECT_DOUBLE_EQ(b[5], hi[2]);
    std::ostringstream os;
    r.mapper->Print(os);
    EXPECT_NE(os.str().find("Controller: "), std::string::npos);
  }
}

// The kernel follows the effects the scene uses, through the VTK API: blend
// modes, clipping planes, the cropping box and opaque props.
TEST(vtkScanlineVolumeMapper, KernelFollowsBlendModeClippingAndOpaqueProps)
{
  const double lo[3] = { -0.6, -0.5, -0.4 }, hi[3] = { 0.6, 0.5, 0.4 };
  auto im = box(lo, hi, 5, [](double x, double y, double z) { return 1 + x * y - z; });
  auto prop = rampProperty(0, 2, 0.8, 0.5);
  WindowScene s(im, prop, 32, 32);
  s.window->Render();
  EXPECT_STREQ(s.mapper->GetLastKernel(), "minimal, perspective, pre-integrated")
    << "no opaque prop: the depth buffer is not even read";
  vtkNew<vtkImageData> plain;
  ASSERT_TRUE(s.mapper->GetLastImage(plain));

  // A plane with the whole box on its kept side: inactive, same bits.
  vtkNew<vtkPlane> outside;
  outside->SetOrigin(-2, 0, 0);
  outside->SetNormal(1, 0, 0);
  s.mapper->AddClippingPlane(outside);
  s.window->Render();
  EXPECT_STREQ(s.mapper->GetLastKernel(), "minimal, perspective, pre-integrated");
  vtkNew<vtkImageData> same;
  ASSERT_TRUE(s.mapper->GetLastImage(same));
  const auto pixels = [](vtkImageData* d)
  {
    auto* a = vtkFloatArray::SafeDownCast(d->GetPointData()->GetScalars());
    return std::vector<float>(a->GetPointer(0), a->GetPointer(0) + 4 * a->GetNumberOfTuples());
  };
  EXPECT_EQ(pixels(same), pixels(plain));

  // A plane through the box: the generic kernel, and half the box gone.
  vtkNew<vtkPlane> through;
  through->SetOrigin(0, 0, 0);
  through->SetNormal(-1, 0, 0);
  s.mapper->AddClippingPlane(through);
  s.window->Render();
  EXPECT_STREQ(s.mapper->GetLastKernel(), "generic");
  vtkNew<vtkImageData> cut;
  ASSERT_TRUE(s.mapper->GetLastImage(cut));
  EXPECT_GT(maxDiff(pixels(cut), pixels(plain)), 0.1);
  s.mapper->RemoveAllClippingPlanes();

  s.mapper->SetBlendModeToMaximumIntensity();
  s.window->Render();
  EXPECT_STREQ(s.mapper->GetLastKernel(), "maximum intensity");
  s.mapper->SetBlendModeToAdditive();
  s.window->Render();
  EXPECT_STREQ(s.mapper->GetLastKernel(), "generic");
  s.mapper->SetBlendModeToComposite();

  // An opaque actor: its depth ends rays, the generic kernel applies it.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.2);
  vtkNew<vtkPolyDataMapper> pm;
  pm->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(pm);
  s.renderer->AddActor(actor);
  s.window->Render();
  EXPECT_STREQ(s.mapper->GetLastKernel(), "generic");
  actor->VisibilityOff();
  s.window->Render();
  EXPECT_STREQ(s.mapper->GetLastKernel(), "minimal, perspective, pre-integrated");
}

namespace
{
// Looking down -z at [-1, 1]^2 (orthographic): the largest difference of an
// n x n image from want(x, y) over the pixels it gives a value for, and how
// many those are.
struct ClosedFormError
{
  double worst = 0;
  int inside = 0;
};
template<typename Want>
ClosedFormError closedFormError(const std::vector<float>& img, int n, Want want)
{
  ClosedFormError e;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const double x = -1 + 2.0 * (i + 0.5) / n, y = -1 + 2.0 * (j + 0.5) / n;
      std::array<double, 4> rgba;
      if (!want(x, y, rgba))
        continue;
      ++e.inside;
      for (int c = 0; c < 4; ++c)
        e.worst = std::max(e.worst, std::abs(img[4 * (j * n + i) + c] - rgba[c]));
    }
  return e;
}

// Opacity 0.6 and colour (s, 1 - s, 0.5) on [0, 1]: the closed forms'
// transfer functions.
vtkSmartPointer<vtkVolumeProperty> rampColourProperty()
{
  auto prop = constantProperty(0.6, 0, 1);
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(0, 0, 1, 0.5);
  colour->AddRGBPoint(1, 1, 0, 0.5);
  prop->SetColor(colour);
  return prop;
}

void lookDown(Render& r)
{
  const double dir[3] = { 0, 0, -1 }, up[3] = { 0, 1, 0 }, focal[3] = { 0, 0, 0 };
  orthoCamera(r.renderer->GetActiveCamera(), dir, up, 1.0, focal);
}
} // namespace

TEST(vtkScanlineVolumeMapper, UnsupportedBlendModeAndBadPlanesAreRefused)
{
  const double lo[3] = { -0.5, -0.5, -0.5 }, hi[3] = { 0.5, 0.5, 0.5 };
  auto im = box(lo, hi, 3);
  const char* expected[] = { "BlendMode 7", "Clipping plane", "has none", "vtkSphere",
    "slice plane has no finite origin" };
  for (int which = 0; which < 5; ++which)
  {
    auto prop = constantProperty(0.5);
    Render r;
    vtkNew<MessageCounter> messages;
    r.mapper->AddObserver(vtkCommand::ErrorEvent, messages);
    r.mapper->AddObserver(vtkCommand::WarningEvent, messages);
    vtkNew<vtkPlane> bad;
    vtkNew<vtkSphere> sphere;
    if (which == 0)
      r.mapper->SetBlendMode(7);
    else if (which == 1)
    {
      bad->SetNormal(0, 0, 0);
      r.mapper->AddClippingPlane(bad);
    }
    else
    {
      r.mapper->SetBlendModeToSlice();
      bad->SetNormal(0, 0, 0);
      if (which == 3)
        prop->SetSliceFunction(sphere);
      else if (which == 4)
        prop->SetSliceFunction(bad);
    }
    r.renderer->GetActiveCamera()->SetPosition(1, 2, 3);
    EXPECT_TRUE(r.run(im, prop, 8, 8).empty()) << which;
    EXPECT_GE(messages->errors, 1);
    EXPECT_NE(messages->text.find(expected[which]), std::string::npos) << messages->text;
  }
}

// SLICE_BLEND through vtkVolumeProperty's SliceFunction: with a linear
// field each pixel shows the transfer functions at the field's value where
// its ray meets the plane (closed form), on image data and on the same box
// as tetrahedra, for an oblique plane.
TEST(vtkScanlineVolumeMapper, SliceBlendShowsTheFieldOnThePlane)
{
  const double lo[3] = { -0.5, -0.5, -0.5 }, hi[3] = { 0.5, 0.5, 0.5 };
  const auto field = [](double x, double y, double z)
  { return 0.5 + 0.5 * z + 0.25 * x - 0.2 * y; };
  auto im = box(lo, hi, 4, field);
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(im);
  tets->Update();
  auto prop = rampColourProperty();
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0.05, 0, 0.1);
  plane->SetNormal(0.4, 0.1, 1);
  prop->SetSliceFunction(plane);
  for (vtkDataObject* data : { static_cast<vtkDataObject*>(im), tets->GetOutputDataObject(0) })
  {
    Render r;
    r.mapper->SetBlendModeToSlice();
    lookDown(r);
    const std::vector<float>& img = r.run(data, prop, 24, 24);
    ASSERT_EQ(img.size(), 24u * 24u * 4u);
    const ClosedFormError e = closedFormError(img, 24,
      [&](double x, double y, std::array<double, 4>& rgba)
      {
        // The pixel's ray is the line (x, y); the plane gives its z.
        const double z = 0.1 - (0.4 * (x - 0.05) + 0.1 * y);
        const double s = field(x, y, z);
        rgba = { 0.6 * s, 0.6 * (1 - s), 0.3, 0.6 };
        return std::max({ std::abs(x), std::abs(y), std::abs(z) }) <= 0.45;
      });
    EXPECT_GT(e.inside, 80);
    EXPECT_LT(e.worst, 1e-5) << data->GetClassName();
  }
}

// ISOSURFACE_BLEND through vtkVolumeProperty's IsoSurfaceValues: a box
// whose field is linear along the view crosses each value on one plane, so
// every pixel inside shows the transfer functions at that value, the
// nearer surface over the farther (closed form), on image data and on the
// same box as tetrahedra alike.
TEST(vtkScanlineVolumeMapper, IsosurfaceBlendShowsTheTransferFunctionsAtEachValue)
{
  const double lo[3] = { -0.5, -0.5, -0.5 }, hi[3] = { 0.5, 0.5, 0.5 };
  auto im = box(lo, hi, 4, [](double, double, double z) { return z + 0.5; });
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(im);
  tets->Update();
  auto prop = rampColourProperty();
  prop->GetIsoSurfaceValues()->SetValue(0, 0.3);
  prop->GetIsoSurfaceValues()->SetValue(1, 0.8);
  // Looking down -z: s = 0.8 is nearer than 0.3.
  const auto surface = [](double s) {
    return std::array<double, 4>{ 0.6 * s, 0.6 * (1 - s), 0.3, 0.6 };
  };
  const auto front = surface(0.8), back = surface(0.3);
  std::array<double, 4> want;
  for (int c = 0; c < 4; ++c)
    want[c] = front[c] + (1 - front[3]) * back[c];
  for (vtkDataObject* data : { static_cast<vtkDataObject*>(im), tets->GetOutputDataObject(0) })
  {
    Render r;
    r.mapper->SetBlendModeToIsoSurface();
    lookDown(r);
    const std::vector<float>& img = r.run(data, prop, 24, 24);
    ASSERT_EQ(img.size(), 24u * 24u * 4u);
    const ClosedFormError e = closedFormError(img, 24,
      [&](double x, double y, std::array<double, 4>& rgba)
      {
        rgba = want;
        return std::abs(x) <= 0.45 && std::abs(y) <= 0.45;
      });
    EXPECT_GT(e.inside, 80);
    EXPECT_LT(e.worst, 1e-5) << data->GetClassName();
  }
  // A NaN value draws nothing and is said once; the finite values still draw.
  Render clean, nan;
  for (Render* r : { &clean, &nan })
  {
    r->mapper->SetBlendModeToIsoSurface();
    lookDown(*r);
  }
  const std::vector<float> finite = clean.run(im, prop, 24, 24);
  vtkNew<MessageCounter> messages;
  nan.mapper->AddObserver(vtkCommand::WarningEvent, messages);
  prop->GetIsoSurfaceValues()->SetValue(2, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(nan.run(im, prop, 24, 24), finite);
  nan.run(im, prop, 24, 24);
  EXPECT_EQ(messages->warnings, 1) << messages->text;
  EXPECT_NE(messages->text.find("NaN or infinite"), std::string::npos) << messages->text;
}

// Volume shading through vtkVolumeProperty. Neutral shading (ambient 1,
// diffuse and specular 0) is the unshaded image bit for bit; VTK's default
// lighting coefficients change it; gradients are computed once per dataset
// and array, not per frame or camera.
TEST(vtkScanlineVolumeMapper, ShadingFollowsTheVolumePropertyAndComputesGradientsOnce)
{
  const double lo[3] = { -0.6, -0.5, -0.4 }, hi[3] = { 0.6, 0.5, 0.4 };
  auto im = box(lo, hi, 5, [](double x, double y, double z) { return 1 + 0.5 * x - 0.3 * y + z; });
  auto prop = rampProperty(0, 2, 0.8, 0.5);
  Render r;
  r.renderer->GetActiveCamera()->SetPosition(1.5, 1.0, 2.5);
  const std::vector<float> plain = r.run(im, prop, 24, 24);
  ASSERT_FALSE(plain.empty());
  prop->ShadeOn();
  prop->SetAmbient(1);
  prop->SetDiffuse(0);
  prop->SetSpecular(0);
  EXPECT_EQ(r.run(im, prop, 24, 24), plain) << "neutral shading";
  prop->SetAmbient(0.2);
  prop->SetDiffuse(0.7);
  prop->SetSpecular(0.4);
  prop->SetSpecularPower(20);
  const std::vector<float> lit = r.run(im, prop, 24, 24);
  EXPECT_STREQ(r.mapper->GetLastKernel(), "generic");
  EXPECT_GT(maxDiff(lit, plain), 0.02);
  for (std::size_t k = 0; k < lit.size(); k += 4)
  {
    ASSERT_LE(lit[k], lit[k + 3] + 1e-6) << "premultiplied: colour <= alpha";
    ASSERT_GE(lit[k], 0.0f);
  }
  r.renderer->GetActiveCamera()->Azimuth(25);
  r.run(im, prop, 24, 24);
  EXPECT_EQ(r.mapper->GetGradientBuildCount(), 1) << "a camera change keeps the gradients";
  r.mapper->SetQuadSplit(4); // a new build: new gradients
  r.run(im, prop, 24, 24);
  EXPECT_EQ(r.mapper->GetGradientBuildCount(), 2);
}

// Gradient opacity through vtkVolumeProperty: VTK's default function (1
// everywhere) is inactive and computes nothing; a function of 0.5 at the
// box's gradient magnitude halves the opacity per unit distance; disabling
// it restores the image bit for bit.
TEST(vtkScanlineVolumeMapper, GradientOpacityFollowsTheVolumeProperty)
{
  const double lo[3] = { -0.6, -0.5, -0.4 }, hi[3] = { 0.6, 0.5, 0.4 };
  auto im = box(lo, hi, 5, [](double x, double y, double z) { return 1 + 0.5 * x - 0.3 * y + z; });
  auto prop = rampProperty(0, 2, 0.8, 0.5);
  Render r;
  r.renderer->GetActiveCamera()->SetPosition(1.5, 1.0, 2.5);
  const std::vector<float> plain = r.run(im, prop, 24, 24);
  ASSERT_FALSE(plain.empty());
  EXPECT_EQ(r.mapper->GetGradientBuildCount(), 0) << "the default function costs nothing";
  vtkNew<vtkPiecewiseFunction> go;
  go->AddPoint(0, 1);
  go->AddPoint(2 * std::sqrt(0.25 + 0.09 + 1.0), 0); // 0.5 at |grad s|
  prop->SetGradientOpacity(go);
  const std::vector<float> half = r.run(im, prop, 24, 24);
  EXPECT_STREQ(r.mapper->GetLastKernel(), "generic");
  EXPECT_EQ(r.mapper->GetGradientBuildCount(), 1);
  double lower = 0;
  for (std::size_t k = 3; k < half.size(); k += 4)
  {
    ASSERT_LE(half[k], plain[k] + 1e-6);
    lower = std::max(lower, double(plain[k] - half[k]));
  }
  EXPECT_GT(lower, 0.05);
  prop->DisableGradientOpacityOn();
  EXPECT_EQ(r.run(im, prop, 24, 24), plain);
}

// ------------------------------------------------------ embedded surfaces

namespace
{
/// The slab [-0.5, 0.5]^3 (constant scalar 1) under an orthographic camera
/// down -z, and a sheet at z = 0.1 over [-2, 2]^2.
struct SheetScene
{
  vtkSmartPointer<vtkImageData> slab;
  vtkNew<vtkPlaneSource> sheet;
  vtkSmartPointer<vtkVolumeProperty> prop = constantProperty(0.4);
  SheetScene()
  {
    const double lo[3] = { -0.5, -0.5, -0.5 }, hi[3] = { 0.5, 0.5, 0.5 };
    slab = box(lo, hi, 3);
    sheet->SetOrigin(-2, -2, 0.1);
    sheet->SetPoint1(2, -2, 0.1);
    sheet->SetPoint2(-2, 2, 0.1);
    sheet->SetResolution(4, 4);
    sheet->Update();
  }
  static void setUp(Render& r, double opacity)
  {
    const double dir[3] = { 0, 0, -1 }, up[3] = { 0, 1, 0 }, focal[3] = { 0, 0, 0 };
    orthoCamera(r.renderer->GetActiveCamera(), dir, up, 1.0, focal);
    vtkProperty* sp = r.mapper->GetSurfaceProperty();
    sp->SetColor(0.2, 0.6, 1.0);
    sp->SetOpacity(opacity);
    sp->SetAmbient(1); // unlit: the colour itself
    sp->SetDiffuse(0);
  }
};

/// The closed form at a pixel inside the slab's square: the slab's front
/// 0.4, the sheet (colour c, alpha a), the back 0.6.
std::array<double, 4> slabWithSheet(const double c[3], double a)
{
  const double sigma = -std::log(1 - 0.4), v[3] = { 1, 0.5, 0.25 };
  const double a1 = -std::expm1(-0.4 * sigma), a2 = -std::expm1(-0.6 * sigma);
  std::array<double, 4> out;
  for (int k = 0; k < 3; ++k)
    out[k] = v[k] * a1 + (1 - a1) * a * c[k] + (1 - a1) * (1 - a) * v[k] * a2;
  out[3] = a1 + (1 - a1) * a + (1 - a1) * (1 - a) * a2;
  return out;
}
} // namespace

// vtkPolyData blocks, and the second input, are embedded surfaces: a
// translucent sheet inside a homogeneous slab gives the closed form at the
// slab's centre and alone around it, whether it comes as a block or on port
// 1 (the same bits); a k-d tree on the volume input still culls.
TEST(vtkScanlineVolumeMapper, EmbeddedSurfacesFromBlocksOrTheSecondInput)
{
  SheetScene sc;
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetBlock(0, sc.slab);
  mb->SetBlock(1, sc.sheet->GetOutput());
  Render asBlock;
  SheetScene::setUp(asBlock, 0.5);
  const std::vector<float> a = asBlock.run(mb, sc.prop, 32, 32);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(asBlock.mapper->GetNumberOfGrids(), 2);
  EXPECT_EQ(asBlock.mapper->GetNumberOfSurfaces(), 1);
  EXPECT_STREQ(asBlock.mapper->GetLastKernel(), "generic");
  const double c[3] = { 0.2, 0.6, 1.0 };
  const std::array<double, 4> want = slabWithSheet(c, 0.5);
  for (int k = 0; k < 4; ++k)
  {
    EXPECT_NEAR(a[4 * (16 * 32 + 16) + k], want[k], 2e-6) << k;
    // Pixel (1, 16) is outside the slab: the sheet alone, premultiplied.
    EXPECT_NEAR(a[4 * (16 * 32 + 1) + k], k < 3 ? 0.5 * c[k] : 0.5, 2e-6) << k;
  }

  Render onPort1;
  SheetScene::setUp(onPort1, 0.5);
  onPort1.mapper->SetSurfaceInputConnection(sc.sheet->GetOutputPort());
  EXPECT_EQ(onPort1.run(sc.slab, sc.prop, 32, 32), a);

  vtkNew<vtkScanlineKdTreeFilter> tree;
  tree->SetInputData(sc.slab);
  tree->Update();
  Render culled;
  SheetScene::setUp(culled, 0.5);
  culled.mapper->SetSurfaceInputConnection(sc.sheet->GetOutputPort());
  culled.mapper->SetCropping(1);
  culled.mapper->SetCroppingRegionPlanes(-0.5, 0.5, -0.5, 0.5, -0.5, 0.0);
  Render uncropped;
  SheetScene::setUp(uncropped, 0.5);
  uncropped.mapper->SetSurfaceInputConnection(sc.sheet->GetOutputPort());
  uncropped.mapper->UseKdTreeOff();
  uncropped.mapper->SetCropping(1);
  uncropped.mapper->SetCroppingRegionPlanes(-0.5, 0.5, -0.5, 0.5, -0.5, 0.0);
  const std::vector<float> withTree = culled.run(tree->GetOutput(), sc.prop, 32, 32);
  EXPECT_TRUE(culled.mapper->GetKdTreeInUse());
  EXPECT_EQ(withTree, uncropped.run(tree->GetOutput(), sc.prop, 32, 32));
}

// A fully transparent surface block changes nothing, bit for bit, and keeps
// the scene's specialised kernel: by SurfaceProperty's opacity, or hidden
// or made transparent through CompositeDataDisplayAttributes. A block
// opacity there acts as SurfaceProperty's does. Under maximum intensity no
// surface is drawn, with a warning.
TEST(vtkScanlineVolumeMapper, TransparentOrHiddenSurfaceBlocksChangeNothing)
{
  SheetScene sc;
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetBlock(0, sc.slab);
  mb->SetBlock(1, sc.sheet->GetOutput());
  Render plain;
  SheetScene::setUp(plain, 1);
  const std::vector<float> volumeOnly = plain.run(sc.slab, sc.prop, 24, 24);
  const std::string kernel = plain.mapper->GetLastKernel();
  EXPECT_EQ(kernel.rfind("minimal", 0), 0u) << kernel;

  Render clear;
  SheetScene::setUp(clear, 0.0);
  EXPECT_EQ(clear.run(mb, sc.prop, 24, 24), volumeOnly);
  EXPECT_EQ(kernel, clear.mapper->GetLastKernel());

  vtkNew<vtkCompositeDataDisplayAttributes> attrs;
  Render hidden;
  SheetScene::setUp(hidden, 1);
  hidden.mapper->SetCompositeDataDisplayAttributes(attrs);
  attrs->SetBlockVisibility(sc.sheet->GetOutput(), false);
  EXPECT_EQ(hidden.run(mb, sc.prop, 24, 24), volumeOnly);
  attrs->SetBlockVisibility(sc.sheet->GetOutput(), true);
  attrs->SetBlockOpacity(sc.sheet->GetOutput(), 0.0);
  EXPECT_EQ(hidden.run(mb, sc.prop, 24, 24), volumeOnly);
  attrs->SetBlockOpacity(sc.sheet->GetOutput(), 0.5);
  Render half;
  SheetScene::setUp(half, 0.5);
  EXPECT_EQ(hidden.run(mb, sc.prop, 24, 24), half.run(mb, sc.prop, 24, 24));

  vtkNew<MessageCounter> messages;
  Render mip;
  SheetScene::setUp(mip, 1);
  mip.mapper->AddObserver(vtkCommand::WarningEvent, messages);
  mip.mapper->SetBlendModeToMaximumIntensity();
  plain.mapper->SetBlendModeToMaximumIntensity();
  EXPECT_EQ(mip.run(mb, sc.prop, 24, 24), plain.run(sc.slab, sc.prop, 24, 24));
  mip.run(mb, sc.prop, 24, 24);
  EXPECT_EQ(messages->warnings, 1) << "said once: " << messages->text;
  EXPECT_NE(messages->text.find("COMPOSITE_BLEND only"), std::string::npos) << messages->text;
}

// A lit sphere (vtkSphereSource, with its normals) under the default
// headlight: where the ray meets the pole facing the eye, n = l = view and
// the Phong formula gives ambient c + diffuse c + specular s, with s the
// property's specular colour (vtkProperty::SetColor sets it to c too).
// Colour scalars on the points replace the ambient and diffuse colour, not
// the specular one, unless SurfaceScalarVisibility is off.
TEST(vtkScanlineVolumeMapper, SurfacesAreLitWithThePhongModel)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.3);
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(64);
  sphere->Update();
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetBlock(0, sphere->GetOutput());
  Render r;
  r.renderer->GetActiveCamera()->SetPosition(0, 0, 3);
  vtkProperty* sp = r.mapper->GetSurfaceProperty();
  sp->SetColor(0.8, 0.6, 0.4);
  sp->SetAmbient(0.1);
  sp->SetDiffuse(0.7);
  sp->SetSpecular(0.2);
  sp->SetSpecularPower(10);
  auto prop = constantProperty(0.4);
  const std::vector<float> img = r.run(mb, prop, 33, 33);
  ASSERT_FALSE(img.empty());
  const float* centre = &img[4 * (16 * 33 + 16)];
  const double c[3] = { 0.8, 0.6, 0.4 };
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(centre[k], 0.1 * c[k] + 0.7 * c[k] + 0.2 * c[k], 2e-3) << k;
  EXPECT_FLOAT_EQ(centre[3], 1.0f);
  EXPECT_EQ(img[3], 0.0f) << "the corner misses the sphere";

  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(sphere->GetOutput()->GetNumberOfPoints());
  for (vtkIdType p = 0; p < colours->GetNumberOfTuples(); ++p)
    colours->SetTypedTuple(p, std::array<unsigned char, 3>{ 51, 102, 204 }.data());
  vtkNew<vtkPolyData> coloured;
  coloured->ShallowCopy(sphere->GetOutput());
  coloured->GetPointData()->SetScalars(colours);
  mb->SetBlock(0, coloured);
  const std::vector<float> byScalars = r.run(mb, prop, 33, 33);
  const double cs[3] = { 0.2, 0.4, 0.8 };
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(byScalars[4 * (16 * 33 + 16) + k], 0.8 * cs[k] + 0.2 * c[k], 2e-3) << k;
  r.mapper->SurfaceScalarVisibilityOff();
  EXPECT_LT(maxDiff(r.run(mb, prop, 33, 33), img), 1e-7);
}

// The vtkVolume's matrix places the data: a rotated, unevenly scaled and
// moved volume renders as the same data moved by vtkTransformFilter under
// the identity, unshaded and shaded (world lengths and world gradients);
// GetBounds stays in the data's coordinates; a new matrix rebuilds.
TEST(vtkScanlineVolumeMapper, VolumeMatrixActsAsTransformingTheData)
{
  const double lo[3] = { -0.6, -0.5, -0.4 }, hi[3] = { 0.6, 0.5, 0.4 };
  auto im = box(lo, hi, 5, [](double x, double y, double z) { return 1 + 0.5 * x - 0.3 * y + z; });
  auto prop = rampProperty(0, 2, 0.8, 0.5);
  vtkNew<vtkTransform> t;
  t->Translate(0.3, -0.2, 0.1);
  t->RotateWXYZ(35, 1, 1, 0.2);
  t->Scale(1.5, 0.7, 1.2);
  vtkNew<vtkTransformFilter> moved;
  moved->SetInputData(im);
  moved->SetTransform(t);
  moved->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  moved->Update();
  const double dir[3] = { -0.3, -0.5, -1 }, up[3] = { 0, 1, 0 }, focal[3] = { 0.3, -0.2, 0.1 };
  for (int shade = 0; shade < 2; ++shade)
  {
    prop->SetShade(shade);
    Render byMatrix, byData, plain;
    for (Render* r : { &byMatrix, &byData, &plain })
      orthoCamera(r->renderer->GetActiveCamera(), dir, up, 1.3, focal);
    byMatrix.volume->SetUserTransform(t);
    const std::vector<float> a = byMatrix.run(im, prop, 40, 40);
    const std::vector<float> b = byData.run(moved->GetOutput(), prop, 40, 40);
    const std::vector<float> c = plain.run(im, prop, 40, 40);
    ASSERT_FALSE(a.empty());
    ASSERT_EQ(a.size(), b.size());
    EXPECT_LT(maxDiff(a, b), 1e-5) << "shade " << shade;
    EXPECT_GT(maxDiff(a, c), 0.05) << "the matrix must matter";
    double alpha = 0;
    for (std::size_t k = 3; k < a.size(); k += 4)
      alpha += a[k];
    EXPECT_GT(alpha, 20.0);
    const double* bounds = byMatrix.mapper->GetBounds();
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_DOUBLE_EQ(bounds[2 * k], lo[k]);
      EXPECT_DOUBLE_EQ(bounds[2 * k + 1], hi[k]);
    }
    EXPECT_EQ(byMatrix.mapper->GetSceneBuildCount(), 1);
    byMatrix.run(im, prop, 40, 40);
    EXPECT_EQ(byMatrix.mapper->GetSceneBuildCount(), 1) << "the same matrix keeps the scene";
    byMatrix.volume->SetUserTransform(nullptr);
    EXPECT_EQ(byMatrix.run(im, prop, 40, 40), c) << "back to the identity";
    EXPECT_EQ(byMatrix.mapper->GetSceneBuildCount(), 2);
  }
}

// The cropping box is in the data's coordinates. Under a quarter turn, an
// uneven scale and a move it maps to a world box: cropping the transformed
// volume equals cropping the moved data by that box, through the six world
// planes the mapper makes of it.
TEST(vtkScanlineVolumeMapper, CroppingStaysInDataCoordinatesUnderTheMatrix)
{
  const double lo[3] = { -0.6, -0.5, -0.4 }, hi[3] = { 0.6, 0.5, 0.4 };
  auto im = box(lo, hi, 5, [](double x, double y, double z) { return 1 + 0.5 * x - 0.3 * y + z; });
  auto prop = rampProperty(0, 2, 0.8, 0.5);
  vtkNew<vtkTransform> t;
  t->Translate(0.2, 0.1, -0.3);
  t->RotateZ(90);
  t->Scale(1.5, 0.7, -1.2); // a reflection too
  vtkNew<vtkTransformFilter> moved;
  moved->SetInputData(im);
  moved->SetTransform(t);
  moved->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  moved->Update();
  const double crop[6] = { -0.2, 0.5, -0.45, 0.1, -0.1, 0.3 };
  double world[6] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MIN, VTK_DOUBLE_MAX, VTK_DOUBLE_MIN,
    VTK_DOUBLE_MAX, VTK_DOUBLE_MIN };
  for (int k = 0; k < 8; ++k)
  {
    const double p[3] = { crop[k & 1], crop[2 + ((k >> 1) & 1)], crop[4 + (k >> 2)] };
    double w[3];
    t->TransformPoint(p, w);
    for (int a = 0; a < 3; ++a)
    {
      world[2 * a] = std::min(world[2 * a], w[a]);
      world[2 * a + 1] = std::max(world[2 * a + 1], w[a]);
    }
  }
  const double dir[3] = { -0.4, -0.3, -1 }, up[3] = { 0, 1, 0 }, focal[3] = { 0.2, 0.1, -0.3 };
  Render byMatrix, byData;
  for (Render* r : { &byMatrix, &byData })
  {
    orthoCamera(r->renderer->GetActiveCamera(), dir, up, 1.2, focal);
    r->mapper->SetCropping(1);
  }
  byMatrix.volume->SetUserTransform(t);
  byMatrix.mapper->SetCroppingRegionPlanes(crop);
  byData.mapper->SetCroppingRegionPlanes(world);
  const std::vector<float> a = byMatrix.run(im, prop, 40, 40);
  const std::vector<float> b = byData.run(moved->GetOutput(), prop, 40, 40);
  ASSERT_FALSE(a.empty());
  EXPECT_LT(maxDiff(a, b), 1e-5);
  byData.mapper->SetCropping(0);
  EXPECT_GT(maxDiff(a, byData.run(moved->GetOutput(), prop, 40, 40)), 0.05) << "the crop must cut";
}

// A matrix that is not an invertible affine map is refused with an error,
// and an attached k-d tree is left unused under a transform, with a
// warning, without changing the image.
TEST(vtkScanlineVolumeMapper, BadVolumeMatricesAreRefusedAndTheTreeIsSetAside)
{
  const double lo[3] = { -0.5, -0.5, -0.5 }, hi[3] = { 0.5, 0.5, 0.5 };
  auto im = box(lo, hi, 4);
  auto prop = constantProperty(0.5);
  for (int which = 0; which < 3; ++which)
  {
    Render r;
    vtkNew<MessageCounter> messages;
    r.mapper->AddObserver(vtkCommand::ErrorEvent, messages);
    vtkNew<vtkMatrix4x4> m;
    if (which == 0)
      m->SetElement(1, 1, 0); // singular
    else if (which == 1)
      m->SetElement(3, 0, 0.5); // projective
    else
      m->SetElement(0, 3, std::numeric_limits<double>::quiet_NaN());
    r.volume->SetUserMatrix(m);
    r.renderer->GetActiveCamera()->SetPosition(1, 2, 3);
    EXPECT_TRUE(r.run(im, prop, 8, 8).empty()) << which;
    EXPECT_NE(messages->text.find("matrix"), std::string::npos) << messages->text;
  }
  vtkNew<vtkScanlineKdTreeFilter> tree;
  tree->SetInputData(im);
  tree->Update();
  vtkNew<vtkTransform> t;
  t->RotateX(20);
  t->Scale(2, 1, 1);
  Render withTree, without;
  vtkNew<MessageCounter> warnings;
  withTree.mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  for (Render* r : { &withTree, &without })
  {
    r->volume->SetUserTransform(t);
    r->renderer->GetActiveCamera()->SetPosition(1, 2, 3);
  }
  without.mapper->UseKdTreeOff();
  const std::vector<float> a = withTree.run(tree->GetOutput(), prop, 16, 16);
  EXPECT_FALSE(withTree.mapper->GetKdTreeInUse());
  EXPECT_NE(warnings->text.find("has a transform"), std::string::npos) << warnings->text;
  EXPECT_EQ(a, without.run(tree->GetOutput(), prop, 16, 16));
}

// An embedded, lit surface under the matrix: its points move with the
// volume and its normals by the inverse transpose, as vtkTransformFilter
// moves them; an uneven scale tells the two normal rules apart.
TEST(vtkScanlineVolumeMapper, EmbeddedSurfacesMoveAndAreLitUnderTheMatrix)
{
  const double lo[3] = { -0.6, -0.5, -0.4 }, hi[3] = { 0.6, 0.5, 0.4 };
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.3);
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(32);
  sphere->Update();
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetBlock(0, box(lo, hi, 5, [](double x, double, double z) { return 1 + 0.5 * x + z; }));
  mb->SetBlock(1, sphere->GetOutput());
  vtkNew<vtkTransform> t;
  t->Translate(0.1, 0.2, -0.1);
  t->RotateWXYZ(40, 0.3, 1, 0.5);
  t->Scale(2.0, 0.6, 1.1);
  vtkNew<vtkTransformFilter> moved;
  moved->SetInputData(mb);
  moved->SetTransform(t);
  moved->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  moved->Update();
  auto prop = rampProperty(0, 2, 0.6, 0.5);
  const double dir[3] = { -0.2, -0.3, -1 }, up[3] = { 0, 1, 0 }, focal[3] = { 0.1, 0.2, -0.1 };
  Render byMatrix, byData;
  for (Render* r : { &byMatrix, &byData })
  {
    orthoCamera(r->renderer->GetActiveCamera(), dir, up, 1.4, focal);
    vtkProperty* sp = r->mapper->GetSurfaceProperty();
    sp->SetColor(0.8, 0.6, 0.4);
    sp->SetAmbient(0.1);
    sp->SetDiffuse(0.7);
    sp->SetSpecular(0.3);
    sp->SetSpecularPower(10);
  }
  byMatrix.volume->SetUserTransform(t);
  const std::vector<float> a = byMatrix.run(mb, prop, 40, 40);
  const std::vector<float> b = byData.run(moved->GetOutputDataObject(0), prop, 40, 40);
  ASSERT_FALSE(a.empty());
  EXPECT_LT(maxDiff(a, b), 1e-5);
  const float* centre = &a[4 * (20 * 40 + 20)];
  EXPECT_FLOAT_EQ(centre[3], 1.0f) << "the opaque sphere is at the centre";
}

namespace
{
/// Counts the mapper's progress events; with `abortAt` >= 0 asks the render
/// window to abort at that event.
struct ProgressObserver : public vtkCommand
{
  static ProgressObserver* New() { return new ProgressObserver; }
  std::vector<double> seen;
  int abortAt = -1;
  vtkRenderWindow* window = nullptr;
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    seen.push_back(*static_cast<double*>(data));
    if (abortAt >= 0 && static_cast<int>(seen.size()) > abortAt && window)
      window->SetAbortRender(1);
  }
};
} // namespace

TEST(vtkScanlineVolumeMapper, ProgressEventsAndAnAbortedFrameDrawsNothing)
{
  const double lo[3] = { -1, -1, -1 }, hi[3] = { 1, 1, 1 };
  auto im = box(lo, hi, 9, [](double x, double y, double z) { return 1 + 0.3 * x - 0.2 * y * z; });
  vtkNew<vtkScanlineVolumeMapper> mapper;
  mapper->SetInputData(im);
  vtkNew<vtkVolume> vol;
  vol->SetMapper(mapper);
  vol->SetProperty(constantProperty(0.4));
  vtkNew<vtkRenderer> ren;
  ren->AddVolume(vol);
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->SetSize(96, 96);
  win->AddRenderer(ren);
  win->Render();
  vtkNew<ProgressObserver> progress;
  progress->window = win;
  mapper->AddObserver(vtkCommand::VolumeMapperRenderProgressEvent, progress);
  win->Render();
  // 12 bands of 8 lines: one event per band the calling thread finished,
  // and 1 at the end.
  ASSERT_GE(progress->seen.size(), 1u);
  EXPECT_TRUE(std::is_sorted(progress->seen.begin(), progress->seen.end()));
  EXPECT_EQ(progress->seen.back(), 1.0);
  mapper->SetNumberOfThreads(1);
  progress->seen.clear();
  win->Render();
  EXPECT_EQ(progress->seen.size(), 12u) << "one thread: every band";
  mapper->SetNumberOfThreads(0);
  EXPECT_FALSE(mapper->GetLastFrameAborted());
  vtkNew<vtkImageData> whole;
  ASSERT_TRUE(mapper->GetLastImage(whole));

  // Abort at the first event: nothing drawn, no image kept, no message.
  progress->seen.clear();
  progress->abortAt = 0;
  vtkNew<MessageCounter> messages;
  mapper->AddObserver(vtkCommand::ErrorEvent, messages);
  mapper->AddObserver(vtkCommand::WarningEvent, messages);
  win->Render();
  EXPECT_TRUE(mapper->GetLastFrameAborted());
  EXPECT_EQ(progress->seen.size(), 1u) << "the bands after the abort were skipped";
  vtkNew<vtkImageData> none;
  EXPECT_FALSE(mapper->GetLastImage(none));
  EXPECT_EQ(messages->errors + messages->warnings, 0) << messages->text;

  // The next frame is the uninterrupted one, bit for bit.
  progress->abortAt = -1;
  win->SetAbortRender(0);
  win->Render();
  EXPECT_FALSE(mapper->GetLastFrameAborted());
  vtkNew<vtkImageData> again;
  ASSERT_TRUE(mapper->GetLastImage(again));
  auto* a = vtkFloatArray::SafeDownCast(whole->GetPointData()->GetScalars());
  auto* b = vtkFloatArray::SafeDownCast(again->GetPointData()->GetScalars());
  ASSERT_EQ(a->GetNumberOfValues(), b->GetNumberOfValues());
  EXPECT_TRUE(
    std::equal(a->GetPointer(0), a->GetPointer(0) + a->GetNumberOfValues(), b->GetPointer(0)));
}

// A frame that cannot fit in memory is refused with both sizes, before the
// core allocates it, and draws nothing; the next frame that fits is drawn as
// if nothing had happened (Testing/Stability.md, case 11).
TEST(vtkScanlineVolumeMapper, AFrameThatCannotFitIsRefusedAndTheNextOneDrawn)
{
  const double lo[3] = { -1, -1, -1 }, hi[3] = { 1, 1, 1 };
  auto im = box(lo, hi, 5, [](double x, double, double) { return 1 + 0.3 * x; });
  vtkNew<vtkScanlineVolumeMapper> mapper;
  mapper->SetInputData(im);
  vtkNew<vtkVolume> vol;
  vol->SetMapper(mapper);
  vol->SetProperty(constantProperty(0.4));
  vtkNew<vtkRenderer> ren;
  ren->AddVolume(vol);
  ren->ResetCamera();
  vtkNew<slvt::MessageCounter> messages;
  mapper->AddObserver(vtkCommand::ErrorEvent, messages);
  mapper->AddObserver(vtkCommand::WarningEvent, messages);
  vtkNew<vtkImageData> before;
  ASSERT_TRUE(mapper->RenderToImage(ren, vol, 24, 16, before)) << messages->text;
  // 2^17 x 2^17 pixels: 256 GiB of RGBA.
  vtkNew<vtkImageData> huge;
  EXPECT_FALSE(mapper->RenderToImage(ren, vol, 1 << 17, 1 << 17, huge));
  EXPECT_GE(messages->errors, 1);
  EXPECT_NE(messages->text.find("The frame needs at least 262144 MiB"), std::string::npos)
    << messages->text;
  EXPECT_NE(messages->text.find("nothing drawn"), std::string::npos) << messages->text;
  vtkNew<vtkImageData> kept;
  EXPECT_FALSE(mapper->GetLastImage(kept)) << "no image is kept from the refused frame";
  vtkNew<vtkImageData> after;
  ASSERT_TRUE(mapper->RenderToImage(ren, vol, 24, 16, after));
  auto* a = vtkFloatArray::SafeDownCast(before->GetPointData()->GetScalars());
  auto* b = vtkFloatArray::SafeDownCast(after->GetPointData()->GetScalars());
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->GetNumberOfValues(), b->GetNumberOfValues());
  EXPECT_TRUE(
    std::equal(a->GetPointer(0), a->GetPointer(0) + a->GetNumberOfValues(), b->GetPointer(0)));
}

namespace
{
/// Opaque only in a band of [0.7, 0.9]: a feature in a smooth field.
vtkSmartPointer<vtkVolumeProperty> featureProperty(double peak = 0.6)
{
  auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> c;
  c->AddRGBPoint(0, 0.1, 0.2, 1.0);
  c->AddRGBPoint(1, 1.0, 0.3, 0.1);
  vtkNew<vtkPiecewiseFunction> o;
  o->AddPoint(0, 0);
  o->AddPoint(0.7, 0);
  o->AddPoint(0.8, peak);
  o->AddPoint(0.9, 0);
  o->AddPoint(1, 0);
  prop->SetColor(c);
  prop->SetScalarOpacity(o);
  prop->SetScalarOpacityUnitDistance(0.1);
  return prop;
}

double featureField(double x, double y, double z)
{
  return 0.5 + 0.45 * std::sin(2.1 * x + 0.5 * y) * std::cos(1.7 * z);
}
} // namespace

// Empty-space skipping is exact: the same bits on and off, for one block and
// for overlapping blocks, under each integration method; it classifies once
// per dataset and transfer function (not per camera), and only under
// composite blending.
TEST(vtkScanlineVolumeMapper, EmptySpaceSkippingChangesNoPixel)
{
  const double lo[3] = { -1, -1, -1 }, hi[3] = { 1, 1, 1 };
  const double lo2[3] = { 0.3, -0.6, -0.5 }, hi2[3] = { 1.6, 0.8, 1.2 };
  auto one = box(lo, hi, 16, featureField);
  vtkNew<vtkMultiBlockDataSet> two;
  two->SetBlock(0, box(lo, hi, 14, featureField));
  two->SetBlock(1, box(lo2, hi2, 11, featureField));
  auto prop = featureProperty();
  vtkNew<vtkScanlineVolumeMapper> defaults;
  EXPECT_EQ(defaults->GetEmptySpaceSkipping(), 1);
  defaults->SetEmptySpaceSkipping(5);
  EXPECT_EQ(defaults->GetEmptySpaceSkipping(), 1);
  for (vtkDataObject* data : std::initializer_list<vtkDataObject*>{ one, two })
    for (int method :
      { vtkScanlineVolumeMapper::HOMOGENEOUS, vtkScanlineVolumeMapper::PRE_INTEGRATED })
    {
      Render on, off;
      for (Render* r : { &on, &off })
      {
        r->mapper->SetIntegrationMethod(method);
        r->mapper->SetEarlyTerminationOpacity(0.99);
        r->renderer->GetActiveCamera()->SetPosition(2.5, 1.5, 3.5);
      }
      off.mapper->EmptySpaceSkippingOff();
      const std::vector<float> a = on.run(data, prop, 40, 40);
      const std::vector<float> b = off.run(data, prop, 40, 40);
      ASSERT_EQ(a.size(), 40u * 40 * 4);
      EXPECT_EQ(maxDiff(a, b), 0.0) << data->GetClassName() << " method " << method;
      double alpha = 0;
      for (std::size_t k = 3; k < a.size(); k += 4)
        alpha += a[k];
      EXPECT_GT(alpha, 5.0) << "the feature shows";
      EXPECT_GT(on.mapper->GetLastEmptySpaceTriangleCount(), 0u);
      EXPECT_EQ(off.mapper->GetLastEmptySpaceTriangleCount(), 0u);
      EXPECT_LT(on.mapper->GetLastActiveTriangleCount(), off.mapper->GetLastActiveTriangleCount());
      EXPECT_GT(on.mapper->GetEmptyCellCount(), 0u);
      EXPECT_LT(on.mapper->GetEmptyCellCount(), on.mapper->GetClassifiedCellCount());
      EXPECT_EQ(off.mapper->GetEmptySpaceBuildCount(), 0);
      // A camera change classifies nothing again; a transfer function does.
      on.renderer->GetActiveCamera()->Azimuth(40);
      on.run(data, prop, 40, 40);
      EXPECT_EQ(on.mapper->GetEmptySpaceBuildCount(), 1);
      EXPECT_GE(on.mapper->GetLastEmptySpaceBuildTime(), 0.0);
      auto other = featureProperty(0.3);
      on.run(data, other, 40, 40);
      EXPECT_EQ(on.mapper->GetEmptySpaceBuildCount(), 2);
      // Maximum intensity reads every crossing's scalar: nothing left out.
      on.mapper->SetBlendModeToMaximumIntensity();
      on.run(data, other, 40, 40);
      EXPECT_EQ(on.mapper->GetLastEmptySpaceTriangleCount(), 0u);
    }
  std::ostringstream os;
  defaults->Print(os);
  EXPECT_NE(os.str().find("EmptySpaceSkipping: 1"), std::string::npos);
}
