// Class test of vtkScanlineVolumeMapper: settings, inputs, statistics, caching
// and the real render path with opaque geometry (needs an X server).
#include "ScanlineTestUtil.h"

#include <vtkActor.h>
#include <vtkAutoInit.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkPartitionedDataSet.h>
#include <vtkPartitionedDataSetCollection.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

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
  r.renderer->GetActiveCamera()->Azimuth(30);
  r.run(im, prop, 16, 16);
  r.renderer->GetActiveCamera()->Elevation(20);
  r.run(im, prop, 20, 12);
  EXPECT_EQ(r.mapper->GetSceneBuildCount(), 1);
  // A new array selection or modified data does rebuild.
  r.mapper->SelectScalarArray("s");
  r.mapper->SetScalarModeToUsePointFieldData();
  r.run(im, prop, 16, 16);
  EXPECT_EQ(r.mapper->GetSceneBuildCount(), 2);
  im->Modified();
  r.run(im, prop, 16, 16);
  EXPECT_EQ(r.mapper->GetSceneBuildCount(), 3);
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
