// What each effect costs: frame times of the plain volume, of each
// effect alone and of all together, measured side by side; and, for
// callgrind, one frame of a chosen row between client requests, so that
// instruction counts cover that frame only. A benchmark, not a test.
//
//   effect-costs --time [--runs N] [--size N] [--scenes bluntfin,overlap]
//       prints one CSV line per scene and row: median seconds of N
//       interleaved window frames, the ratio to the plain row's median, the
//       fragment count and the kernel that ran.
//   effect-costs --count ROW [--scene S] [--size N]
//       under valgrind --tool=callgrind --instr-atstart=no: two warm-up
//       frames, then instrumentation on for exactly one frame. ROW is a row
//       name, or "core" for the core renderer called directly on the same
//       triangles (the grids built by the core builders from the same
//       blocks, the same sampled transfer function, camera and table); the
//       tool checks that its image equals the mapper's bit for bit.
// effect_costs.sh, beside this file, runs both and writes EffectCosts.md.
#include "BenchmarkUtil.h"
#include "CoreTable.h"
#include "ScanlineReportScenes.h"

#include "vtkScanlineVolumeMapper.h"

#include "slv/PreIntegration.h"
#include "slv/Renderer.h"
#include "slv/StructuredGridBuilder.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkStructuredGrid.h>
#include <vtkTimerLog.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <valgrind/callgrind.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using slvbench::median;
using slvbench::split;
/// The rows: the plain volume, the generic kernel on it, each effect alone,
/// all together.
const std::vector<std::string> kRows = { "plain", "generic kernel", "restrict box",
  "clipping plane", "opaque geometry", "embedded surface", "shading", "gradient opacity",
  "maximum intensity", "minimum intensity", "average intensity", "additive", "all together" };

struct Frame
{
  vtkNew<vtkScanlineVolumeMapper> mapper;
  vtkNew<vtkVolume> volume;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkActor> sphere;
  vtkNew<vtkSphereSource> surface;
  std::vector<double> seconds;
};

/// One scene and row in its own window, so that rows do not disturb each
/// other's caches (tables, scene) when interleaved.
void configure(
  Frame& f, slvscenes::Scene& s, vtkVolumeProperty* prop, const std::string& row, int size)
{
  f.mapper->SetInputDataObject(s.data);
  f.mapper->SelectScalarArray(s.array.c_str());
  if (s.cellData)
    f.mapper->SetScalarModeToUseCellFieldData();
  else
    f.mapper->SetScalarModeToUsePointFieldData();
  f.volume->SetMapper(f.mapper);
  const bool all = row == "all together";
  const bool shading = row == "shading" || all, gradient = row == "gradient opacity" || all;
  if (shading || gradient)
  {
    // Its own property: the other rows' stays as it is.
    vtkNew<vtkVolumeProperty> own;
    own->DeepCopy(prop);
    if (shading)
    {
      own->ShadeOn();
      own->SetAmbient(0.2);
      own->SetDiffuse(0.7);
      own->SetSpecular(0.3);
      own->SetSpecularPower(20);
    }
    if (gradient)
    {
      // From 0.2 where the field is flat to 1 where it changes by its whole
      // range over a twentieth of the scene's diagonal.
      const double* b = s.bounds;
      const double diag = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                                    (b[5] - b[4]) * (b[5] - b[4]));
      vtkNew<vtkPiecewiseFunction> go;
      go->AddPoint(0, 0.2);
      go->AddPoint((s.range[1] - s.range[0]) / (0.05 * diag), 1.0);
      own->SetGradientOpacity(go);
    }
    f.volume->SetProperty(own);
  }
  else
    f.volume->SetProperty(prop);
  f.renderer->AddVolume(f.volume);
  f.window->SetOffScreenRendering(1);
  f.window->SetMultiSamples(0);
  f.window->SetSize(size, size);
  f.window->AddRenderer(f.renderer);
  slvscenes::frameScene(s, f.renderer->GetActiveCamera());
  const double* b = s.bounds;
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double ext[3] = { b[1] - b[0], b[3] - b[2], b[5] - b[4] };
  if (row == "generic kernel")
    f.mapper->ForceGenericKernelOn();
  if (row == "restrict box" || all)
  {
    // The box halves the scene along its longest axis.
    const int a = int(std::max_element(ext, ext + 3) - ext);
    double planes[6] = { b[0], b[1], b[2], b[3], b[4], b[5] };
    planes[2 * a + 1] = c[a] + 0.25 * ext[a];
    f.mapper->CroppingOn();
    f.mapper->SetCroppingRegionFlagsToSubVolume();
    f.mapper->SetCroppingRegionPlanes(planes);
  }
  if (row == "clipping plane" || all)
  {
    vtkNew<vtkPlane> p;
    p->SetOrigin(c[0], c[1], c[2]);
    p->SetNormal(1, 0.3, 0.2);
    f.mapper->AddClippingPlane(p);
  }
  if (row == "opaque geometry" || all)
  {
    vtkNew<vtkSphereSource> src;
    src->SetCenter(c[0], c[1], c[2]);
    src->SetRadius(0.15 * std::min({ ext[0], ext[1], ext[2] }));
    src->SetThetaResolution(48);
    src->SetPhiResolution(24);
    vtkNew<vtkPolyDataMapper> pm;
    pm->SetInputConnection(src->GetOutputPort());
    f.sphere->SetMapper(pm);
    f.renderer->AddActor(f.sphere);
  }
  if (row == "embedded surface" || all)
  {
    // A translucent lit sphere through the volume (thesis 3.1.7), on the
    // mapper's second input, off the centre so that it crosses the volume
    // and not the opaque sphere.
    f.surface->SetCenter(c[0] - 0.15 * ext[0], c[1] + 0.1 * ext[1], c[2]);
    f.surface->SetRadius(0.25 * std::min({ ext[0], ext[1], ext[2] }));
    f.surface->SetThetaResolution(64);
    f.surface->SetPhiResolution(32);
    f.mapper->SetSurfaceInputConnection(f.surface->GetOutputPort());
    vtkProperty* sp = f.mapper->GetSurfaceProperty();
    sp->SetColor(1.0, 0.8, 0.3);
    sp->SetOpacity(0.5);
    sp->SetAmbient(0.2);
    sp->SetDiffuse(0.7);
    sp->SetSpecular(0.3);
    sp->SetSpecularPower(20);
  }
  if (row == "maximum intensity")
    f.mapper->SetBlendModeToMaximumIntensity();
  if (row == "minimum intensity")
    f.mapper->SetBlendModeToMinimumIntensity();
  if (row == "average intensity")
    f.mapper->SetBlendModeToAverageIntensity();
  if (row == "additive")
    f.mapper->SetBlendModeToAdditive();
  f.renderer->ResetCameraClippingRange(const_cast<double*>(s.bounds));
}

int timeRows(const std::vector<std::string>& scenes, int runs, int size)
{
  std::cout << "scene,row,median_s,ratio,fragments,kernel,runs\n";
  for (const std::string& name : scenes)
  {
    slvscenes::Scene s;
    if (!slvscenes::loadScene(name, s))
    {
      std::cerr << "effect-costs: cannot load scene " << name << "\n";
      return 1;
    }
    auto prop = slvscenes::transferFunction(s, "smooth");
    std::vector<std::unique_ptr<Frame>> frames;
    for (const std::string& row : kRows)
    {
      frames.push_back(std::make_unique<Frame>());
      configure(*frames.back(), s, prop, row, size);
      frames.back()->window->Render(); // scene, tables: built once, not timed
    }
    // Interleaved: run k renders the rows in turn, reversed every other run.
    for (int k = 0; k < runs; ++k)
      for (std::size_t i = 0; i < frames.size(); ++i)
      {
        Frame& f = *frames[k % 2 ? frames.size() - 1 - i : i];
        vtkNew<vtkTimerLog> t;
        t->StartTimer();
        f.window->Render();
        t->StopTimer();
        f.seconds.push_back(t->GetElapsedTime());
      }
    const double plain = median(frames[0]->seconds);
    for (std::size_t i = 0; i < frames.size(); ++i)
    {
      const Frame& f = *frames[i];
      const double m = median(f.seconds);
      std::printf("%s,%s,%.6f,%.4f,%llu,%s,%d\n", name.c_str(), kRows[i].c_str(), m, m / plain,
        static_cast<unsigned long long>(f.mapper->GetLastFragmentCount()),
        f.mapper->GetLastKernel(), runs);
    }
  }
  return 0;
}

/// The scene's structured blocks as core grids (the two scenes of this
/// report have no blanking): the core builders on the same points and
/// scalars, so the same triangles.
bool coreGrids(const slvscenes::Scene& s, std::vector<slv::Grid>& grids)
{
  bool ok = true;
  slvscenes::forEachLeaf(s.data,
    [&](vtkDataSet* ds)
    {
      auto* sg = vtkStructuredGrid::SafeDownCast(ds);
      vtkDataArray* a = sg ? sg->GetPointData()->GetArray(s.array.c_str()) : nullptr;
      if (!a)
      {
        ok = false;
        return;
      }
      slv::StructuredInput in;
      sg->GetDimensions(in.dims.data());
      for (vtkIdType p = 0; p < sg->GetNumberOfPoints(); ++p)
      {
        const double* x = sg->GetPoint(p);
        in.points.push_back({ x[0], x[1], x[2] });
        in.scalars.push_back(static_cast<float>(a->GetComponent(p, 0)));
      }
      slv::BuildReport report;
      grids.push_back(slv::buildStructuredGrid(std::move(in), report));
    });
  return ok && !grids.empty();
}

int countOneFrame(const std::string& row, const std::string& name, int size)
{
  slvscenes::Scene s;
  if (!slvscenes::loadScene(name, s))
    return 1;
  auto prop = slvscenes::transferFunction(s, "smooth");
  const bool core = row == "core";
  Frame f;
  configure(f, s, prop, core ? "plain" : row, size);
  // One thread: OpenMP's waiting would otherwise add instructions that do
  // not repeat from run to run.
  f.mapper->SetNumberOfThreads(1);
  vtkNew<vtkImageData> mapperImage;
  // The mapper's frame without the window (the drawing of the image is the
  // display's cost, the same for any mapper): RenderToImage.
  for (int k = 0; k < 2; ++k)
    f.mapper->RenderToImage(f.renderer, f.volume, size, size, mapperImage);
  if (!core)
  {
    CALLGRIND_START_INSTRUMENTATION;
    f.mapper->RenderToImage(f.renderer, f.volume, size, size, mapperImage);
    CALLGRIND_STOP_INSTRUMENTATION;
    std::printf("%s,%s,%s\n", name.c_str(), row.c_str(), f.mapper->GetLastKernel());
    return 0;
  }
  std::vector<slv::Grid> grids;
  if (!coreGrids(s, grids))
  {
    std::cerr << "effect-costs: scene " << name << " is not all structured grids\n";
    return 1;
  }
  std::vector<const slv::Grid*> ptrs;
  slv::Box bounds;
  for (const slv::Grid& g : grids)
  {
    ptrs.push_back(&g);
    bounds.add(g.bounds);
  }
  const slv::TransferTable tf = slvbench::coreTable(prop, f.mapper->GetTransferFunctionSamples());
  const slv::PreIntegrationTable pre(tf, f.mapper->GetPreIntegrationTableSize());
  vtkCamera* cam = f.renderer->GetActiveCamera();
  slv::Camera c;
  const double* p = cam->GetPosition();
  const double* fp = cam->GetFocalPoint();
  const double* up = cam->GetViewUp();
  c.position = { p[0], p[1], p[2] };
  c.focalPoint = { fp[0], fp[1], fp[2] };
  c.viewUp = { up[0], up[1], up[2] };
  c.viewAngle = cam->GetViewAngle();
  c.nearClip = cam->GetClippingRange()[0];
  const slv::Vec3 centre{ 0.5 * (bounds.lo[0] + bounds.hi[0]), 0.5 * (bounds.lo[1] + bounds.hi[1]),
    0.5 * (bounds.lo[2] + bounds.hi[2]) };
  const slv::ScreenTransform xf(c, size, size, size, size, centre);
  slv::RenderSettings rs;
  rs.integration = slv::IntegrationMethod::PreIntegrated; // the mapper's default
  rs.preIntegration = &pre;
  rs.earlyTerminationOpacity = f.mapper->GetEarlyTerminationOpacity();
  rs.threads = 1;
  slv::Image img;
  slv::RenderStats stats;
  slv::Renderer renderer;
  renderer.render(ptrs, xf, tf, rs, nullptr, img, stats);
  CALLGRIND_START_INSTRUMENTATION;
  renderer.render(ptrs, xf, tf, rs, nullptr, img, stats);
  CALLGRIND_STOP_INSTRUMENTATION;
  auto* a = vtkFloatArray::SafeDownCast(mapperImage->GetPointData()->GetScalars());
  const bool same = a && a->GetNumberOfValues() == vtkIdType(img.rgba.size()) &&
                    std::equal(img.rgba.begin(), img.rgba.end(), a->GetPointer(0));
  std::printf("%s,core,%s,%s\n", name.c_str(), stats.kernel,
    same ? "image equal to the mapper's" : "IMAGE DIFFERS FROM THE MAPPER'S");
  return same ? 0 : 1;
}
} // namespace

int main(int argc, char** argv)
{
  int runs = 7, size = 256;
  std::vector<std::string> scenes{ "bluntfin", "overlap" };
  std::string count, scene = "bluntfin";
  bool time = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string k = argv[i];
    const auto next = [&]() -> std::string
    {
      if (i + 1 >= argc)
      {
        std::cerr << "effect-costs: " << k << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (k == "--time")
      time = true;
    else if (k == "--count")
      count = next();
    else if (k == "--runs")
      runs = std::max(1, std::atoi(next().c_str()));
    else if (k == "--size")
      size = std::clamp(std::atoi(next().c_str()), 8, 2048);
    else if (k == "--scenes")
      scenes = split(next());
    else if (k == "--scene")
      scene = next();
    else
    {
      std::cerr << "effect-costs: unknown option " << k << "\n";
      return 2;
    }
  }
  if (time)
    return timeRows(scenes, runs, size);
  if (!count.empty())
  {
    if (count != "core" && std::find(kRows.begin(), kRows.end(), count) == kRows.end())
    {
      std::cerr << "effect-costs: unknown row " << count << "\n";
      return 2;
    }
    return countOneFrame(count, scene, size);
  }
  std::cerr << "usage: effect-costs --time [--runs N] [--size N] [--scenes a,b] | --count ROW "
               "[--scene S] [--size N]\n";
  return 2;
}
