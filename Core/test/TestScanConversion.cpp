// Scan conversion invariants: endpoint-exact canonical edges (3.1.3), the
// top-left fill rule, and the depth order of the per-pixel list (3.1.2).
#include "CoreTestUtil.h"

#include "ActiveTriangleList.h"
#include "EdgeInterpolation.h"
#include "SpanList.h"
#include "YBuckets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace slv;

namespace
{
FrameData frameOf(const std::vector<ScreenVertex>& v)
{
  FrameData f;
  f.screen.reset(new ScreenVertex[v.size()]);
  f.q.reset(new double[v.size()]);
  f.projected.reset(new unsigned char[v.size()]);
  for (std::size_t k = 0; k < v.size(); ++k)
  {
    f.screen[k] = v[k];
    f.q[k] = 0.1 * double(k) + v[k].x;
    f.projected[k] = 1;
  }
  return f;
}
} // namespace

TEST(ScanConversion, EdgeInterpolationIsCanonicalEndpointExactAndBounded)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-50, 50);
  for (int trial = 0; trial < 2000; ++trial)
  {
    FrameData f = frameOf({ { u(rng), u(rng), u(rng) }, { u(rng), u(rng), u(rng) } });
    const ScreenVertex &a = f.screen[0], &b = f.screen[1];
    if (a.y == b.y)
      continue;
    // Both directions give bit-identical results: shared edges agree.
    for (double y : { a.y, b.y, 0.5 * (a.y + b.y), a.y + 0.1 * (b.y - a.y), u(rng) })
    {
      const EdgePoint p = interpolateEdge(f, 0, 1, y);
      const EdgePoint q = interpolateEdge(f, 1, 0, y);
      ASSERT_EQ(p.x, q.x);
      ASSERT_EQ(p.z, q.z);
      ASSERT_EQ(p.q, q.q);
      ASSERT_GE(p.x, std::min(a.x, b.x));
      ASSERT_LE(p.x, std::max(a.x, b.x));
    }
    EXPECT_EQ(interpolateEdge(f, 0, 1, a.y).x, a.x);
    EXPECT_EQ(interpolateEdge(f, 0, 1, b.y).x, b.x);
    EXPECT_EQ(interpolateEdge(f, 0, 1, b.y).z, b.z);
  }
}

TEST(ScanConversion, FanAroundAVertexOnAPixelCentreCoversEachCentreOnce)
{
  // A closed fan of 7 triangles around (5.5, 5.5), a pixel centre, with
  // spokes through other pixel centres and random points: every centre in
  // the fan's hull is covered by exactly one triangle, including the hub.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<ScreenVertex> v{ { 5.5, 5.5, 0 } };
  const int n = 7;
  for (int k = 0; k < n; ++k)
  {
    const double a = 2 * M_PI * k / n;
    const double r = (k % 2) ? 4.0 : 3.0 + jitter(rng);
    double x = 5.5 + r * std::cos(a), y = 5.5 + r * std::sin(a);
    if (k == 0)
      x = 9.5, y = 5.5; // a spoke along a scan-line, ending on a centre
    if (k == 2)
      x = std::round(x - 0.5) + 0.5, y = std::round(y - 0.5) + 0.5; // rim vertex on a centre
    v.push_back({ x, y, 0 });
  }
  FrameData f = frameOf(v);
  Grid g; // only its face set is used
  std::vector<Face> faces;
  for (int k = 0; k < n; ++k)
    faces.push_back({ { 0, std::uint32_t(1 + k), std::uint32_t(1 + (k + 1) % n) }, -1, 0 });
  g.faces = std::make_unique<ExplicitFaceSet>(faces);
  g.points.resize(v.size());
  f.grids = { &g };
  f.vertexOffset = { 0, v.size() };
  f.triangleOffset = { 0, faces.size() };
  YBuckets buckets;
  buckets.build(f, 12, 12);
  // The two-pass build split over threads (Figure 3.7) gives the same arrays.
  for (int threads : { 2, 3, 16 })
  {
    YBuckets parallel;
    parallel.build(f, 12, 12, threads);
    EXPECT_EQ(parallel.ids, buckets.ids) << threads;
    EXPECT_EQ(parallel.offsets, buckets.offsets) << threads;
    EXPECT_EQ(parallel.carryIds, buckets.carryIds) << threads;
    EXPECT_EQ(parallel.carryOffsets, buckets.carryOffsets) << threads;
  }
  ActiveTriangleList active;
  int covered[12][12] = {};
  for (int line = 0; line < 12; ++line)
  {
    active.retire(line);
    active.add(f, buckets.ids.data() + buckets.begin(line), buckets.ids.data() + buckets.end(line));
    std::vector<Span> spans;
    active.spans(f, line, 12, spans);
    for (const Span& s : spans)
      for (int i = s.first; i <= s.last; ++i)
        ++covered[line][i];
  }
  EXPECT_EQ(covered[5][5], 1) << "the hub";
  int inside = 0;
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i)
    {
      ASSERT_LE(covered[j][i], 1) << i << "," << j;
      inside += covered[j][i];
    }
  EXPECT_GT(inside, 30);
}

TEST(ScanConversion, InsertionSortKeepsDepthOrderAcrossCrossings)
{
  // Spans whose depths cross along the scan-line: at every pixel the list is
  // sorted, and it contains exactly the spans covering that pixel.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> px(0, 63);
  std::vector<Span> spans;
  for (std::uint32_t k = 0; k < 40; ++k)
  {
    Span s{};
    int a = px(rng), b = px(rng);
    s.first = std::min(a, b);
    s.last = std::max(a, b);
    s.x0 = s.first + 0.5;
    s.z0 = u(rng);
    s.dz = 0.05 * u(rng);
    s.key = k;
    spans.push_back(s);
  }
  XBuckets xb;
  xb.build(spans, 64);
  SpanList list;
  for (int i = 0; i < 64; ++i)
  {
    list.advance(
      i, spans, xb.order.data() + xb.offsets[i], xb.order.data() + xb.offsets[i + 1], nullptr);
    std::size_t expected = 0;
    for (const Span& s : spans)
      expected += (s.first <= i && i <= s.last);
    ASSERT_EQ(list.size(), expected);
    for (std::size_t k = 0; k < list.size(); ++k)
    {
      // Each fragment is its span's at the pixel centre.
      const Span& s = spans[list.span(k)];
      EXPECT_EQ(list.fragments()[k].z, s.z0 + s.dz * (i + 0.5 - s.x0));
      if (k > 0)
        ASSERT_LE(list.fragments()[k - 1].z, list.fragments()[k].z) << "pixel " << i;
    }
  }
}
