// Exact empty-space skipping (slv/EmptySpace.h): the faces it drops against
// a brute-force classification of the input's own cells, and frames with
// it bit for bit the frames without it, on every path it may take.
#include "CoreTestUtil.h"

#include "slv/EmptySpace.h"
#include "slv/Gradients.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

using namespace slv;

namespace
{
/// A smooth field in about [0.1, 0.9] over [-1, 1]^3.
double field(const Vec3& p)
{
  return 0.5 + 0.4 * std::sin(1.7 * p.x + 0.6 * p.y) * std::cos(1.3 * p.z);
}

/// A feature transfer function: opaque only in a band around `centre`, zero
/// elsewhere, with colour everywhere (so a wrong skip would show).
TransferTable featureTable(double centre = 0.8, double width = 0.06, int n = 256)
{
  std::vector<float> rgb(3 * n), a(n);
  for (int k = 0; k < n; ++k)
  {
    const double s = double(k) / (n - 1);
    rgb[3 * k] = float(s);
    rgb[3 * k + 1] = float(1 - s);
    rgb[3 * k + 2] = 0.6f;
    a[k] = std::fabs(s - centre) < width ? float(0.9 - 8 * std::fabs(s - centre)) : 0.0f;
  }
  return TransferTable::fromSamples(0.0, 1.0, rgb.data(), a.data(), n, 0.2);
}

Camera perspective()
{
  Camera c;
  c.position = { 2.2, 1.4, 3.1 };
  c.focalPoint = { 0, 0, 0 };
  c.viewAngle = 35;
  return c;
}

struct Frame
{
  Image image;
  RenderStats stats;
};

Frame render(const std::vector<const Grid*>& grids, const Camera& c, RenderSettings rs,
  const TransferTable& tf, const EmptySpace* es, int size = 48)
{
  rs.emptySpace = es;
  Frame f;
  f.image = slvtest::renderGrids(grids, c, size, size, tf, rs, &f.stats);
  return f;
}

bool sameBits(const Image& a, const Image& b)
{
  return a.width == b.width && a.height == b.height && a.rgba.size() == b.rgba.size() &&
         std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)) == 0;
}

double opacitySum(const Image& im)
{
  double s = 0;
  for (std::size_t k = 3; k < im.rgba.size(); k += 4)
    s += im.rgba[k];
  return s;
}

/// With and without `es`: the same bits, and some triangles left out.
void expectSameFrame(const std::vector<const Grid*>& grids, const Camera& c,
  const RenderSettings& rs, const TransferTable& tf, const EmptySpace& es, const char* what,
  bool expectSkips = true)
{
  SCOPED_TRACE(what);
  const Frame plain = render(grids, c, rs, tf, nullptr);
  const Frame skipped = render(grids, c, rs, tf, &es);
  EXPECT_TRUE(sameBits(plain.image, skipped.image));
  EXPECT_GT(opacitySum(plain.image), 1.0); // the feature shows
  EXPECT_EQ(plain.stats.emptySpaceTriangles, 0u);
  EXPECT_EQ(plain.stats.stateErrors, skipped.stats.stateErrors);
  EXPECT_EQ(std::string(plain.stats.kernel), std::string(skipped.stats.kernel));
  if (expectSkips)
  {
    EXPECT_GT(skipped.stats.emptySpaceTriangles, 0u);
    EXPECT_LT(skipped.stats.activeTriangles, plain.stats.activeTriangles);
    EXPECT_LT(skipped.stats.fragments, plain.stats.fragments);
  }
}

/// The input's own cells, for the brute-force oracle: each cell's point
/// scalars' range and its bounds, from the connectivity (not from faces).
struct Cells
{
  std::vector<double> lo, hi;
  std::vector<Box> boxes;
};

Cells cellsOf(const UnstructuredInput& in)
{
  Cells c;
  const std::size_t n = in.shapes.size();
  c.lo.assign(n, 1e300);
  c.hi.assign(n, -1e300);
  c.boxes.assign(n, Box{});
  for (std::size_t k = 0; k < n; ++k)
    for (std::int64_t i = in.offsets[k]; i < in.offsets[k + 1]; ++i)
    {
      const std::int64_t p = in.connectivity[i];
      c.lo[k] = std::min(c.lo[k], double(in.scalars[p]));
      c.hi[k] = std::max(c.hi[k], double(in.scalars[p]));
      c.boxes[k].add(in.points[p]);
    }
  return c;
}

/// The cells on the faces of grid g that `es` drops (each once per face).
std::vector<std::int32_t> droppedCells(const EmptySpace& es, std::size_t g, const Grid& grid)
{
  std::vector<std::int32_t> out;
  const std::vector<unsigned char>* kept = es.kept(g);
  for (std::size_t id = 0; kept && id < grid.faces->size(); ++id)
  {
    Face f;
    if (!(*kept)[id] && grid.faces->face(id, f))
      out.insert(out.end(), { f.cellPos, f.cellNeg });
  }
  return out;
}

/// Is the table's extinction zero at 2001 evenly spaced scalars over
/// [a, b], the scalars one table entry beyond included?
bool zeroByLookups(const TransferTable& tf, double a, double b)
{
  const double step = (tf.hi - tf.lo) / (tf.entries.size() - 1);
  a -= step;
  b += step;
  for (int k = 0; k <= 2000; ++k)
    if (tf.lookup(a + (b - a) * k / 2000).sigma != 0)
      return false;
  return true;
}
} // namespace

// The one numerical test the classification rests on, against dense
// lookups: whatever transparent() accepts has zero extinction throughout,
// and it accepts every range with two entries of zero around it.
TEST(EmptySpace, TransparentAgreesWithDenseLookups)
{
  const TransferTable tf = featureTable(0.5, 0.1, 64);
  const std::vector<std::uint32_t> prefix = EmptySpace::opaquePrefix(tf);
  const double step = 1.0 / 63;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 1.3);
  int accepted = 0;
  for (int trial = 0; trial < 4000; ++trial)
  {
    double a = u(rng), b = a + 0.2 * std::abs(u(rng)) * std::abs(u(rng));
    const bool t = EmptySpace::transparent(tf, prefix, a, b);
    accepted += t;
    if (t)
      EXPECT_TRUE(zeroByLookups(tf, a, b)) << a << " " << b;
    // Entirely in the zero part with a margin of three entries: accepted.
    const bool below = b<0.4 - 3 * step, above = a> 0.6 + 3 * step;
    if (below || above)
      EXPECT_TRUE(t) << a << " " << b;
  }
  EXPECT_GT(accepted, 1000);
  EXPECT_FALSE(EmptySpace::transparent(tf, prefix, std::nan(""), 0.1));
  EXPECT_FALSE(EmptySpace::transparent(tf, prefix, 0.0, INFINITY));
  EXPECT_TRUE(EmptySpace::transparent(tf, prefix, -1e30, -1e29)); // clamped to entry 0
  EXPECT_FALSE(EmptySpace::transparent(tf, prefix, 0.1, 0.9));
  // An empty range: lookup() gives entry 0 for everything.
  TransferTable flat = tf;
  flat.hi = flat.lo;
  EXPECT_TRUE(EmptySpace::transparent(flat, prefix, 0.3, 0.9));
}

// Every dropped face joins two cells that the brute force, from the input's
// connectivity, finds transparent over their whole range; and every
// interior face between two cells well inside the zero part is dropped.
TEST(EmptySpace, DropsExactlyTheFacesBetweenTransparentCells)
{
  const TransferTable tf = featureTable();
  const UnstructuredInput in =
    slvtest::kuhnTetsInput({ -1, -1, -1 }, { 1, 1, 1 }, 6, 0.02, 3, field);
  BuildReport report;
  const Grid grid = buildUnstructuredGrid(in, report);
  ASSERT_EQ(grid.numberOfCells(), in.shapes.size());
  const Cells cells = cellsOf(in);
  EmptySpace es;
  ASSERT_TRUE(es.update({ &grid }, 1, tf, 2));
  ASSERT_NE(es.kept(0), nullptr);
  const std::vector<unsigned char>& kept = *es.kept(0);
  ASSERT_EQ(kept.size(), grid.faces->size());
  const double step = 1.0 / 255;
  std::size_t dropped = 0, interior = 0, mustDrop = 0;
  for (std::size_t id = 0; id < grid.faces->size(); ++id)
  {
    Face f;
    ASSERT_TRUE(grid.faces->face(id, f));
    if (!kept[id])
    {
      ++dropped;
      ASSERT_GE(f.cellPos, 0);
      ASSERT_GE(f.cellNeg, 0);
      for (std::int32_t c : { f.cellPos, f.cellNeg })
        EXPECT_TRUE(zeroByLookups(tf, cells.lo[c], cells.hi[c])) << "cell " << c;
    }
    if (f.cellPos < 0 || f.cellNeg < 0)
    {
      EXPECT_TRUE(kept[id]) << "a boundary face was dropped";
      continue;
    }
    ++interior;
    const auto clear = [&](int c) { return cells.hi[c] < 0.74 - 3 * step; };
    if (clear(f.cellPos) && clear(f.cellNeg))
    {
      ++mustDrop;
      EXPECT_FALSE(kept[id]);
    }
  }
  EXPECT_EQ(dropped, es.droppedTriangles());
  EXPECT_GT(mustDrop, interior / 4);
  EXPECT_GT(es.emptyCells(), 0u);
  EXPECT_EQ(es.emptyCells(), es.transparentCells()); // one grid: every cell is alone
  EXPECT_LT(es.emptyCells(), es.cells());
}

// The image does not change by a bit: hexahedra and tetrahedra, one and two
// threads, perspective and parallel, homogeneous and pre-integrated, the
// generic kernel with shading, gradient opacity, a restrict box and a
// clipping plane.
TEST(EmptySpace, FramesAreBitIdentical)
{
  const TransferTable tf = featureTable();
  const Grid hexes = slvtest::boxGrid({ -1, -1, -1 }, { 1, 1, 1 }, 14, field);
  const Grid tets = slvtest::kuhnTets({ -1, -1, -1 }, { 1, 1, 1 }, 7, 0.03, 5, field);
  for (const Grid* g : { &hexes, &tets })
  {
    const std::vector<const Grid*> grids{ g };
    EmptySpace es;
    es.update(grids, 1, tf, 2);
    ASSERT_GT(es.droppedTriangles(), 0u);
    for (IntegrationMethod m : { IntegrationMethod::Homogeneous, IntegrationMethod::PreIntegrated,
           IntegrationMethod::Subdivided })
      for (int threads : { 1, 2 })
      {
        RenderSettings rs;
        rs.integration = m;
        rs.threads = threads;
        expectSameFrame(grids, perspective(), rs, tf, es, "perspective");
        expectSameFrame(grids, slvtest::orthoCamera(), rs, tf, es, "parallel");
      }
    RenderSettings rs;
    rs.genericKernel = true;
    expectSameFrame(grids, perspective(), rs, tf, es, "generic");
    rs.crop = true;
    rs.cropBox.lo[0] = rs.cropBox.lo[1] = rs.cropBox.lo[2] = -0.7;
    rs.cropBox.hi[0] = rs.cropBox.hi[1] = rs.cropBox.hi[2] = 0.6;
    rs.clipPlanes.push_back({ { 0.1, 0, 0 }, { -0.6, 0.2, 0.77 } });
    expectSameFrame(grids, perspective(), rs, tf, es, "restrict box and plane");
  }
  // Shading and gradient opacity (the generic kernel), on hexahedra with
  // gradients.
  Grid shaded = slvtest::boxGrid({ -1, -1, -1 }, { 1, 1, 1 }, 12, field);
  shaded.gradients = pointGradients(shaded);
  EmptySpace es;
  es.update({ &shaded }, 1, tf, 2);
  RenderSettings lit;
  lit.shading.enabled = true;
  lit.shading.ambient = 0.3;
  lit.shading.diffuse = 0.7;
  lit.shading.specular = 0.2;
  lit.lights.push_back({ { 0.3, 0.5, 0.81 }, { 1, 1, 1 } });
  lit.gradientOpacity.factors = { 0.2f, 1.0f };
  lit.gradientOpacity.hi = 2;
  expectSameFrame({ &shaded }, perspective(), lit, tf, es, "shading, gradient opacity");
}

// The eye inside the grid: the near plane's caps of empty cells are made
// though their faces are gone, and the inside/outside walk starts right.
TEST(EmptySpace, EyeInsideTheGrid)
{
  const TransferTable tf = featureTable();
  const Grid grid = slvtest::boxGrid({ -1, -1, -1 }, { 1, 1, 1 }, 12, field);
  EmptySpace es;
  es.update({ &grid }, 1, tf, 1);
  Camera c;
  c.position = { 0.15, -0.1, 0.3 };
  c.focalPoint = { -0.5, 0.2, -1 };
  c.viewAngle = 70;
  c.nearClip = 0.05;
  for (IntegrationMethod m : { IntegrationMethod::Homogeneous, IntegrationMethod::PreIntegrated })
  {
    RenderSettings rs;
    rs.integration = m;
    expectSameFrame({ &grid }, c, rs, tf, es, "inside");
    const Frame f = render({ &grid }, c, rs, tf, &es);
    EXPECT_GT(f.stats.nearClippedTriangles, 0u);
  }
}

// Cell scalars: a cell is empty by its own value.
TEST(EmptySpace, CellScalars)
{
  UnstructuredInput in = slvtest::kuhnTetsInput({ -1, -1, -1 }, { 1, 1, 1 }, 6, 0.0, 1, field);
  std::vector<float> perCell;
  for (std::size_t c = 0; c < in.shapes.size(); ++c)
  {
    Vec3 centre{ 0, 0, 0 };
    for (std::int64_t i = in.offsets[c]; i < in.offsets[c + 1]; ++i)
      centre = centre + 0.25 * in.points[in.connectivity[i]];
    perCell.push_back(float(field(centre)));
  }
  in.scalars = perCell;
  in.cellScalars = true;
  BuildReport report;
  const Grid grid = buildUnstructuredGrid(in, report);
  ASSERT_TRUE(grid.cellScalars);
  const TransferTable tf = featureTable(0.75, 0.1);
  EmptySpace es;
  es.update({ &grid }, 1, tf, 1);
  EXPECT_GT(es.droppedTriangles(), 0u);
  expectSameFrame({ &grid }, perspective(), RenderSettings{}, tf, es, "cell scalars");
}

// Overlapping grids: cells whose bounds meet another grid keep their faces,
// and under every overlap policy the frame is the same.
TEST(EmptySpace, OverlappingGridsKeepTheSharedRegion)
{
  const TransferTable tf = featureTable();
  const UnstructuredInput in =
    slvtest::kuhnTetsInput({ -1, -1, -1 }, { 1, 1, 1 }, 6, 0.02, 9, field);
  BuildReport report;
  const Grid a = buildUnstructuredGrid(in, report);
  const Grid b = slvtest::boxGrid({ 0.2, -0.5, -0.4 }, { 1.6, 0.9, 1.0 }, 9, field);
  const std::vector<const Grid*> grids{ &a, &b };
  EmptySpace es;
  es.update(grids, 1, tf, 2);
  ASSERT_NE(es.kept(0), nullptr);
  const Cells cells = cellsOf(in);
  for (std::int32_t c : droppedCells(es, 0, a))
    EXPECT_FALSE(cells.boxes[c].overlaps(b.bounds)) << "cell " << c << " meets the other grid";
  EXPECT_LT(es.emptyCells(), es.transparentCells());
  for (OverlapPolicy p : { OverlapPolicy::Average, OverlapPolicy::Priority, OverlapPolicy::Sum })
    for (PriorityRule r : { PriorityRule::FinestCell, PriorityRule::BlockOrder })
    {
      RenderSettings rs;
      rs.overlap = p;
      rs.priorityRule = r;
      expectSameFrame(grids, perspective(), rs, tf, es, "overlap");
    }
}

// Only where it is exact: the other blend modes read the scalar at every
// crossing, and a depth profile keeps its knots.
TEST(EmptySpace, OnlyUnderCompositeBlending)
{
  const TransferTable tf = featureTable();
  const Grid grid = slvtest::boxGrid({ -1, -1, -1 }, { 1, 1, 1 }, 10, field);
  EmptySpace es;
  es.update({ &grid }, 1, tf, 1);
  for (BlendMode b : { BlendMode::MaximumIntensity, BlendMode::MinimumIntensity,
         BlendMode::AverageIntensity, BlendMode::Additive, BlendMode::Isosurface })
  {
    RenderSettings rs;
    rs.blend = b;
    rs.isoValues = { 0.5 };
    const Frame with = render({ &grid }, perspective(), rs, tf, &es);
    const Frame without = render({ &grid }, perspective(), rs, tf, nullptr);
    EXPECT_EQ(with.stats.emptySpaceTriangles, 0u);
    EXPECT_TRUE(sameBits(with.image, without.image));
  }
  RenderSettings rs;
  rs.depthProfile = true;
  EXPECT_EQ(render({ &grid }, perspective(), rs, tf, &es).stats.emptySpaceTriangles, 0u);
}

// Built once per scene and table: update() rebuilds only on a change, and a
// frame of other grids ignores it.
TEST(EmptySpace, RebuildsOnlyWhenSceneOrTableChange)
{
  TransferTable tf = featureTable();
  const Grid a = slvtest::boxGrid({ -1, -1, -1 }, { 1, 1, 1 }, 8, field);
  const Grid b = slvtest::boxGrid({ 3, -1, -1 }, { 5, 1, 1 }, 8, field);
  EmptySpace es;
  EXPECT_TRUE(es.update({ &a }, 1, tf, 1));
  EXPECT_FALSE(es.update({ &a }, 1, tf, 1));
  EXPECT_TRUE(es.update({ &a }, 2, tf, 1)); // a new scene build
  tf.entries[3].sigma = 0.5f;
  EXPECT_TRUE(es.update({ &a }, 2, tf, 1)); // the table changed
  EXPECT_FALSE(es.update({ &a }, 2, tf, 1));
  EXPECT_EQ(es.builds(), 3);
  EXPECT_TRUE(es.matches({ &a }));
  EXPECT_FALSE(es.matches({ &a, &b }));
  EXPECT_FALSE(es.matches({ &b }));
  EXPECT_EQ(
    render({ &a, &b }, perspective(), RenderSettings{}, tf, &es).stats.emptySpaceTriangles, 0u);
  // A table with no zero: nothing to drop.
  const TransferTable opaque = slvtest::constantTable(0.3f);
  es.update({ &a }, 3, opaque, 1);
  EXPECT_EQ(es.droppedTriangles(), 0u);
  EXPECT_EQ(es.kept(0), nullptr);
  EXPECT_EQ(es.emptyCells(), 0u);
  EXPECT_EQ(es.cells(), a.numberOfCells());
}

// A grid whose bounds are much larger than its cells (a thin slab across
// the diagonal): cells inside those bounds that meet none of its cells are
// alone and lose their faces; none that meets one of its cells (brute force
// over the slab's own cells) does; the frame is the same under every
// overlap policy.
TEST(EmptySpace, AloneMeansMeetingNoOtherGridsCells)
{
  const TransferTable tf = featureTable();
  const UnstructuredInput in =
    slvtest::kuhnTetsInput({ -1, -1, -1 }, { 1, 1, 1 }, 8, 0.02, 4, field);
  BuildReport report;
  const Grid a = buildUnstructuredGrid(in, report);
  // The slab: points p = u e1 + v e2 + w n, thin along n = (1, 1, 1)/sqrt 3.
  StructuredInput slab;
  const int n = 9;
  slab.dims = { n, n, 2 };
  const Vec3 e1{ 0.7071, -0.7071, 0 }, e2{ 0.4082, 0.4082, -0.8165 }, nn{ 0.577, 0.577, 0.577 };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        const double u = -1.3 + 2.6 * i / (n - 1), v = -1.3 + 2.6 * j / (n - 1), w = 0.08 * k;
        const Vec3 p = u * e1 + v * e2 + w * nn;
        slab.points.push_back(p);
        slab.scalars.push_back(float(field(p)));
      }
  std::vector<Box> slabCells;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i)
    {
      Box b;
      for (int dk = 0; dk < 2; ++dk)
        for (int dj = 0; dj < 2; ++dj)
          for (int di = 0; di < 2; ++di)
            b.add(slab.points[(dk * n + j + dj) * n + i + di]);
      slabCells.push_back(b);
    }
  const Grid b = buildStructuredGrid(slab, report);
  const std::vector<const Grid*> grids{ &a, &b };
  EmptySpace es;
  es.update(grids, 1, tf, 2);
  ASSERT_NE(es.kept(0), nullptr);
  const Cells cells = cellsOf(in);
  std::size_t insideBounds = 0;
  for (std::int32_t c : droppedCells(es, 0, a))
  {
    for (const Box& sc : slabCells)
      EXPECT_FALSE(cells.boxes[c].overlaps(sc)) << "cell " << c << " meets the slab";
    insideBounds += cells.boxes[c].overlaps(b.bounds);
  }
  EXPECT_GT(insideBounds, 100u) << "cells within the slab's bounds but off its cells";
  for (OverlapPolicy p : { OverlapPolicy::Average, OverlapPolicy::Priority, OverlapPolicy::Sum })
  {
    RenderSettings rs;
    rs.overlap = p;
    expectSameFrame(grids, perspective(), rs, tf, es, "slab");
  }
}
