// scanline-bench memory: resident memory of the input, the renderer's scene,
// a render and a k-d tree copy (thesis Figure 4.3, section 4.1.3).
// Report: Memory.md.
#include "ShuttleBench.h"

#include <cstdio>

namespace shuttlebench
{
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
} // namespace shuttlebench
