// What the four shuttle studies of scanline-bench share (phases/, memory/,
// culling/, preview/): the arguments, the scene (vtkScanlineShuttleSource:
// nine intersecting curvilinear grids with the dimensions of the thesis'
// Table 4.1, 941,159 points at scale 1), its look and camera, and medians.
// Every timing is the median of interleaved runs (A B, B A, ...), so that
// machine noise hits the compared cases alike.
#pragma once

#include "vtkScanlineKdTreeFilter.h"
#include "vtkScanlineShuttleSource.h"
#include "vtkScanlineVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataObject.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTimerLog.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace shuttlebench
{
struct Args
{
  std::string mode;
  int runs = 5;
  int size = 500;
  double scale = 1.0;
  double zoom = 1.0;
  std::string command;
};

inline double median(std::vector<double> v)
{
  if (v.empty())
    return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Resident and peak resident set size in bytes (Linux /proc/self/status).
inline void memory(double& rss, double& peak)
{
  rss = peak = 0;
  std::ifstream f("/proc/self/status");
  std::string key;
  double kb;
  std::string unit;
  while (f >> key)
  {
    if (key == "VmRSS:" && f >> kb >> unit)
      rss = kb * 1024;
    else if (key == "VmHWM:" && f >> kb >> unit)
      peak = kb * 1024;
  }
}

inline vtkSmartPointer<vtkVolumeProperty> shuttleProperty()
{
  // The CLI's default look: cool-to-warm colours, opacity 0 -> 0.2 over the
  // field's range [0, 1], per unit distance 0.05 (a few cells).
  auto prop = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> c;
  c->SetColorSpaceToDiverging();
  c->AddRGBPoint(0.0, 0.23, 0.299, 0.754);
  c->AddRGBPoint(1.0, 0.706, 0.016, 0.15);
  vtkNew<vtkPiecewiseFunction> o;
  o->AddPoint(0.0, 0.0);
  o->AddPoint(1.0, 0.2);
  prop->SetColor(c);
  prop->SetScalarOpacity(o);
  prop->SetScalarOpacityUnitDistance(0.05);
  return prop;
}

/// One renderer, volume and mapper on the shuttle; the camera of
/// `scanline-render --demo shuttle`, zoomed by `zoom`.
struct Bench
{
  vtkNew<vtkScanlineVolumeMapper> mapper;
  vtkNew<vtkVolume> volume;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkImageData> image;
  int size;

  Bench(vtkDataObject* data, int sz, double zoom)
    : size(sz)
  {
    mapper->SetInputDataObject(data);
    mapper->SetEarlyTerminationOpacity(0.99);
    volume->SetMapper(mapper);
    volume->SetProperty(shuttleProperty());
    double b[6];
    mapper->GetBounds(b);
    vtkCamera* cam = renderer->GetActiveCamera();
    const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
    cam->SetFocalPoint(c);
    cam->SetPosition(c[0], c[1] - 4.75, c[2] + 0.05);
    cam->SetViewUp(0, 0, 1);
    cam->Azimuth(-35);
    cam->Elevation(25);
    cam->OrthogonalizeViewUp();
    cam->SetViewAngle(30);
    cam->Zoom(1.15 * zoom);
    renderer->ResetCameraClippingRange(b);
  }
  /// Wall seconds of one render.
  double render()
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
  std::vector<float> pixels() const
  {
    auto* a = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
    return std::vector<float>(a->GetPointer(0), a->GetPointer(0) + 4 * size * size);
  }
};

inline vtkSmartPointer<vtkDataObject> shuttle(
  double scale, bool tree, double* seconds = nullptr, vtkIdType* nodes = nullptr)
{
  vtkNew<vtkScanlineShuttleSource> src;
  src->SetScale(scale);
  src->Update();
  if (!tree)
    return src->GetOutputDataObject(0);
  vtkNew<vtkScanlineKdTreeFilter> kd;
  kd->SetInputConnection(src->GetOutputPort());
  kd->Update();
  if (seconds)
    *seconds = kd->GetBuildTime();
  if (nodes)
    *nodes = kd->GetNumberOfNodes();
  return kd->GetOutputDataObject(0);
}

inline vtkIdType pointsOf(vtkDataObject* d)
{
  return d->GetNumberOfElements(vtkDataObject::POINT);
}

/// The report's title and provenance. The driver scripts pass the product
/// commit in SCANLINE_BENCH_COMMIT (common/provenance.sh).
inline void header(const Args& a, const std::string& title)
{
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  const char* commit = std::getenv("SCANLINE_BENCH_COMMIT");
  std::cout << "# " << title << "\n\nMade by `" << a.command << "` at product commit "
            << (commit && *commit ? commit : "(not recorded)") << " on " << date << ".\n\n";
}

// The studies, one file each: Markdown to stdout.
void phases(const Args& a);       // phases/phases.cxx
void memoryReport(const Args& a); // memory/memory.cxx
void culling(const Args& a);      // culling/culling.cxx
void preview(const Args& a);      // preview/preview.cxx
} // namespace shuttlebench
