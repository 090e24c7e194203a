// scanline-bench: the measurements behind Testing/Benchmarks/*.md. Not a
// test: nothing here passes or fails on time. Every timing is the median
// of interleaved runs (A B, B A, A B, ...) so that machine noise hits the
// compared cases alike, and results are reported as ratios.
//
//   scanline-bench phases  [--runs N] [--size N] [--scale S] [--zoom Z]
//   scanline-bench memory  [--size N] [--scale S]
//   scanline-bench culling [--runs N] [--size N] [--scale S]
//   scanline-bench preview [--runs N] [--size N] [--scale S]
//
// The scene is vtkScanlineShuttleSource: nine intersecting curvilinear grids
// with the dimensions of the thesis' Table 4.1 (941,159 points at scale 1).
// Markdown goes to stdout.
#include "vtkScanlineKdTreeFilter.h"
#include "vtkScanlineShuttleSource.h"
#include "vtkScanlineVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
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
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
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

double median(std::vector<double> v)
{
  if (v.empty())
    return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Resident and peak resident set size in bytes (Linux /proc/self/status).
void memory(double& rss, double& peak)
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

vtkSmartPointer<vtkVolumeProperty> shuttleProperty()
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

vtkSmartPointer<vtkDataObject> shuttle(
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

vtkIdType pointsOf(vtkDataObject* d)
{
  return d->GetNumberOfElements(vtkDataObject::POINT);
}

void header(const Args& a, const std::string& title)
{
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  std::cout << "# " << title << "\n\nMade by `" << a.command << "` on " << date << ".\n\n";
}

// ---------------------------------------------------------------- phases
void phases(const Args& a)
{
  header(a, "Scan-line phases: 1 and 2 threads (thesis Figure 4.2)");
  auto data = shuttle(a.scale, false);
  Bench b(data, a.size, a.zoom);
  std::map<int, std::vector<double>> tr, bu, sc, serial;
  std::vector<double> bands1;
  b.render(); // warm-up: builds the scene once
  for (int r = 0; r < a.runs; ++r)
    for (int t : (r % 2 == 0 ? std::vector<int>{ 1, 2 } : std::vector<int>{ 2, 1 }))
    {
      b.mapper->SetNumberOfThreads(t);
      b.render();
      tr[t].push_back(b.mapper->GetLastTransformTime());
      bu[t].push_back(b.mapper->GetLastBucketTime());
      sc[t].push_back(b.mapper->GetLastScanTime());
      serial[t].push_back(b.mapper->GetLastBucketSerialTime());
      if (t == 1 && r == a.runs - 1)
      {
        vtkNew<vtkDoubleArray> bt;
        b.mapper->GetLastBandTimes(bt);
        for (vtkIdType k = 0; k < bt->GetNumberOfTuples(); ++k)
          bands1.push_back(bt->GetValue(k));
      }
    }
  std::cout << "Shuttle at scale " << a.scale << ": " << pointsOf(data) << " points, "
            << b.mapper->GetLastTriangleCount() << " triangles, "
            << b.mapper->GetLastActiveTriangleCount() << " in Y-buckets; " << a.size << "x"
            << a.size << " pixels, zoom " << a.zoom << ". Medians of " << a.runs
            << " interleaved runs.\n\n";
  std::cout << "| phase | 1 thread s | 2 threads s | speed-up |\n|---|---|---|---|\n";
  const auto row = [&](const char* name, std::map<int, std::vector<double>>& m)
  {
    const double one = median(m[1]), two = median(m[2]);
    std::printf("| %s | %.4f | %.4f | %.2fx |\n", name, one, two, two > 0 ? one / two : 0.0);
  };
  row("vertex transform", tr);
  row("Y-buckets (two passes)", bu);
  row("scan-lines", sc);
  std::map<int, std::vector<double>> total;
  for (int t : { 1, 2 })
    for (int r = 0; r < a.runs; ++r)
      total[t].push_back(tr[t][r] + bu[t][r] + sc[t][r]);
  row("all three", total);

  // A model of 16 cores from what was measured with one thread: the serial
  // step of the Y-buckets stays, the rest of each phase divides, and the
  // scan-lines are the measured bands handed out heaviest first (the
  // renderer's order) to whichever of the 16 threads is free first
  // (OpenMP's dynamic schedule). It leaves out memory bandwidth, which 16
  // cores share.
  const double s1 = median(serial[1]);
  const double tr1 = median(tr[1]), bu1 = median(bu[1]), sc1 = median(sc[1]);
  std::vector<double> free(16, 0.0);
  std::sort(bands1.begin(), bands1.end(), std::greater<double>());
  for (double t : bands1)
    *std::min_element(free.begin(), free.end()) += t;
  const double makespan = *std::max_element(free.begin(), free.end());
  double bandSum = 0, bandMax = 0;
  for (double t : bands1)
  {
    bandSum += t;
    bandMax = std::max(bandMax, t);
  }
  const double model16 =
    tr1 / 16 + (s1 + (bu1 - s1) / 16) + makespan * sc1 / std::max(bandSum, 1e-12);
  std::printf("\nShared (single-threaded) part of the Y-bucket build: %.5f s of %.4f s (%.1f%%). "
              "Scan-lines: %zu bands, largest %.5f s of %.4f s in all (%.1f%%).\n",
    s1, bu1, 100 * s1 / std::max(bu1, 1e-12), bands1.size(), bandMax, bandSum,
    100 * bandMax / std::max(bandSum, 1e-12));
  std::printf("Model for 16 cores from these measurements: %.4f s against %.4f s on one, "
              "%.1fx (scan-lines alone %.1fx: the longest chain of bands under dynamic "
              "scheduling is %.5f s).\n",
    model16, tr1 + bu1 + sc1, (tr1 + bu1 + sc1) / model16, bandSum / makespan, makespan);
}

// ---------------------------------------------------------------- memory
void memoryReport(const Args& a)
{
  header(a, "Memory (thesis Figure 4.3, section 4.1.3)");
  double base, basePeak, rss, peak;
  memory(base, basePeak);
  auto data = shuttle(a.scale, false);
  double afterData, afterDataPeak;
  memory(afterData, afterDataPeak);
  const double points = static_cast<double>(pointsOf(data));
  Bench b(data, a.size, a.zoom);
  double afterScene, afterScenePeak;
  memory(afterScene, afterScenePeak); // GetBounds built the scene
  b.render();
  memory(rss, peak);
  const double triangles = static_cast<double>(b.mapper->GetLastTriangleCount());
  double kdSeconds = 0;
  vtkIdType nodes = 0;
  auto treed = shuttle(a.scale, true, &kdSeconds, &nodes);
  double afterTree, afterTreePeak;
  memory(afterTree, afterTreePeak);
  std::printf("Shuttle at scale %g: %.0f points, %.0f triangles, %dx%d pixels. Resident set "
              "sizes from /proc/self/status (VmRSS, VmHWM) of this one process.\n\n",
    a.scale, points, triangles, a.size, a.size);
  std::printf(
    "| stage | resident MB | bytes per point | bytes per triangle |\n|---|---|---|---|\n");
  const auto row = [&](const char* what, double bytes)
  {
    std::printf(
      "| %s | %.1f | %.1f | %.1f |\n", what, bytes / 1e6, bytes / points, bytes / triangles);
  };
  row("input grids (VTK: points and Density)", afterData - base);
  row("renderer scene (points, scalars, cell sizes; no triangle list)", afterScene - afterData);
  row("after one render (steady: frame data freed)", rss - afterData);
  row("peak during the first render, input included", peak - base);
  row("second copy of the input with the k-d tree attached", afterTree - rss);
  std::printf("\nThe k-d tree: %lld nodes, built in %.2f s. Thesis 4.1.3: about 61 MB for "
              "941K points before the polygon lists (grids 33.9, transformed points 11.3, frame "
              "buffer 5.0, bucket_clip_info 11.0).\n",
    static_cast<long long>(nodes), kdSeconds);
}

// ---------------------------------------------------------------- culling
/// One table: zoom by the camera, and optionally a restrict box that shrinks
/// with it (a cube of side extent / zoom around the focal point).
void cullingTable(const Args& a, vtkDataObject* plain, vtkDataObject* treed, bool box)
{
  std::printf("| zoom | without tree s | with tree s | speed-up | triangles culled | "
              "fragments per pixel | thesis |\n|---|---|---|---|---|---|---|\n");
  const double thesis[] = { 0.95, 0.98, 1.15, 1.37, 1.96 };
  int i = 0;
  for (double zoom : { 1.0, 4.0, 16.0, 64.0, 256.0 })
  {
    Bench without(plain, a.size, zoom), with(treed, a.size, zoom);
    if (box)
    {
      double b[6];
      without.mapper->GetBounds(b);
      const double side = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] }) / zoom;
      double f[3];
      without.renderer->GetActiveCamera()->GetFocalPoint(f);
      for (Bench* x : { &without, &with })
      {
        x->mapper->CroppingOn();
        x->mapper->SetCroppingRegionFlagsToSubVolume();
        x->mapper->SetCroppingRegionPlanes(f[0] - side / 2, f[0] + side / 2, f[1] - side / 2,
          f[1] + side / 2, f[2] - side / 2, f[2] + side / 2);
      }
    }
    without.render();
    with.render();
    const std::vector<float> p0 = without.pixels(), p1 = with.pixels();
    double diff = 0;
    for (std::size_t k = 0; k < p0.size(); ++k)
      diff = std::max(diff, double(std::abs(p0[k] - p1[k])));
    std::vector<double> t0, t1;
    for (int r = 0; r < a.runs; ++r)
    {
      // A B, then B A: neither case always runs second.
      if (r % 2 == 0)
      {
        t0.push_back(without.render());
        t1.push_back(with.render());
      }
      else
      {
        t1.push_back(with.render());
        t0.push_back(without.render());
      }
    }
    const double m0 = median(t0), m1 = median(t1);
    std::printf("| %g | %.4f | %.4f | %.2f | %.1f%% | %.1f / %.1f | %.2f |\n", zoom, m0, m1,
      m0 / m1,
      100.0 * with.mapper->GetLastCulledTriangleCount() /
        std::max<double>(1, with.mapper->GetLastTriangleCount()),
      double(without.mapper->GetLastFragmentCount()) / (a.size * a.size),
      double(with.mapper->GetLastFragmentCount()) / (a.size * a.size), thesis[i++]);
    if (diff > (box ? 1e-5 : 0.0))
      std::printf("\n(images differ at zoom %g by %.2g!)\n\n", zoom, diff);
  }
}

void culling(const Args& a)
{
  header(a, "k-d tree culling at increasing zoom (thesis Table 4.3)");
  auto plain = shuttle(a.scale, false);
  double kdSeconds = 0;
  vtkIdType nodes = 0;
  auto treed = shuttle(a.scale, true, &kdSeconds, &nodes);
  std::printf("Shuttle at scale %g, %dx%d pixels, all threads; tree: %lld nodes (leaf threshold "
              "256), built once in %.2f s. Medians of %d interleaved runs of whole renders "
              "(transform, traversal, Y-buckets, scan-lines). Fragments per pixel: without / "
              "with the tree.\n\n",
    a.scale, a.size, a.size, static_cast<long long>(nodes), kdSeconds, a.runs);
  std::printf("## View culling only (camera zoom, no restrict box)\n\n");
  cullingTable(a, plain, treed, false);
  std::printf("\nImages with and without the tree are compared bitwise; a difference would be "
              "flagged above.\n\n## Restrict box shrinking with the zoom\n\nA cube of side "
              "(largest extent) / zoom around the focal point, as in the thesis' Figure 4.4 where "
              "the views show 1.8%% down to 0.000028%% of the volume. Without the tree every "
              "triangle is scan converted and only compositing is restricted; with it, subtrees "
              "outside the box are skipped (3.4.2). Images agree to 1e-5 (flagged above if "
              "not).\n\n");
  cullingTable(a, plain, treed, true);
}

// ---------------------------------------------------------------- preview
void preview(const Args& a)
{
  header(a, "Approximate preview against the full render (thesis 3.4.3)");
  double kdSeconds = 0;
  vtkIdType nodes = 0;
  auto treed = shuttle(a.scale, true, &kdSeconds, &nodes);
  Bench exact(treed, a.size, a.zoom);
  exact.render();
  const std::vector<float> ref = exact.pixels();
  std::vector<double> te;
  for (int r = 0; r < a.runs; ++r)
    te.push_back(exact.render());
  const double tExact = median(te);
  std::printf("Shuttle at scale %g, %dx%d pixels, all threads; tree of %lld nodes. Error: RMS "
              "and largest difference of premultiplied RGBA (0..1) against the exact image; "
              "data error: the largest error term of the drawn boxes (how far the field "
              "deviates from them).\n\n",
    a.scale, a.size, a.size, static_cast<long long>(nodes));
  std::printf("| preview depth | boxes | time s | exact / preview | image RMS | image max | data "
              "error |\n|---|---|---|---|---|---|---|\n");
  for (int depth : { 0, 3, 6, 9, 12, 15, 18, 21, 24 })
  {
    Bench p(treed, a.size, a.zoom);
    p.mapper->SetPreviewDepth(depth);
    p.render();
    std::vector<double> tp;
    for (int r = 0; r < a.runs; ++r)
      tp.push_back(p.render());
    const std::vector<float> img = p.pixels();
    double s = 0, m = 0;
    for (std::size_t k = 0; k < img.size(); ++k)
    {
      const double d = img[k] - ref[k];
      s += d * d;
      m = std::max(m, std::abs(d));
    }
    const double tPrev = median(tp);
    std::printf("| %d | %llu | %.4f | %.1f | %.4f | %.3f | %.4f |\n", depth,
      static_cast<unsigned long long>(p.mapper->GetLastPreviewBoxCount()), tPrev, tExact / tPrev,
      std::sqrt(s / img.size()), m, p.mapper->GetLastPreviewError());
  }
  std::printf("\nExact render: %.4f s (median of %d).\n", tExact, a.runs);
}
} // namespace

int main(int argc, char* argv[])
{
  Args a;
  std::ostringstream cmd;
  cmd << "scanline-bench";
  for (int i = 1; i < argc; ++i)
    cmd << " " << argv[i];
  a.command = cmd.str();
  if (argc < 2)
  {
    std::cerr << "usage: scanline-bench phases|memory|culling|preview [--runs N] [--size N] "
                 "[--scale S] [--zoom Z]\n";
    return 2;
  }
  a.mode = argv[1];
  for (int i = 2; i + 1 < argc; i += 2)
  {
    const std::string k = argv[i];
    const double v = std::atof(argv[i + 1]);
    if (k == "--runs")
      a.runs = std::max(1, static_cast<int>(v));
    else if (k == "--size")
      a.size = std::max(8, static_cast<int>(v));
    else if (k == "--scale")
      a.scale = v;
    else if (k == "--zoom")
      a.zoom = v;
    else
    {
      std::cerr << "unknown option " << k << "\n";
      return 2;
    }
  }
  if (a.mode == "phases")
    phases(a);
  else if (a.mode == "memory")
    memoryReport(a);
  else if (a.mode == "culling")
    culling(a);
  else if (a.mode == "preview")
    preview(a);
  else
  {
    std::cerr << "unknown mode " << a.mode << "\n";
    return 2;
  }
  return 0;
}
