// The floor of issue 8: what compositing alone costs per fragment when the
// fragments are already sorted, with nothing else a renderer does (no
// triangles, spans, per-pixel lists, scalar interpolation or
// pre-integration). A frame cannot cost less than fragments x this / cores.
// VTK-free, so that the loop is plainly the bare one.
#ifndef ScanlineCompositingFloor_h
#define ScanlineCompositingFloor_h

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace slvbench
{

/// A transfer table: n entries of (r, g, b, extinction) over [lo, hi].
struct FloorTable
{
  double lo = 0, hi = 1;
  std::vector<float> rgbs; ///< 4 per entry
};

/// Seconds per fragment of the bare front-to-back loop (one table lookup at
/// the interval's mid-scalar, one expm1, the accumulation; no early ray
/// termination) over pre-sorted lists of `listLength` fragments: about 2^21
/// fragments in all, so that they stream from memory as a frame's do. The
/// depths and scalars are random (fixed seed), the scalars spread over the
/// table's range. The median of `runs` passes, on this thread.
inline double compositingFloorSeconds(const FloorTable& t, int listLength, int runs = 5)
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
  const int n = static_cast<int>(t.rgbs.size() / 4);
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
        const float* a = &t.rgbs[4 * i];
        const float* b = n > 1 ? a + 4 : a;
        const double sigma = a[3] + w * (b[3] - a[3]);
        const double alpha = -std::expm1(-sigma * (f[k + 1].z - f[k].z));
        const double weight = (1 - A) * alpha;
        C[0] += weight * (a[0] + w * (b[0] - a[0]));
        C[1] += weight * (a[1] + w * (b[1] - a[1]));
        C[2] += weight * (a[2] + w * (b[2] - a[2]));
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
