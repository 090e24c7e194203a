// anchors: the measurements behind Testing/Benchmarks/anchors/Anchors.md:
// this mapper against VTK's CPU volume mappers on the same views, sizes and
// transfer functions. Not a test: nothing here passes or fails on a time.
//
//   anchors --time [--runs N] [--sizes 500,1024] [--scenes a,b] [--zooms 1,1.73]
//                  [--renderers r1,r2] [--budget SECONDS] [--max-tets N] [--gt-size N]
//       one CSV line per scene, zoom, size and renderer on stdout:
//       preprocessing seconds, median frame seconds of the runs, the frames
//       timed, fragments and triangles (this mapper), nanoseconds per
//       fragment per core, with --gt-size the RMSE and largest error of the
//       renderer's N x N image against the ground truth (Testing/GroundTruth;
//       this mapper's float image, VTK's 8-bit framebuffer, whose
//       quantisation alone is about 1.1e-3 RMSE; the ground truth's step is
//       1/(200 D) of the diagonal, --gt-divisor D, default 4 as in the
//       accuracy report), a note, and for this mapper the scene's points,
//       the mean fragments per covered pixel, the floor's nanoseconds per
//       fragment (CompositingFloor.h, measured at that list length on the
//       scene's transfer function) and the frame time over the floor
//       (fragments x floor / cores).
//   anchors --memory RENDERER --scene S [--size N] [--zoom Z] [--max-tets N]
//       one CSV line: the resident set before the renderer (the scene
//       loaded, its window open and drawn once) and the peak while it
//       preprocesses and draws one frame.
//   anchors --describe SCENE --zoom Z --out DIR
//       writes DIR/SCENE.vtm (the scene's blocks) and DIR/SCENE.json (its
//       array, smooth transfer function and camera), from which
//       anchors_paraview.py renders the same view in ParaView.
//   anchors --compare-png FILE --scene S [--zoom Z] [--size N] [--gt-divisor D]
//       one CSV line, rmse,max_error: the RGB of an 8-bit N x N PNG drawn on
//       black (anchors_paraview.py --screenshots), which is the premultiplied
//       colour, against the ground truth's premultiplied RGB (no alpha in
//       the comparison: a screenshot has none).
//   anchors --smoke
//       the tiny scene, 48x48, one frame per renderer: every renderer must
//       draw something without a VTK error (exit 1 otherwise), so that the
//       harness cannot rot (run by ctest in .ci/run).
//
// Renderers: scanline1 and scanline2 (this mapper with 1 and 2 threads, on
// the blocks as they are), zsweep (vtkUnstructuredGridVolumeZSweepMapper),
// bunyk (vtkUnstructuredGridVolumeRayCastMapper) and pt (VTK's projected
// tetrahedra, OpenGL on Mesa llvmpipe here), the last three on the merged,
// tetrahedralised cells (slvscenes::buildTets, timed once per scene and
// counted as their preprocessing). Each renderer has its own offscreen
// window; the renderers take turns round after round, in reverse order
// every other round, so that machine noise hits them alike. A renderer
// whose first frame takes longer than --budget seconds (default 60) is not
// run again: its one frame is its median, and the note says so. VTK mappers
// are not run on more than --max-tets tetrahedra (default 6,000,000).
#include "BenchmarkUtil.h"
#include "CompositingFloor.h"
#include "CoreTable.h"
#include "ScanlineReportScenes.h"
#include "vtkScanlineGroundTruth.h"
#include "vtkScanlineVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkProjectedTetrahedraMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTimerLog.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridVolumeRayCastMapper.h>
#include <vtkUnstructuredGridVolumeZSweepMapper.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkXMLMultiBlockDataWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace
{
using slvbench::ErrorCounter;
using slvbench::median;
using slvbench::split;

const std::vector<std::string> kRenderers = { "scanline1", "scanline2", "zsweep", "bunyk", "pt" };

struct Options
{
  int runs = 5;
  std::vector<int> sizes{ 500 };
  std::vector<std::string> scenes{ "bluntfin", "combustor", "posttets" };
  std::vector<double> zooms{ 1.0 };
  std::vector<std::string> renderers = kRenderers;
  double budget = 60;
  double maxTets = 6e6;
  int gtSize = 0;       ///< > 0: errors against the ground truth at this image side
  double gtDivisor = 4; ///< ground-truth step: 1/(200 gtDivisor) of the diagonal
};

/// VmRSS or VmHWM of this process in MiB (Linux), -1 when unknown.
double statusMiB(const char* key)
{
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0)
      return std::atof(line.c_str() + std::string(key).size()) / 1024.0;
  return -1;
}

/// One renderer in its own offscreen window, on one scene, view and size.
struct Run
{
  std::string renderer;
  vtkNew<vtkRenderWindow> win;
  vtkNew<vtkRenderer> ren;
  vtkNew<vtkVolume> vol;
  vtkSmartPointer<vtkScanlineVolumeMapper> scan;
  vtkSmartPointer<vtkAbstractVolumeMapper> mapper;
  ErrorCounter errors;
  std::vector<double> seconds;
  double first = 0;  // the first frame (preprocessing included), not in the median
  double prep = 0;   // work before the first frame that the renderer needs (tets)
  bool done = false; // over budget, skipped or failed: no more frames
  std::string note;
};

bool isVtk(const std::string& r)
{
  return r == "zsweep" || r == "bunyk" || r == "pt";
}

void openWindow(Run& run, int size)
{
  run.win->SetOffScreenRendering(1);
  run.win->SetSize(size, size);
  run.win->SetMultiSamples(0);
  run.win->SetAlphaBitPlanes(1); // premultiplied RGBA read back for the errors
  run.win->AddRenderer(run.ren);
  run.ren->SetBackground(0, 0, 0);
  run.ren->SetBackgroundAlpha(0);
}

/// Sets up `run` in its open window (false, with a note, when it cannot run
/// on this scene).
bool configure(
  Run& run, slvscenes::Scene& s, vtkVolumeProperty* prop, double zoom, const Options& o)
{
  slvscenes::frameScene(s, run.ren->GetActiveCamera());
  run.ren->GetActiveCamera()->Zoom(zoom);
  run.vol->SetProperty(prop);
  if (!isVtk(run.renderer))
  {
    run.scan = vtkSmartPointer<vtkScanlineVolumeMapper>::New();
    run.scan->SetInputDataObject(s.data);
    run.scan->SetNumberOfThreads(run.renderer == "scanline1" ? 1 : 2);
    run.mapper = run.scan;
  }
  else
  {
    if (!s.tets)
      slvscenes::buildTets(s);
    const double tets = static_cast<double>(s.tets->GetNumberOfCells());
    if (tets > o.maxTets)
    {
      run.note = "not run: " + std::to_string(static_cast<long long>(tets)) +
                 " tetrahedra (over --max-tets)";
      return false;
    }
    run.prep = s.tetsSeconds;
    if (run.renderer == "zsweep")
      run.mapper = vtkSmartPointer<vtkUnstructuredGridVolumeZSweepMapper>::New();
    else if (run.renderer == "bunyk")
      run.mapper = vtkSmartPointer<vtkUnstructuredGridVolumeRayCastMapper>::New();
    else
      run.mapper = vtkSmartPointer<vtkProjectedTetrahedraMapper>::New();
    run.mapper->SetInputDataObject(s.tets);
    if (auto* z = vtkUnstructuredGridVolumeZSweepMapper::SafeDownCast(run.mapper))
    {
      z->SetImageSampleDistance(1);
      z->AutoAdjustSampleDistancesOff();
    }
    if (auto* b = vtkUnstructuredGridVolumeRayCastMapper::SafeDownCast(run.mapper))
    {
      b->SetImageSampleDistance(1);
      b->AutoAdjustSampleDistancesOff();
    }
  }
  run.mapper->SelectScalarArray(s.array.c_str());
  if (s.cellData)
    run.mapper->SetScalarModeToUseCellFieldData();
  else
    run.mapper->SetScalarModeToUsePointFieldData();
  run.errors.watch(run.mapper);
  run.vol->SetMapper(run.mapper);
  run.ren->AddVolume(run.vol);
  run.ren->ResetCameraClippingRange();
  return true;
}

double frame(Run& run)
{
  vtkNew<vtkTimerLog> t;
  t->StartTimer();
  run.win->Render();
  t->StopTimer();
  return t->GetElapsedTime();
}

/// Does the window show anything (some pixel not the black background)?
bool drewSomething(Run& run, int size)
{
  vtkNew<vtkUnsignedCharArray> px;
  run.win->GetRGBACharPixelData(0, 0, size - 1, size - 1, 0, px);
  for (vtkIdType k = 0; k < px->GetNumberOfValues(); k += 4)
    if (px->GetValue(k) || px->GetValue(k + 1) || px->GetValue(k + 2))
      return true;
  return false;
}

/// The ground truth of a scene and zoom at n x n (Testing/GroundTruth: dense
/// sampling of the data's own interpolant, as the accuracy report), once.
const std::vector<double>& truthOf(
  slvscenes::Scene& s, vtkVolumeProperty* prop, double zoom, int n, const Options& o)
{
  static std::map<std::string, std::vector<double>> cache;
  const std::string key = s.name + "/" + std::to_string(zoom) + "/" + std::to_string(n);
  auto it = cache.find(key);
  if (it != cache.end())
    return it->second;
  vtkNew<vtkCamera> cam;
  slvscenes::frameScene(s, cam);
  cam->Zoom(zoom);
  slvgt::Options go;
  go.arrayName = s.array;
  go.cellData = s.cellData;
  go.step = slvgt::DefaultStep(s.data, go) / o.gtDivisor; // as the accuracy report
  return cache[key] = slvgt::Render(s.data, prop, cam, n, n, go);
}

/// A renderer's image at n x n (its own window; this mapper's float image,
/// VTK's 8-bit framebuffer) against the ground truth.
slvbench::Errors errorsOf(const std::string& renderer, slvscenes::Scene& s, vtkVolumeProperty* prop,
  double zoom, int n, const Options& o)
{
  Run run;
  run.renderer = renderer;
  openWindow(run, n);
  if (!configure(run, s, prop, zoom, o))
    return slvbench::compare({}, {});
  std::vector<double> img(static_cast<std::size_t>(n) * n * 4);
  if (run.scan)
  {
    vtkNew<vtkImageData> out;
    if (!run.scan->RenderToImage(run.ren, run.vol, n, n, out))
      return slvbench::compare({}, {});
    auto* a = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
    std::copy(a->GetPointer(0), a->GetPointer(0) + img.size(), img.begin());
  }
  else
  {
    run.win->Render();
    vtkNew<vtkUnsignedCharArray> px;
    run.win->GetRGBACharPixelData(0, 0, n - 1, n - 1, 0, px);
    for (std::size_t k = 0; k < img.size(); ++k)
      img[k] = px->GetValue(static_cast<vtkIdType>(k)) / 255.0;
  }
  return slvbench::compare(img, truthOf(s, prop, zoom, n, o));
}

/// Pixels of this mapper's last image with any opacity.
std::size_t coveredPixels(vtkScanlineVolumeMapper* m)
{
  vtkNew<vtkImageData> img;
  if (!m->GetLastImage(img))
    return 0;
  vtkDataArray* a = img->GetPointData()->GetScalars();
  std::size_t n = 0;
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
    n += a->GetComponent(i, 3) > 0;
  return n;
}

double pointsOf(vtkDataObject* d)
{
  double n = 0;
  slvscenes::forEachLeaf(d, [&](vtkDataSet* ds) { n += double(ds->GetNumberOfPoints()); });
  return n;
}

/// Times every renderer on one scene, zoom and size; prints CSV lines.
/// Returns the number of renderers that failed (errors, or nothing drawn).
int timeScene(slvscenes::Scene& s, vtkVolumeProperty* prop, double zoom, int size, const Options& o)
{
  std::vector<std::unique_ptr<Run>> runs;
  for (const std::string& r : o.renderers)
  {
    runs.push_back(std::make_unique<Run>());
    runs.back()->renderer = r;
    openWindow(*runs.back(), size);
    if (!configure(*runs.back(), s, prop, zoom, o))
      runs.back()->done = true;
  }
  int failed = 0;
  for (auto& r : runs)
  {
    if (r->done)
      continue;
    r->first = frame(*r);
    if (r->errors.errors || !drewSomething(*r, size))
    {
      r->note = r->errors.errors ? "VTK error on the first frame" : "drew nothing";
      r->done = true;
      ++failed;
    }
    else if (r->first > o.budget)
    {
      r->seconds.push_back(r->first);
      r->note = "one frame only (over the --budget)";
      r->done = true;
    }
  }
  for (int k = 0; k < o.runs; ++k)
    for (std::size_t i = 0; i < runs.size(); ++i)
    {
      Run& r = *runs[k % 2 ? runs.size() - 1 - i : i];
      if (!r.done)
        r.seconds.push_back(frame(r));
    }
  double floorSeconds = std::nan("");
  for (auto& r : runs)
  {
    const double m = median(r->seconds);
    // Preprocessing: this mapper's scene build and tables, as it measures
    // them; VTK's the tetrahedralisation and their first frame's extra.
    double prep = r->prep;
    if (r->scan)
      prep = r->scan->GetLastSceneBuildTime() + r->scan->GetLastPreIntegrationBuildTime();
    else if (!r->seconds.empty() && r->note.empty())
      prep += std::max(0.0, r->first - m);
    unsigned long long fragments = 0, triangles = 0;
    double nsPerFragment = std::nan(""), points = std::nan(""), listLength = std::nan("");
    double floorNs = std::nan(""), floorRatio = std::nan("");
    if (r->scan && !r->seconds.empty())
    {
      fragments = r->scan->GetLastFragmentCount();
      triangles = r->scan->GetLastTriangleCount();
      points = pointsOf(s.data);
      const int cores = r->renderer == "scanline1" ? 1 : 2;
      if (fragments)
        nsPerFragment = 1e9 * m * cores / double(fragments);
      const std::size_t covered = coveredPixels(r->scan);
      if (fragments && covered)
      {
        listLength = double(fragments) / double(covered);
        // Once per scene, zoom and size: both of this mapper's rows share it.
        if (std::isnan(floorSeconds))
          floorSeconds = slvbench::compositingFloorSeconds(
            slvbench::coreTable(prop, 1024), static_cast<int>(std::lround(listLength)));
        floorNs = 1e9 * floorSeconds;
        floorRatio = m * cores / (floorSeconds * double(fragments));
      }
    }
    slvbench::Errors e = slvbench::compare({}, {});
    if (o.gtSize > 0 && !r->seconds.empty() && r->note.empty())
      e = errorsOf(r->renderer, s, prop, zoom, o.gtSize, o);
    std::printf("%s,%g,%d,%s,%.6f,%.6f,%zu,%llu,%llu,%.2f,%.3g,%.3g,%s,%.0f,%.2f,%.2f,%.2f\n",
      s.name.c_str(), zoom, size, r->renderer.c_str(), prep, m, r->seconds.size(), fragments,
      triangles, nsPerFragment, e.rmse, e.maxErr, r->note.c_str(), points, listLength, floorNs,
      floorRatio);
    std::fflush(stdout);
  }
  return failed;
}

int timeAll(const Options& o)
{
  std::printf("scene,zoom,size,renderer,prep_s,median_s,frames,fragments,triangles,"
              "ns_per_fragment_core,rmse,max_error,note,points,list_length,"
              "floor_ns_per_fragment,floor_ratio\n");
  int failed = 0;
  for (const std::string& name : o.scenes)
  {
    slvscenes::Scene s;
    if (!slvscenes::loadScene(name, s))
    {
      std::cerr << "anchors: cannot load scene " << name << "\n";
      return 2;
    }
    auto prop = slvscenes::transferFunction(s, "smooth");
    for (double zoom : o.zooms)
      for (int size : o.sizes)
        failed += timeScene(s, prop, zoom, size, o);
  }
  return failed ? 1 : 0;
}

/// The scene as a .vtm and its view as JSON, for anchors_paraview.py.
int describe(const std::string& name, double zoom, const std::string& dir)
{
  slvscenes::Scene s;
  if (!slvscenes::loadScene(name, s))
    return 2;
  vtkSmartPointer<vtkMultiBlockDataSet> mb = vtkMultiBlockDataSet::SafeDownCast(s.data);
  if (!mb)
  {
    mb = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    mb->SetBlock(0, s.data);
  }
  vtkNew<vtkXMLMultiBlockDataWriter> w;
  w->SetInputData(mb);
  w->SetFileName((dir + "/" + name + ".vtm").c_str());
  if (!w->Write())
    return 1;
  auto prop = slvscenes::transferFunction(s, "smooth");
  vtkNew<vtkCamera> cam;
  slvscenes::frameScene(s, cam);
  cam->Zoom(zoom);
  std::ofstream js(dir + "/" + name + ".json");
  const auto vec = [&](const double* v, int n)
  {
    js << "[";
    for (int k = 0; k < n; ++k)
      js << (k ? ", " : "") << v[k];
    js << "]";
  };
  js.precision(17);
  js << "{\"array\": \"" << s.array << "\", \"cellData\": " << (s.cellData ? "true" : "false");
  js << ", \"position\": ";
  vec(cam->GetPosition(), 3);
  js << ", \"focalPoint\": ";
  vec(cam->GetFocalPoint(), 3);
  js << ", \"viewUp\": ";
  vec(cam->GetViewUp(), 3);
  js << ", \"viewAngle\": " << cam->GetViewAngle();
  js << ", \"unitDistance\": " << prop->GetScalarOpacityUnitDistance(0);
  js << ", \"rgbPoints\": [";
  vtkColorTransferFunction* c = prop->GetRGBTransferFunction(0);
  for (int i = 0; i < c->GetSize(); ++i)
  {
    double v[6];
    c->GetNodeValue(i, v);
    js << (i ? ", " : "") << v[0] << ", " << v[1] << ", " << v[2] << ", " << v[3];
  }
  js << "], \"opacityPoints\": [";
  vtkPiecewiseFunction* o = prop->GetScalarOpacity(0);
  for (int i = 0; i < o->GetSize(); ++i)
  {
    double v[4];
    o->GetNodeValue(i, v);
    js << (i ? ", " : "") << v[0] << ", " << v[1] << ", 0.5, 0";
  }
  js << "]}\n";
  return js ? 0 : 1;
}

/// A screenshot's RGB against the ground truth's (--compare-png).
int comparePng(
  const std::string& file, const std::string& name, int size, double zoom, const Options& o)
{
  slvscenes::Scene s;
  if (!slvscenes::loadScene(name, s))
  {
    std::cerr << "anchors: cannot load scene " << name << "\n";
    return 2;
  }
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(file.c_str()))
  {
    std::cerr << "anchors: cannot read " << file << "\n";
    return 2;
  }
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  vtkDataArray* px = img->GetPointData()->GetScalars();
  if (dims[0] != size || dims[1] != size || !px || px->GetNumberOfComponents() < 3)
  {
    std::cerr << "anchors: " << file << " is not a " << size << "x" << size << " RGB image\n";
    return 2;
  }
  auto prop = slvscenes::transferFunction(s, "smooth");
  const std::vector<double>& truth = truthOf(s, prop, zoom, size, o);
  std::vector<double> got, want;
  for (vtkIdType i = 0; i < px->GetNumberOfTuples(); ++i)
    for (int c = 0; c < 3; ++c)
    {
      got.push_back(px->GetComponent(i, c) / 255.0);
      want.push_back(truth[4 * static_cast<std::size_t>(i) + c]);
    }
  const slvbench::Errors e = slvbench::compare(got, want);
  std::printf("rmse,max_error\n%.3g,%.3g\n", e.rmse, e.maxErr);
  return 0;
}

int memory(
  const std::string& renderer, const std::string& name, int size, double zoom, const Options& o)
{
  slvscenes::Scene s;
  if (!slvscenes::loadScene(name, s))
    return 2;
  auto prop = slvscenes::transferFunction(s, "smooth");
  // An empty frame first, so that the OpenGL context is not counted; the
  // peak from then on is the renderer's own memory, its preprocessing (the
  // tetrahedralised copy for VTK's mappers) included.
  Run run;
  run.renderer = renderer;
  openWindow(run, size);
  run.win->Render();
  std::ofstream("/proc/self/clear_refs") << "5"; // resets VmHWM (Linux >= 4.0)
  const double before = statusMiB("VmRSS:");
  const bool ok = configure(run, s, prop, zoom, o);
  if (ok)
    frame(run); // one frame: ZSweep's take minutes on the larger scenes
  const double peak = statusMiB("VmHWM:");
  const double cells = s.tets ? double(s.tets->GetNumberOfCells()) : 0.0;
  std::printf("scene,renderer,rss_before_mib,peak_mib,tetrahedra,note\n%s,%s,%.1f,%.1f,%.0f,%s\n",
    name.c_str(), renderer.c_str(), before, peak, cells, run.note.c_str());
  return ok && !run.errors.errors ? 0 : 1;
}
} // namespace

int main(int argc, char** argv)
{
  Options o;
  std::string mode, renderer, scene = "tiny", dir = ".";
  int size = 500;
  double zoom = 1;
  for (int i = 1; i < argc; ++i)
  {
    const std::string k = argv[i];
    const auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (k == "--time" || k == "--smoke")
      mode = k;
    else if (k == "--describe")
    {
      mode = k;
      scene = next();
    }
    else if (k == "--out")
      dir = next();
    else if (k == "--compare-png")
    {
      mode = k;
      dir = next();
    }
    else if (k == "--memory")
    {
      mode = k;
      renderer = next();
    }
    else if (k == "--runs")
      o.runs = std::max(1, std::atoi(next().c_str()));
    else if (k == "--sizes")
    {
      o.sizes.clear();
      for (const std::string& v : split(next()))
        o.sizes.push_back(std::max(8, std::atoi(v.c_str())));
    }
    else if (k == "--scenes")
      o.scenes = split(next());
    else if (k == "--zooms")
    {
      o.zooms.clear();
      for (const std::string& v : split(next()))
        o.zooms.push_back(std::atof(v.c_str()));
    }
    else if (k == "--renderers")
      o.renderers = split(next());
    else if (k == "--budget")
      o.budget = std::atof(next().c_str());
    else if (k == "--max-tets")
      o.maxTets = std::atof(next().c_str());
    else if (k == "--gt-size")
      o.gtSize = std::max(0, std::atoi(next().c_str()));
    else if (k == "--gt-divisor")
      o.gtDivisor = std::max(0.25, std::atof(next().c_str()));
    else if (k == "--scene")
      scene = next();
    else if (k == "--size")
      size = std::max(8, std::atoi(next().c_str()));
    else if (k == "--zoom")
      zoom = std::atof(next().c_str());
    else
      mode = "";
  }
  for (const std::string& r : o.renderers)
    if (std::find(kRenderers.begin(), kRenderers.end(), r) == kRenderers.end())
      mode = "";
  if (mode == "--smoke")
  {
    o.runs = 1;
    o.sizes = { 48 };
    o.scenes = { "tiny" };
    o.gtSize = 16;
    return timeAll(o);
  }
  if (mode == "--time")
    return timeAll(o);
  if (mode == "--describe")
    return describe(scene, zoom, dir);
  if (mode == "--compare-png")
    return comparePng(dir, scene, size, zoom, o);
  if (mode == "--memory" &&
      std::find(kRenderers.begin(), kRenderers.end(), renderer) != kRenderers.end())
    return memory(renderer, scene, size, zoom, o);
  std::cerr << "usage: anchors --time [--runs N] [--sizes a,b] [--scenes a,b] [--zooms a,b] "
               "[--renderers scanline1,scanline2,zsweep,bunyk,pt] [--budget S] [--max-tets N] "
               "[--gt-size N]\n"
               "       anchors --memory RENDERER --scene S [--size N] [--zoom Z]\n"
               "       anchors --describe SCENE [--zoom Z] [--out DIR]\n"
               "       anchors --compare-png FILE --scene S [--zoom Z] [--size N]\n"
               "       anchors --smoke\n";
  return 2;
}
