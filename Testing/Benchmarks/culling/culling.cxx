// scanline-bench culling: whole renders with and without the k-d tree at
// zoom 1 to 256, by the camera alone and with a restrict box that shrinks
// with the zoom (thesis Table 4.3, section 3.4.2). Report: Culling.md.
#include "ShuttleBench.h"

#include <cmath>
#include <cstdio>

namespace shuttlebench
{
namespace
{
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
} // namespace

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
} // namespace shuttlebench
