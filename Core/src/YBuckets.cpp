#include "YBuckets.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

namespace slv
{

namespace testing
{
bool inclusiveFillRule = false;
} // namespace testing
namespace
{
/// First pass for triangle IDs [lo, hi): the first and last covered
/// scan-line of each (or -1), counted per line and per carried band.
void classify(const FrameData& frame, int width, int height, std::size_t lo, std::size_t hi,
  std::int32_t* bucketOf, std::int32_t* lastOf, std::size_t* lineCount, std::size_t* bandCount)
{
  const std::size_t gridTriangles = frame.triangleOffset.back();
  std::uint32_t g = 0;
  while (g + 1 < frame.triangleOffset.size() && frame.triangleOffset[g + 1] <= lo)
    ++g;
  FrameTriangle f;
  for (std::size_t t = lo; t < hi; ++t)
  {
    // Every entry of the range is written here, by this thread: no serial
    // initialisation of the two arrays (5.4M entries each on the shuttle).
    bucketOf[t] = -1;
    lastOf[t] = -1;
    if (t < gridTriangles)
    {
      while (frame.triangleOffset[g + 1] <= t)
        ++g;
      if (!frame.selected.empty() && !frame.selected[t])
        continue;
      if (!frame.gridTriangle(g, t, f))
        continue;
    }
    else
      f = frame.clipped[t - gridTriangles];
    int j0, j1;
    if (!coveredLines(frame, f, width, height, j0, j1))
      continue; // crosses no scan-line or no pixel centre (3.1.1), or is clipped
    bucketOf[t] = j0;
    lastOf[t] = j1;
    ++lineCount[j0];
    for (int band = j0 / YBuckets::kBandLines + 1; band <= j1 / YBuckets::kBandLines; ++band)
      ++bandCount[band];
  }
}

/// Figure 3.7: bucket k of thread p starts after all of bucket k's entries
/// of threads 0..p-1. Turns per-thread counts into per-thread start
/// offsets and fills `offsets` (buckets + 1 entries) with the totals' prefix.
void startOffsets(std::vector<std::vector<std::size_t>>& counts, std::size_t buckets,
  std::vector<std::size_t>& offsets)
{
  offsets.assign(buckets + 1, 0);
  for (std::size_t k = 0; k < buckets; ++k)
  {
    std::size_t run = offsets[k];
    for (std::vector<std::size_t>& c : counts)
    {
      const std::size_t n = c[k];
      c[k] = run;
      run += n;
    }
    offsets[k + 1] = run;
  }
}
} // namespace

void YBuckets::build(const FrameData& frame, int width, int height, int threads)
{
  const std::size_t total = frame.triangleCount();
  const int bandCount = (height + kBandLines - 1) / kBandLines;
  const int nt = std::max(1, threads);
  // The thesis' bucket_clip_info; filled by classify().
  std::unique_ptr<std::int32_t[]> bucketOf(new std::int32_t[total]);
  std::unique_ptr<std::int32_t[]> lastOf(new std::int32_t[total]);
  std::vector<std::vector<std::size_t>> lineStart(nt, std::vector<std::size_t>(height, 0));
  std::vector<std::vector<std::size_t>> bandStart(nt, std::vector<std::size_t>(bandCount, 0));
  // Each thread owns one contiguous ID range in both passes, so the arrays
  // come out in ID order whatever the thread count.
  const auto lo = [&](int p) { return total * p / nt; };

#ifdef _OPENMP
#pragma omp parallel for num_threads(nt) schedule(static, 1)
#endif
  for (int p = 0; p < nt; ++p)
    classify(frame, width, height, lo(p), lo(p + 1), bucketOf.get(), lastOf.get(),
      lineStart[p].data(), bandStart[p].data());

  const auto serialStart = std::chrono::steady_clock::now();
  startOffsets(lineStart, height, offsets);
  startOffsets(bandStart, bandCount, carryOffsets);
  ids.resize(offsets[height]);
  carryIds.resize(carryOffsets[bandCount]);
  serialSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - serialStart).count();

#ifdef _OPENMP
#pragma omp parallel for num_threads(nt) schedule(static, 1)
#endif
  for (int p = 0; p < nt; ++p)
    for (std::size_t t = lo(p); t < lo(p + 1); ++t)
    {
      if (bucketOf[t] < 0)
        continue;
      ids[lineStart[p][bucketOf[t]]++] = static_cast<std::uint32_t>(t);
      for (int band = bucketOf[t] / kBandLines + 1; band <= lastOf[t] / kBandLines; ++band)
        carryIds[bandStart[p][band]++] = static_cast<std::uint32_t>(t);
    }
}

} // namespace slv
