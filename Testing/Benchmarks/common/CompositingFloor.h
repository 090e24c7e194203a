// The anchors' compositing floor: what compositing alone costs per fragment when the
// fragments are already sorted, with nothing else a renderer does (no
// triangles, spans, per-pixel lists, scalar interpolation or
// pre-integration). A frame cannot cost less than fragments x this / cores.
// VTK-free, so that the loop is plainly the bare one; the table is the
// core's, its lookup written out here with the per-scalar factor hoisted.
#ifndef ScanlineCompositingFloor_h
#define ScanlineCompositingFloor_h

#include "slv/TransferTable.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace slvbench
{

/// Seconds per fragment of the bare front-to-back loop (one table lookup at
/// the interval's mid-scalar, one expm1, the accumulation; no early ray
/// termination) over pre-sorted lists of `listLength` fragments: about 2^21
/// fragments in all, so that they stream from memory as a frame's do. The
/// depths and scalars are random (fixed seed), the scalars spread over the
/// table's range. The median of `runs` passes, on this thread.
inline double compositingFloorSeconds(const slv::TransferTable& t, int listLength, int runs = 5)
{
  struct Frag
  {
    double z;
    float s;
  };
  const int m = std::max(2, listLength);
  const std::size_t pixels = std::max<std::size_t>(1, (std::size_t(1) << 21) / m);
  std::vector<Frag> frags(pixels * m);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> step(0.0, 2.0 / m), scalar(t.lo, t.hi);
  for (std::size_t p = 0; p < pixels; ++p)
  {
    double z = 0;
    for (int k = 0; k < m; ++k)
    {
      z += step(rng);
      frags[p * m + k] = { z, float(scalar(rng)) };
    }
  }
  const int n = static_cast<int>(t.entries.size());
  const double perScalar = n > 1 && t.hi > t.lo ? (n - 1) / (t.hi - t.lo) : 0.0;
  std::vector<float> out(pixels * 4);
  std::vector<double> seconds;
  for (int r = 0; r < std::max(1, runs); ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t p = 0; p < pixels; ++p)
    {
      const Frag* f = &frags[p * m];
      double C[3] = { 0, 0, 0 }, A = 0;
      for (int k = 0; k + 1 < m; ++k)
      {
        const double x = std::clamp(
          (0.5 * (f[k].s + f[k + 1].s) - t.lo) * perScalar, 0.0, double(std::max(0, n - 1)));
        const int i = std::min(static_cast<int>(x), std::max(0, n - 2));
        const float w = float(x - i);
        const slv::TransferTable::Entry& a = t.entries[i];
        const slv::TransferTable::Entry& b = n > 1 ? t.entries[i + 1] : a;
        const double sigma = a.sigma + w * (b.sigma - a.sigma);
        const double alpha = -std::expm1(-sigma * (f[k + 1].z - f[k].z));
        const double weight = (1 - A) * alpha;
        C[0] += weight * (a.r + w * (b.r - a.r));
        C[1] += weight * (a.g + w * (b.g - a.g));
        C[2] += weight * (a.b + w * (b.b - a.b));
        A += weight;
      }
      float* o = &out[4 * p];
      o[0] = float(C[0]);
      o[1] = float(C[1]);
      o[2] = float(C[2]);
      o[3] = float(A);
    }
    seconds.push_back(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    // Keep the result observable, so that the loop cannot be dropped.
    volatile float sink = out[4 * (pixels / 2) + 3];
    (void)sink;
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[seconds.size() / 2] / double(pixels * m);
}

} // namespace slvbench

#endif
