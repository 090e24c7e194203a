// empty-space: what exact empty-space skipping (slv::EmptySpace) saves, on
// each report scene and the shuttle, with a feature transfer function that
// shows about 5% of the cells. Not a test: nothing here passes or fails on
// time; it does fail when skipping changes a pixel.
//
//   empty-space [--runs N] [--sizes 500,1024] [--scenes a,b] [--threads T] [--target F]
#include "BenchmarkUtil.h"
#include "ScanlineReportScenes.h"
#include "ShuttleBench.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkScanlineVolumeMapper.h>
#include <vtkTimerLog.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <cstdio>
#include <iostream>

namespace
{
struct Options
{
  int runs = 5, threads = 2;
  double target = 0.05; // the fraction of cells the feature shows
  std::vector<int> sizes{ 500, 1024 };
  std::vector<std::string> scenes;
};

/// One scene's mapper, volume and renderer, camera set.
struct Case
{
  vtkNew<vtkScanlineVolumeMapper> mapper;
  vtkNew<vtkVolume> volume;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkImageData> image;
  vtkSmartPointer<vtkVolumeProperty> base;
  double range[2] = { 0, 1 }, diagonal = 1;

  double render(int size)
  {
    vtkNew<vtkTimerLog> t;
    t->StartTimer();
    if (!mapper->RenderToImage(renderer, volume, size, size, image))
    {
      std::cerr << "render failed\n";
      std::exit(1);
    }
    t->StopTimer();
    return t->GetElapsedTime();
  }
  std::vector<float> pixels(int size) const
  {
    auto* a = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
    return std::vector<float>(a->GetPointer(0), a->GetPointer(0) + 4 * size * size);
  }
  /// The base property's colours; opacity zero up to `threshold`, then
  /// a ramp to 0.5 per twentieth of the diagonal at the top of the range:
  /// the high values (a shock, a flame) and nothing else.
  vtkSmartPointer<vtkVolumeProperty> feature(double threshold) const
  {
    auto p = vtkSmartPointer<vtkVolumeProperty>::New();
    p->SetColor(base->GetRGBTransferFunction(0));
    vtkNew<vtkPiecewiseFunction> o;
    o->AddPoint(range[0], 0);
    o->AddPoint(threshold, 0);
    o->AddPoint(range[1], 0.5);
    p->SetScalarOpacity(o);
    p->SetScalarOpacityUnitDistance(diagonal / 20);
    return p;
  }
  double shownFraction()
  {
    render(32);
    const double all = double(mapper->GetClassifiedCellCount());
    return all > 0 ? 1 - mapper->GetTransparentCellCount() / all : 0;
  }
};

bool setUp(const std::string& name, Case& c, slvscenes::Scene& keep)
{
  c.mapper->SetEarlyTerminationOpacity(0.99);
  c.volume->SetMapper(c.mapper);
  if (name == "shuttle")
  {
    shuttlebench::Bench b(shuttlebench::shuttle(1.0, false), 500, 1.0);
    c.mapper->SetInputDataObject(b.mapper->GetInputDataObject(0, 0));
    c.renderer->GetActiveCamera()->DeepCopy(b.renderer->GetActiveCamera());
    c.base = shuttlebench::shuttleProperty();
    double bounds[6];
    c.mapper->GetBounds(bounds);
    c.diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
                           (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
                           (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
    return true;
  }
  if (!slvscenes::loadScene(name, keep))
    return false;
  c.mapper->SetInputDataObject(keep.data);
  c.mapper->SelectScalarArray(keep.array.c_str());
  c.mapper->SetScalarMode(
    keep.cellData ? VTK_SCALAR_MODE_USE_CELL_FIELD_DATA : VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
  slvscenes::frameScene(keep, c.renderer->GetActiveCamera());
  c.base = slvscenes::transferFunction(keep, "smooth");
  c.range[0] = keep.range[0];
  c.range[1] = keep.range[1];
  const double* b = keep.bounds;
  c.diagonal = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  return true;
}

int run(const std::string& name, const Options& o)
{
  // One mapper per transfer function, each classifying once: a mapper keeps
  // the classification of its last function only.
  slvscenes::Scene keep;
  Case full, c;
  if (!setUp(name, full, keep) || !setUp(name, c, keep))
  {
    std::cerr << "cannot load " << name << "\n";
    return 1;
  }
  for (Case* k : { &full, &c })
  {
    k->mapper->SetNumberOfThreads(o.threads);
    k->volume->SetProperty(k->base);
    k->render(32); // builds the scene
  }
  // The threshold for the target fraction, by bisection.
  double lo = c.range[0], hi = c.range[1], threshold = lo, shown = 1;
  for (int it = 0; it < 14; ++it)
  {
    const double mid = 0.5 * (lo + hi);
    c.volume->SetProperty(c.feature(mid));
    const double f = c.shownFraction();
    if (std::abs(f - o.target) < std::abs(shown - o.target))
    {
      threshold = mid;
      shown = f;
    }
    (f > o.target ? lo : hi) = mid;
  }
  c.volume->SetProperty(c.feature(threshold));
  c.shownFraction();
  const double classify = c.mapper->GetLastEmptySpaceBuildTime();
  const double alone = double(c.mapper->GetEmptyCellCount()) / c.mapper->GetClassifiedCellCount();
  int failed = 0;
  for (int size : o.sizes)
  {
    // Four frames a round, in turn (in reverse every other round): the full
    // and the feature function, skipping off and on.
    std::vector<double> t[4];
    std::vector<float> offImage, onImage;
    unsigned long long active[2] = { 0, 0 }, triangles = 0, skipped = 0;
    std::string kernel;
    for (int round = 0; round <= o.runs; ++round)
      for (int k = 0; k < 4; ++k)
      {
        const int which = round % 2 ? 3 - k : k;
        Case& r = which < 2 ? full : c;
        r.mapper->SetEmptySpaceSkipping(which % 2);
        const double s = r.render(size);
        if (round == 0)
          continue; // warm-up
        t[which].push_back(s);
        if (which >= 2)
        {
          active[which - 2] = r.mapper->GetLastActiveTriangleCount();
          (which == 2 ? offImage : onImage) = r.pixels(size);
        }
        if (which == 3)
        {
          triangles = r.mapper->GetLastTriangleCount();
          skipped = r.mapper->GetLastEmptySpaceTriangleCount();
          kernel = r.mapper->GetLastKernel();
        }
      }
    const bool same = offImage == onImage;
    failed += !same;
    const double m[4] = { slvbench::median(t[0]), slvbench::median(t[1]), slvbench::median(t[2]),
      slvbench::median(t[3]) };
    std::printf("| %s | %dx%d | %.1f%% | %.1f%% | %.1f%% | %llu / %llu | %.3f | %.3f | %.3f | "
                "%.3f | %.2f | %.2f | %.3f | %s | %s |\n",
      name.c_str(), size, size, 100 * shown, 100 * alone,
      triangles ? 100.0 * skipped / triangles : 0.0, active[1], active[0], m[0], m[1], m[2], m[3],
      m[2] / m[3], m[3] / m[0], classify, same ? "yes" : "NO", kernel.c_str());
    std::fflush(stdout);
  }
  return failed;
}
} // namespace

int main(int argc, char** argv)
{
  Options o;
  o.scenes = slvscenes::names();
  o.scenes.push_back("shuttle");
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--runs")
      o.runs = std::max(1, std::atoi(v.c_str()));
    else if (k == "--threads")
      o.threads = std::max(1, std::atoi(v.c_str()));
    else if (k == "--target")
      o.target = std::atof(v.c_str());
    else if (k == "--scenes")
      o.scenes = slvbench::split(v);
    else if (k == "--sizes")
    {
      o.sizes.clear();
      for (const std::string& s : slvbench::split(v))
        o.sizes.push_back(std::max(8, std::atoi(s.c_str())));
    }
    else
    {
      std::cerr << "unknown option " << k << "\n";
      return 2;
    }
  }
  std::printf("| scene | image | cells shown | cells empty and alone | triangles left out | "
              "active triangles on / off | full function, off s | full function, on s | "
              "feature, off s | feature, on s | speed-up | feature on / full off | "
              "classification s | same bits | kernel |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  int failed = 0;
  for (const std::string& s : o.scenes)
    failed += run(s, o);
  return failed ? 1 : 0;
}
