// accuracy-vs-time: the measurements behind AccuracyVsTime.md (accuracy.sh,
// beside this file). Not a test: nothing here passes or fails.
//
//   accuracy-vs-time [--runs N] [--sizes 128,256] [--scenes a,b,...]
//                    [--tfs smooth,sharp] [--no-anchors] [--csv FILE]
//                    [--dump DIR] [--slow SECONDS] [--gt-divisor D]
//   accuracy-vs-time --figure-4-10 --dump DIR [--runs N] [--sizes ...,N]
//
// For every scene, image size and transfer function it renders each row
// (this mapper's integration methods, face triangulations and
// ImageSampleDistance 1, 2, 4; VTK's ZSweep mapper with each of its four ray
// integrators and the Bunyk ray caster, both on the merged, tetrahedralised
// input) and compares its RGBA with the ground truth (Testing/GroundTruth,
// dense sampling of the dataset's own interpolant).
//
// Timing: every row renders through one offscreen vtkRenderWindow of the
// image size, as a user sees it; the rows take turns, round after round, so
// that machine noise hits them alike, and the median per row is kept.
// Errors: this mapper's image is its float image (RenderToImage at the
// reduced resolution, then upsampled bilinearly exactly as its texture is
// drawn); VTK's mappers give no float image, so theirs is read back from the
// 8-bit RGBA framebuffer (a quantisation floor of about 1/255/sqrt(12) =
// 1.1e-3 RMSE, stated in the report).
//
// One CSV line per row goes to --csv (default AccuracyVsTime.csv);
// accuracy_vs_time.py, beside this file, turns it into the report and plot.
#include "BenchmarkUtil.h"
#include "ScanlineReportScenes.h"
#include "vtkScanlineGroundTruth.h"
#include "vtkScanlineVolumeMapper.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredGrid.h>
#include <vtkTimerLog.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridHomogeneousRayIntegrator.h>
#include <vtkUnstructuredGridLinearRayIntegrator.h>
#include <vtkUnstructuredGridPartialPreIntegration.h>
#include <vtkUnstructuredGridPreIntegration.h>
#include <vtkUnstructuredGridVolumeRayCastMapper.h>
#include <vtkUnstructuredGridVolumeZSweepMapper.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using slvbench::ErrorCounter;
using slvbench::median;
using slvbench::split;
using slvscenes::dataDir;
using slvscenes::frameScene;
using slvscenes::loadScene;
using slvscenes::Scene;
using slvscenes::transferFunction;

// ---------------------------------------------------------------- rows

struct Row
{
  std::string renderer; // "scanline", "zsweep", "bunyk"
  std::string method;   // integration method / ray integrator
  int quadSplit = 2;
  int isd = 1;
  std::string label() const
  {
    std::ostringstream os;
    if (renderer == "scanline")
      os << "scan-line " << method << ", " << quadSplit << "-split, ISD " << isd;
    else
      os << (renderer == "zsweep" ? "VTK ZSweep " : "VTK Bunyk ") << method;
    return os.str();
  }
};

std::vector<Row> allRows(bool anchors)
{
  std::vector<Row> rows;
  for (const char* m : { "homogeneous", "preintegrated", "subdivided:4", "subdivided:16" })
    rows.push_back({ "scanline", m, 2, 1 });
  for (const char* m : { "homogeneous", "preintegrated" })
    rows.push_back({ "scanline", m, 4, 1 });
  for (int isd : { 2, 4 })
    for (const char* m : { "homogeneous", "preintegrated" })
      rows.push_back({ "scanline", m, 2, isd });
  if (anchors)
  {
    for (const char* m : { "homogeneous", "linear", "partial-preintegration", "preintegration" })
      rows.push_back({ "zsweep", m, 2, 1 });
    rows.push_back({ "bunyk", "default integrator", 2, 1 });
  }
  return rows;
}

/// One row's renderer in its own renderer/window, ready to render.
struct Setup
{
  Row row;
  vtkNew<vtkRenderWindow> win;
  vtkNew<vtkRenderer> ren;
  vtkNew<vtkVolume> vol;
  vtkSmartPointer<vtkScanlineVolumeMapper> scan;
  vtkSmartPointer<vtkAbstractVolumeMapper> mapper;
  ErrorCounter errors;
  std::vector<double> seconds;
  double warmup = 0;         // the first frame's seconds (not in the median)
  std::vector<double> image; // VTK rows: read back right after the first frame
  bool skipped = false;      // not run (--zsweep-max-tets)
};

void configure(Setup& st, Scene& s, vtkVolumeProperty* prop, vtkCamera* cam, int size)
{
  const Row& row = st.row;
  st.win->SetOffScreenRendering(1);
  st.win->SetSize(size, size);
  st.win->SetAlphaBitPlanes(1);
  st.win->SetMultiSamples(0);
  st.win->AddRenderer(st.ren);
  st.ren->SetBackground(0, 0, 0);
  st.ren->SetBackgroundAlpha(0);
  st.ren->GetActiveCamera()->DeepCopy(cam);
  st.vol->SetProperty(prop);
  if (row.renderer == "scanline")
  {
    st.scan = vtkSmartPointer<vtkScanlineVolumeMapper>::New();
    st.scan->SetInputDataObject(s.data);
    st.scan->SelectScalarArray(s.array.c_str());
    if (s.cellData)
      st.scan->SetScalarModeToUseCellFieldData();
    else
      st.scan->SetScalarModeToUsePointFieldData();
    st.scan->SetEarlyTerminationOpacity(1.0); // as the ground truth: no early stop
    st.scan->SetQuadSplit(row.quadSplit);
    st.scan->SetImageSampleDistance(row.isd);
    if (row.method == "homogeneous")
      st.scan->SetIntegrationMethod(vtkScanlineVolumeMapper::HOMOGENEOUS);
    else if (row.method == "preintegrated")
      st.scan->SetIntegrationMethod(vtkScanlineVolumeMapper::PRE_INTEGRATED);
    else
    {
      st.scan->SetIntegrationMethod(vtkScanlineVolumeMapper::SUBDIVIDED);
      st.scan->SetSubdivisions(std::atoi(row.method.c_str() + std::string("subdivided:").size()));
    }
    st.mapper = st.scan;
  }
  else
  {
    if (!s.tets)
      slvscenes::buildTets(s);
    if (row.renderer == "zsweep")
    {
      auto z = vtkSmartPointer<vtkUnstructuredGridVolumeZSweepMapper>::New();
      z->SetImageSampleDistance(1);
      z->AutoAdjustSampleDistancesOff();
      vtkSmartPointer<vtkUnstructuredGridVolumeRayIntegrator> ri;
      if (row.method == "homogeneous")
        ri = vtkSmartPointer<vtkUnstructuredGridHomogeneousRayIntegrator>::New();
      else if (row.method == "linear")
        ri = vtkSmartPointer<vtkUnstructuredGridLinearRayIntegrator>::New();
      else if (row.method == "partial-preintegration")
        ri = vtkSmartPointer<vtkUnstructuredGridPartialPreIntegration>::New();
      else
        ri = vtkSmartPointer<vtkUnstructuredGridPreIntegration>::New();
      z->SetRayIntegrator(ri);
      st.mapper = z;
    }
    else
    {
      auto b = vtkSmartPointer<vtkUnstructuredGridVolumeRayCastMapper>::New();
      b->SetImageSampleDistance(1);
      b->AutoAdjustSampleDistancesOff();
      // As many threads as this mapper uses (vtkMultiThreader's default).
      st.mapper = b;
    }
    st.mapper->SetInputDataObject(s.tets);
    st.mapper->SelectScalarArray(s.array.c_str());
    if (s.cellData)
      st.mapper->SetScalarModeToUseCellFieldData();
    else
      st.mapper->SetScalarModeToUsePointFieldData();
  }
  st.errors.watch(st.mapper);
  st.vol->SetMapper(st.mapper);
  st.ren->AddVolume(st.vol);
  st.ren->ResetCameraClippingRange();
}

double renderOnce(Setup& st)
{
  vtkNew<vtkTimerLog> t;
  t->StartTimer();
  st.win->Render();
  t->StopTimer();
  return t->GetElapsedTime();
}

/// Bilinear upsampling of a w x h RGBA float image to n x n, texel centres
/// at ((i + 0.5) / w) with clamped edges: what vtkScanlineImageDrawer's
/// linear texture shows at ImageSampleDistance > 1.
std::vector<double> upsample(const float* src, int w, int h, int n)
{
  std::vector<double> out(static_cast<std::size_t>(n) * n * 4);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
    {
      const double sx = std::clamp((x + 0.5) * w / n - 0.5, 0.0, w - 1.0);
      const double sy = std::clamp((y + 0.5) * h / n - 0.5, 0.0, h - 1.0);
      const int x0 = std::min(static_cast<int>(sx), w - 1),
                y0 = std::min(static_cast<int>(sy), h - 1);
      const int x1 = std::min(x0 + 1, w - 1), y1 = std::min(y0 + 1, h - 1);
      const double fx = sx - x0, fy = sy - y0;
      for (int c = 0; c < 4; ++c)
      {
        auto at = [&](int i, int j) { return static_cast<double>(src[4 * (j * w + i) + c]); };
        out[4 * (static_cast<std::size_t>(y) * n + x) + c] =
          (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x1, y0)) +
          fy * ((1 - fx) * at(x0, y1) + fx * at(x1, y1));
      }
    }
  return out;
}

/// The row's image as n x n premultiplied RGBA doubles, row 0 at the bottom
/// (VTK rows: what the window shows now).
std::vector<double> imageOf(Setup& st, int n)
{
  if (st.scan)
  {
    const int iw = std::max(1, static_cast<int>(std::lround(n / double(st.row.isd))));
    vtkNew<vtkImageData> img;
    if (!st.scan->RenderToImage(st.ren, st.vol, iw, iw, img))
      return {};
    auto* a = vtkFloatArray::SafeDownCast(img->GetPointData()->GetScalars());
    if (!a)
      return {};
    return upsample(a->GetPointer(0), iw, iw, n);
  }
  vtkNew<vtkUnsignedCharArray> px;
  st.win->GetRGBACharPixelData(0, 0, n - 1, n - 1, 0, px);
  std::vector<double> out(static_cast<std::size_t>(n) * n * 4);
  if (px->GetNumberOfValues() != static_cast<vtkIdType>(out.size()))
    return {};
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k] = px->GetValue(static_cast<vtkIdType>(k)) / 255.0;
  return out;
}

/// Writes premultiplied RGBA doubles as an 8-bit PNG (for looking at rows).
void writePng(const std::vector<double>& img, int n, const std::string& file)
{
  vtkNew<vtkImageData> im;
  im->SetDimensions(n, n, 1);
  im->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* p = static_cast<unsigned char*>(im->GetScalarPointer());
  for (std::size_t k = 0; k < img.size(); ++k)
    p[k] = static_cast<unsigned char>(std::lround(255 * std::clamp(img[k], 0.0, 1.0)));
  vtkNew<vtkPNGWriter> w;
  w->SetInputData(im);
  w->SetFileName(file.c_str());
  w->Write();
}

using slvbench::compare;
using slvbench::Errors;

struct Args
{
  int runs = 5;
  std::vector<int> sizes{ 128, 256 };
  std::vector<std::string> scenes = slvscenes::names();
  std::vector<std::string> tfs{ "smooth", "sharp" };
  bool anchors = true;
  std::string csv = "AccuracyVsTime.csv";
  std::string dump;     // folder for a PNG of every row's image (empty: none)
  bool figure = false;  // --figure-4-10: the diagonal study only
  double gtDivisor = 8; // ground-truth step = DefaultStep / gtDivisor
  double slow = 2;      // rows whose first frame takes longer are timed once
  // ZSweep is skipped on scenes with more tetrahedra than this. The default
  // runs it everywhere; on the LOX post (591,408 tets) one ZSweep frame took
  // 59 to 75 s at 64x64 here (blunt fin: 11 s), so lower it for quick runs.
  long zsweepMaxTets = 2000000;
};

Args parse(int argc, char** argv)
{
  Args a;
  for (int i = 1; i < argc; ++i)
  {
    const std::string k = argv[i];
    auto next = [&]() -> std::string
    {
      if (i + 1 >= argc)
      {
        std::cerr << "accuracy-vs-time: " << k << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (k == "--runs")
      a.runs = std::max(1, std::atoi(next().c_str()));
    else if (k == "--sizes")
    {
      a.sizes.clear();
      for (const auto& v : split(next()))
        a.sizes.push_back(std::clamp(std::atoi(v.c_str()), 8, 2048));
    }
    else if (k == "--scenes")
      a.scenes = split(next());
    else if (k == "--tfs")
      a.tfs = split(next());
    else if (k == "--no-anchors")
      a.anchors = false;
    else if (k == "--figure-4-10")
      a.figure = true;
    else if (k == "--dump")
      a.dump = next();
    else if (k == "--csv")
      a.csv = next();
    else if (k == "--zsweep-max-tets")
      a.zsweepMaxTets = std::atol(next().c_str());
    else if (k == "--slow")
      a.slow = std::max(0.0, std::atof(next().c_str()));
    else if (k == "--gt-divisor")
      a.gtDivisor = std::clamp(std::atof(next().c_str()), 1.0, 64.0);
    else
    {
      std::cerr << "accuracy-vs-time: unknown option " << k << "\n";
      std::exit(2);
    }
  }
  return a;
}
/// Thesis Figure 4.10 on the blunt fin with the sharp transfer function:
/// the grid in two index orders, which under the thesis' lowest-ID rule gave
/// the 2-split's diagonals two directions; the coordinate rule and the
/// 4-split's centre point both make the image independent of the order. Writes DIR/Figure410.csv
/// and the PNGs that accuracy_vs_time.py assembles into Figure410.png.
int figure410(const Args& args)
{
  Scene s;
  if (!loadScene("bluntfin", s))
  {
    std::cerr << "accuracy-vs-time: cannot load the blunt fin (data in " << dataDir() << ")\n";
    return 1;
  }
  Scene mirrored = s;
  auto* mb = vtkMultiBlockDataSet::SafeDownCast(s.data);
  auto* g = mb ? vtkStructuredGrid::SafeDownCast(mb->GetBlock(0)) : nullptr;
  if (!g)
    return 1;
  vtkNew<vtkMultiBlockDataSet> mmb;
  mmb->SetBlock(0, slvscenes::reverseI(g));
  mirrored.data = mmb;
  const int size = args.sizes.back();
  auto prop = transferFunction(s, "sharp");
  vtkNew<vtkCamera> cam;
  frameScene(s, cam);
  slvgt::Options go;
  go.arrayName = s.array;
  go.step = slvgt::DefaultStep(s.data, go) / args.gtDivisor;
  const std::vector<double> truth = slvgt::Render(s.data, prop, cam, size, size, go);
  writePng(truth, size, args.dump + "/fig410_truth.png");

  struct Case
  {
    std::string method;
    int split;
    bool mirror;
    std::unique_ptr<Setup> st;
  };
  std::vector<Case> cs;
  for (const char* m : { "homogeneous", "preintegrated" })
    for (int split : { 2, 4 })
      for (bool mirror : { false, true })
      {
        cs.push_back({ m, split, mirror, std::make_unique<Setup>() });
        cs.back().st->row = { "scanline", m, split, 1 };
        configure(*cs.back().st, mirror ? mirrored : s, prop, cam, size);
        renderOnce(*cs.back().st);
      }
  for (int run = 0; run < args.runs; ++run)
    for (std::size_t k = 0; k < cs.size(); ++k)
    {
      Setup& st = *cs[run % 2 ? cs.size() - 1 - k : k].st;
      st.seconds.push_back(renderOnce(st));
    }
  std::ofstream csv(args.dump + "/Figure410.csv");
  csv << "method,quad_split,index_order,median_s,runs,rmse,max_err,order_rmse,order_max,size\n";
  for (std::size_t k = 0; k < cs.size(); k += 2)
  {
    const std::vector<double> a = imageOf(*cs[k].st, size), b = imageOf(*cs[k + 1].st, size);
    const Errors between = compare(a, b);
    for (std::size_t m = 0; m < 2; ++m)
    {
      const Case& c = cs[k + m];
      const std::vector<double>& img = m ? b : a;
      const Errors e = compare(img, truth);
      csv << c.method << ',' << c.split << ',' << (c.mirror ? "i reversed" : "as stored") << ','
          << median(c.st->seconds) << ',' << c.st->seconds.size() << ',' << e.rmse << ','
          << e.maxErr << ',' << between.rmse << ',' << between.maxErr << ',' << size << '\n';
      writePng(img, size,
        args.dump + "/fig410_" + c.method + "_" + std::to_string(c.split) + "split_" +
          (c.mirror ? "reversed" : "stored") + ".png");
    }
    // |a - b| amplified 10x, opaque, for the figure.
    std::vector<double> diff(a.size());
    for (std::size_t p = 0; p < a.size(); p += 4)
    {
      for (int ch = 0; ch < 3; ++ch)
        diff[p + ch] = std::min(1.0, 10 * std::abs(a[p + ch] - b[p + ch]));
      diff[p + 3] = 1;
    }
    writePng(diff, size,
      args.dump + "/fig410_" + cs[k].method + "_" + std::to_string(cs[k].split) + "split_diff.png");
    std::cerr << cs[k].method << " " << cs[k].split
              << "-split: the two index orders differ by RMSE " << between.rmse << ", max "
              << between.maxErr << "\n";
  }
  return 0;
}
} // namespace

int main(int argc, char** argv)
{
  const Args args = parse(argc, argv);
  if (args.figure)
  {
    if (args.dump.empty())
    {
      std::cerr << "accuracy-vs-time: --figure-4-10 needs --dump DIR\n";
      return 2;
    }
    return figure410(args);
  }
  std::ofstream csv(args.csv);
  if (!csv)
  {
    std::cerr << "accuracy-vs-time: cannot write " << args.csv << "\n";
    return 2;
  }
  csv << "scene,size,tf,renderer,method,quad_split,isd,label,median_s,runs,rmse,max_err,psnr,"
         "status,gt_seconds,gt_halving_rmse,prep_seconds,cells\n";
  for (const std::string& name : args.scenes)
  {
    Scene s;
    if (!loadScene(name, s))
    {
      std::cerr << "accuracy-vs-time: cannot load scene " << name << " (data in " << dataDir()
                << ")\n";
      return 1;
    }
    std::cerr << "== " << s.what << "\n";
    for (int size : args.sizes)
      for (const std::string& tf : args.tfs)
      {
        auto prop = transferFunction(s, tf);
        vtkNew<vtkCamera> cam;
        frameScene(s, cam);

        // Ground truth, and its own convergence: the step halved once more.
        slvgt::Options go;
        go.arrayName = s.array;
        go.cellData = s.cellData;
        go.step = slvgt::DefaultStep(s.data, go) / args.gtDivisor;
        vtkNew<vtkTimerLog> t;
        t->StartTimer();
        const std::vector<double> truth = slvgt::Render(s.data, prop, cam, size, size, go);
        t->StopTimer();
        const double gtSeconds = t->GetElapsedTime();
        double halving = std::nan("");
        if (size == args.sizes.front())
        {
          slvgt::Options fine = go;
          fine.step = go.step / 2;
          halving = compare(slvgt::Render(s.data, prop, cam, size, size, fine), truth).rmse;
        }
        std::cerr << "   " << size << "^2 " << tf << ": ground truth " << gtSeconds
                  << " s, step halved changes it by RMSE " << halving << "\n";

        std::vector<std::unique_ptr<Setup>> setups;
        for (const Row& r : allRows(args.anchors))
        {
          setups.push_back(std::make_unique<Setup>());
          Setup& st = *setups.back();
          st.row = r;
          if (r.renderer == "zsweep")
          {
            if (!s.tets)
              slvscenes::buildTets(s);
            st.skipped = s.tets->GetNumberOfCells() > args.zsweepMaxTets;
            if (st.skipped)
              continue;
          }
          configure(st, s, prop, cam, size);
          st.warmup = renderOnce(st); // first frame: tables, textures, setup
          if (!st.scan && st.errors.errors == 0)
            st.image = imageOf(st, size);
        }
        for (int run = 0; run < args.runs; ++run)
          for (std::size_t k = 0; k < setups.size(); ++k)
          {
            // Alternate the order between rounds. A row whose first frame
            // took longer than --slow seconds is timed once (ZSweep takes
            // seconds to minutes a frame here); the report gives the count.
            Setup& st = *setups[run % 2 ? setups.size() - 1 - k : k];
            if (!st.skipped && st.errors.errors == 0 && (run == 0 || st.warmup <= args.slow))
              st.seconds.push_back(renderOnce(st));
          }
        for (auto& sp : setups)
        {
          Setup& st = *sp;
          const std::vector<double> img = st.errors.errors || st.skipped
                                            ? std::vector<double>()
                                            : (st.scan ? imageOf(st, size) : st.image);
          const bool ok = !st.skipped && st.errors.errors == 0 && img.size() == truth.size();
          if (!args.dump.empty() && ok)
          {
            std::string label = st.row.label();
            std::replace_if(
              label.begin(), label.end(), [](char c) { return !std::isalnum(c); }, '_');
            const std::string stem = args.dump + "/" + name + "_" + std::to_string(size) + "_" + tf;
            writePng(img, size, stem + "_" + label + ".png");
            writePng(truth, size, stem + "_truth.png");
          }
          const Errors e = ok ? compare(img, truth) : Errors{};
          const bool vtk = st.row.renderer != "scanline";
          csv << name << ',' << size << ',' << tf << ',' << st.row.renderer << ',' << st.row.method
              << ',' << st.row.quadSplit << ',' << st.row.isd << ",\"" << st.row.label() << "\","
              << (ok ? median(st.seconds) : std::nan("")) << ',' << st.seconds.size() << ','
              << e.rmse << ',' << e.maxErr << ',' << e.psnr << ','
              << (ok ? "ok" : (st.skipped ? "skipped" : "refused")) << ',' << gtSeconds << ','
              << halving << ',' << (vtk ? s.tetsSeconds : 0.0) << ','
              << (vtk && s.tets ? s.tets->GetNumberOfCells() : 0) << '\n';
          std::cerr << "   " << st.row.label() << ": " << (ok ? median(st.seconds) : -1.0)
                    << " s, RMSE " << e.rmse << ", max " << e.maxErr;
          if (st.scan)
            std::cerr << ", pre-integration tables built "
                      << st.scan->GetPreIntegrationBuildCount();
          std::cerr << "\n";
        }
        csv.flush();
      }
  }
  return 0;
}
