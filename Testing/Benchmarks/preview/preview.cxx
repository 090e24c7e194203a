// scanline-bench preview: the k-d tree's approximate preview at each depth
// against the exact render, its time and its error (thesis 3.4.3).
// Report: Preview.md.
#include "ShuttleBench.h"

#include <cmath>
#include <cstdio>

namespace shuttlebench
{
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
              "deviates from them). What the preview guarantees is the data error: it never "
              "grows with depth (KdApproximation keeps each box's error term no larger than its "
              "parent's). The image RMS falls with depth too, but not necessarily at every step; "
              "the image max, one worst pixel, need not fall at all and is not bounded by the "
              "preview.\n\n",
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
} // namespace shuttlebench
