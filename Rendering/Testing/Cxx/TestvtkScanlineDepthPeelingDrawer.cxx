// Class test of vtkScanlineDepthPeelingDrawer, through the mapper inside
// VTK's dual depth peeling (UseDepthPeelingForVolumes): translucent and
// opaque planes inside a homogeneous box against the closed form of the
// layers composited in depth order, and against VTK's GPU ray caster in the
// same peeling (needs an X server).
#include "ScanlineTestUtil.h"

#include <vtkActor.h>
#include <vtkAutoInit.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingVolumeOpenGL2);

using namespace slvt;

namespace
{
constexpr int kSize = 64;
const double kVolume[3] = { 1, 0.5, 0.25 }; // constantProperty's colour

struct Layer
{
  double z, rgb[3], opacity;
};

/// A box [-1, 1]^3 of opacity 0.5 per unit with unlit planes across it at
/// heights z, seen along -z in parallel projection; the window's pixels.
std::vector<unsigned char> render(const std::vector<Layer>& planes, bool scanline, bool peelVolumes,
  int* errors = nullptr, bool perspective = false)
{
  const double lo[3] = { -1, -1, -1 }, hi[3] = { 1, 1, 1 };
  auto im = box(lo, hi, 5);
  auto prop = constantProperty(0.5);
  vtkNew<vtkScanlineVolumeMapper> ours;
  ours->SetEarlyTerminationOpacity(1.0);
  vtkNew<vtkGPUVolumeRayCastMapper> gpu;
  gpu->SetSampleDistance(0.01);
  gpu->AutoAdjustSampleDistancesOff();
  vtkVolumeMapper* mapper = scanline ? static_cast<vtkVolumeMapper*>(ours) : gpu;
  mapper->SetInputData(im);
  vtkNew<vtkVolume> vol;
  vol->SetMapper(mapper);
  vol->SetProperty(prop);
  vtkNew<vtkRenderer> ren;
  ren->AddVolume(vol);
  for (const Layer& l : planes)
  {
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-1.5, -1.5, l.z);
    plane->SetPoint1(1.5, -1.5, l.z);
    plane->SetPoint2(-1.5, 1.5, l.z);
    vtkNew<vtkPolyDataMapper> pm;
    pm->SetInputConnection(plane->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(pm);
    actor->GetProperty()->SetColor(const_cast<double*>(l.rgb));
    actor->GetProperty()->SetOpacity(l.opacity);
    actor->GetProperty()->LightingOff();
    ren->AddActor(actor);
  }
  ren->SetBackground(0, 0, 0);
  ren->SetUseDepthPeeling(1);
  ren->SetUseDepthPeelingForVolumes(peelVolumes);
  ren->SetMaximumNumberOfPeels(8);
  ren->SetOcclusionRatio(0.0);
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->SetMultiSamples(0);
  win->SetAlphaBitPlanes(1);
  win->SetSize(kSize, kSize);
  win->AddRenderer(ren);
  vtkNew<MessageCounter> messages;
  ours->AddObserver(vtkCommand::ErrorEvent, messages);
  ours->AddObserver(vtkCommand::WarningEvent, messages);
  const double dir[3] = { 0, 0, -1 }, up[3] = { 0, 1, 0 }, c[3] = { 0, 0, 0 };
  win->Render(); // the first render resets the camera
  orthoCamera(ren->GetActiveCamera(), dir, up, 1.5, c);
  if (perspective)
  {
    vtkCamera* cam = ren->GetActiveCamera();
    cam->SetParallelProjection(0);
    cam->SetPosition(0.8, 0.6, 3.5);
    cam->SetViewAngle(40);
  }
  ren->ResetCameraClippingRange();
  win->Render();
  vtkNew<vtkUnsignedCharArray> pixels;
  win->GetPixelData(0, 0, kSize - 1, kSize - 1, 0, pixels);
  if (errors)
    *errors = messages->errors + messages->warnings;
  return std::vector<unsigned char>(
    pixels->GetPointer(0), pixels->GetPointer(0) + 3 * kSize * kSize);
}

/// The closed form at a pixel inside the box: the volume's slabs between
/// the planes and the planes themselves, front to back over black; an
/// opaque plane ends it.
std::array<double, 3> expected(std::vector<Layer> planes)
{
  std::sort(planes.begin(), planes.end(), [](const Layer& a, const Layer& b) { return a.z > b.z; });
  const double tau = std::log(2.0);
  std::array<double, 3> C = { 0, 0, 0 };
  double T = 1, top = 1e9;
  const auto inBox = [](double from, double to)
  { return std::max(0.0, std::min(from, 1.0) - std::max(to, -1.0)); };
  const auto add = [&](const double rgb[3], double alpha)
  {
    for (int k = 0; k < 3; ++k)
      C[k] += T * alpha * rgb[k];
    T *= 1 - alpha;
  };
  for (const Layer& l : planes)
  {
    add(kVolume, 1 - std::exp(-tau * inBox(top, l.z)));
    add(l.rgb, l.opacity);
    top = l.z;
    if (l.opacity >= 1)
      return C;
  }
  add(kVolume, 1 - std::exp(-tau * inBox(top, -1e9)));
  return C;
}

/// Largest difference, in 8-bit levels, from `want` over the pixels well
/// inside the box's square.
double insideError(const std::vector<unsigned char>& px, const std::array<double, 3>& want)
{
  double worst = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i)
    {
      const double x = -1.5 + 3.0 * (i + 0.5) / kSize, y = -1.5 + 3.0 * (j + 0.5) / kSize;
      if (std::abs(x) > 0.9 || std::abs(y) > 0.9)
        continue;
      for (int k = 0; k < 3; ++k)
        worst = std::max(worst, std::abs(px[3 * (j * kSize + i) + k] - 255 * want[k]));
    }
  return worst;
}

double levelsApart(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    worst = std::max(worst, std::abs(double(a[k]) - b[k]));
  return worst;
}
} // namespace

TEST(vtkScanlineDepthPeelingDrawer, TranslucentPlaneInsideTheVolumeIsInDepthOrder)
{
  const std::vector<Layer> planes = { { 0.0, { 1, 0, 0 }, 0.4 } };
  int messages = 0;
  const auto px = render(planes, true, true, &messages);
  EXPECT_EQ(messages, 0);
  const auto want = expected(planes);
  EXPECT_LE(insideError(px, want), 2.0);
  // Drawn behind the plane (without peeling for volumes) is 13 levels off
  // in green: the check can tell.
  const auto behind = render(planes, true, false);
  EXPECT_GT(insideError(behind, want), 10.0);
  // Outside the box only the plane: 0.4 red.
  EXPECT_NEAR(px[0], 0.4 * 255, 1.5);
  EXPECT_EQ(px[1], 0);
}

TEST(vtkScanlineDepthPeelingDrawer, CrossingTranslucentPlanesAndAnOpaqueOne)
{
  // Two translucent planes in the volume and an opaque one behind them.
  const std::vector<Layer> planes = { { 0.5, { 1, 0, 0 }, 0.4 }, { -0.1, { 0, 1, 0 }, 0.3 },
    { -0.6, { 0, 0, 1 }, 1.0 } };
  const auto px = render(planes, true, true);
  EXPECT_LE(insideError(px, expected(planes)), 2.0);
  // A translucent plane in front of the whole volume.
  const std::vector<Layer> front = { { 1.3, { 0, 1, 1 }, 0.5 } };
  EXPECT_LE(insideError(render(front, true, true), expected(front)), 2.0);
}

TEST(vtkScanlineDepthPeelingDrawer, MatchesTheGpuRayCasterInTheSamePeeling)
{
  const std::vector<Layer> planes = { { 0.3, { 1, 0, 0 }, 0.4 }, { -0.4, { 0, 0, 1 }, 0.5 } };
  const auto ours = render(planes, true, true);
  const auto gpu = render(planes, false, true);
  const auto want = expected(planes);
  EXPECT_LE(insideError(ours, want), 2.0);
  // The GPU ray caster's own error on this closed form, for the record.
  const double gpuError = insideError(gpu, want);
  std::cout << "GPU ray caster: " << gpuError << " levels off the closed form; ours "
            << insideError(ours, want) << "; apart " << levelsApart(ours, gpu) << "\n";
  EXPECT_LE(levelsApart(ours, gpu), gpuError + 3.0);
  // In perspective, seen obliquely: the two side by side, but for the
  // silhouettes' pixels, which the two rasterize differently.
  const auto a = render(planes, true, true, nullptr, true);
  const auto b = render(planes, false, true, nullptr, true);
  std::cout << "perspective: " << levelsApart(a, b) << " levels apart at most\n";
  EXPECT_LE(levelsApart(a, b), 3.0);
}
