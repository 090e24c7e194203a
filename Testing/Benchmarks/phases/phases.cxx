// scanline-bench phases: the renderer's three phases (vertex transform,
// Y-buckets, scan-lines) on 1 and 2 threads, and a 16-core model from the
// one-thread measurements (thesis Figure 4.2). Report: Phases.md.
#include "ShuttleBench.h"

#include <vtkDoubleArray.h>

#include <cstdio>
#include <functional>
#include <map>

namespace shuttlebench
{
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
} // namespace shuttlebench
