// What the fuzz targets make of their bytes (Testing/Stability.md case 9):
// grids, surfaces, lights and materials from a FuzzedDataProvider, and the
// checks every rendered image must pass. Shared by the renderer's targets and
// the k-d tree's.
#include "FuzzInputs.h"

#include "slv/EmptySpace.h"
#include "slv/NanCells.h"
#include "slv/Renderer.h"
#include "slv/StructuredGridBuilder.h"
#include "slv/SurfaceBuilder.h"
#include "slv/UnstructuredGridBuilder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace slvfuzz
{
double anyDouble(FuzzedDataProvider& in)
{
  // Mostly moderate values in a small box, sometimes the special ones.
  switch (in.ConsumeIntegralInRange<int>(0, 15))
  {
    case 0:
      return NAN;
    case 1:
      return in.ConsumeBool() ? INFINITY : -INFINITY;
    case 2:
      return in.ConsumeFloatingPoint<double>(); // anything, 1e308 included
    case 3:
      return 1e6 + in.ConsumeFloatingPointInRange<double>(-1e-2, 1e-2);
    default:
      return in.ConsumeFloatingPointInRange<double>(-2.0, 2.0);
  }
}

float anyScalar(FuzzedDataProvider& in)
{
  switch (in.ConsumeIntegralInRange<int>(0, 9))
  {
    case 0:
      return NAN;
    case 1:
      return INFINITY;
    case 2:
      return in.ConsumeFloatingPoint<float>();
    default:
      return in.ConsumeFloatingPointInRange<float>(-0.5f, 1.5f);
  }
}

slv::Vec3 anyPoint(FuzzedDataProvider& in)
{
  return { anyDouble(in), anyDouble(in), anyDouble(in) };
}

/// What real grids keep (Core/test/TestCollapsedGridLines.cpp): on layer
/// `layer` of direction e, the points along direction d made one (a
/// collapsed line), folded onto their mirror images (a C-grid's cut, a
/// section of zero thickness), or the last of them made the first (a
/// periodic seam); the copies exact or a rounding apart.
void collapseLines(FuzzedDataProvider& in, slv::StructuredInput& s)
{
  const int d = in.ConsumeIntegralInRange<int>(0, 2);
  const int e = (d + in.ConsumeIntegralInRange<int>(1, 2)) % 3;
  const int layer = in.ConsumeIntegralInRange<int>(0, std::max(0, s.dims[e] - 1));
  const int mode = in.ConsumeIntegralInRange<int>(0, 2);
  const double jitter = in.ConsumeBool() ? 0.0 : (in.ConsumeBool() ? 1e-15 : 1e-7);
  auto id = [&](const int ijk[3])
  { return ijk[0] + s.dims[0] * (ijk[1] + static_cast<std::size_t>(s.dims[1]) * ijk[2]); };
  int ijk[3];
  for (ijk[2] = 0; ijk[2] < s.dims[2]; ++ijk[2])
    for (ijk[1] = 0; ijk[1] < s.dims[1]; ++ijk[1])
      for (ijk[0] = 0; ijk[0] < s.dims[0]; ++ijk[0])
      {
        if (ijk[e] != layer)
          continue;
        int from[3] = { ijk[0], ijk[1], ijk[2] };
        const int last = s.dims[d] - 1;
        if (mode == 0)
          from[d] = 0;
        else if (mode == 1 && 2 * ijk[d] > last)
          from[d] = last - ijk[d];
        else if (mode == 2 && ijk[d] == last)
          from[d] = 0;
        if (from[d] == ijk[d])
          continue;
        slv::Vec3 p = s.points[id(from)];
        if (jitter > 0)
          p = p + slv::Vec3{ in.ConsumeFloatingPointInRange<double>(-jitter, jitter),
            in.ConsumeFloatingPointInRange<double>(-jitter, jitter),
            in.ConsumeFloatingPointInRange<double>(-jitter, jitter) };
        s.points[id(ijk)] = p;
      }
}

void latticePoints(
  FuzzedDataProvider& in, const std::array<int, 3>& dims, std::vector<slv::Vec3>& points)
{
  const double h = in.ConsumeFloatingPointInRange<double>(0.05, 0.5);
  const double jitter = in.ConsumeBool() ? 0.0 : 0.25 * h;
  const slv::Vec3 origin{ in.ConsumeFloatingPointInRange<double>(-1, 1),
    in.ConsumeFloatingPointInRange<double>(-1, 1), in.ConsumeFloatingPointInRange<double>(-1, 1) };
  auto step = [&](int i)
  { return i * h + in.ConsumeFloatingPointInRange<double>(-jitter, jitter); };
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
      {
        const double x = step(i), y = step(j), z = step(k);
        points.push_back(origin + slv::Vec3{ x, y, z });
      }
}

/// The grid, and its NaN cells (slv::buildNanCells) into `nan` when it has
/// any: from the same input, so they read no bytes of their own.
slv::Grid structured(FuzzedDataProvider& in, const Limits& limits, std::vector<slv::Grid>& nan,
  slv::StructuredInput* keep)
{
  slv::StructuredInput s;
  for (int& d : s.dims)
    d = in.ConsumeIntegralInRange<int>(0, limits.latticeSide);
  const int n = s.dims[0] * s.dims[1] * s.dims[2];
  s.cellScalars = in.ConsumeBool();
  const int cells =
    std::max(0, s.dims[0] - 1) * std::max(0, s.dims[1] - 1) * std::max(0, s.dims[2] - 1);
  // Sometimes a wrong number of points or scalars: the builder must refuse.
  const int np = in.ConsumeIntegralInRange<int>(0, 15) == 0
                   ? in.ConsumeIntegralInRange<int>(0, limits.wrongPoints)
                   : n;
  // Under Limits::lattices, mostly a jittered lattice (valid cells; random
  // points tangle nearly every cell, and the builder blanks them).
  if (limits.lattices && np == n && in.ConsumeIntegralInRange<int>(0, 3) != 0)
    latticePoints(in, s.dims, s.points);
  else
    for (int k = 0; k < np; ++k)
      s.points.push_back(anyPoint(in));
  const int ns = s.cellScalars ? cells : np;
  for (int k = 0; k < ns; ++k)
    s.scalars.push_back(anyScalar(in));
  if (in.ConsumeBool())
    for (int k = 0; k < np; ++k)
      s.pointVisible.push_back(in.ConsumeIntegralInRange<int>(0, 7) != 0);
  s.quadSplit = in.ConsumeBool() ? 4 : 2;
  if (keep)
    *keep = s;
  slv::BuildReport report;
  slv::Grid nanGrid = slv::buildNanCells(s, report);
  if (nanGrid.nanCells)
    nan.push_back(std::move(nanGrid));
  return slv::buildStructuredGrid(std::move(s), report);
}

slv::Grid unstructured(FuzzedDataProvider& in, const Limits& limits, std::vector<slv::Grid>& nan)
{
  slv::UnstructuredInput u;
  const int np = in.ConsumeIntegralInRange<int>(0, limits.points);
  for (int k = 0; k < np; ++k)
    u.points.push_back(anyPoint(in));
  const int nc = in.ConsumeIntegralInRange<int>(0, limits.cells);
  u.cellScalars = in.ConsumeBool();
  u.offsets.push_back(0);
  static const int sizes[6] = { 3, 4, 8, 6, 5, 8 }; // unsupported, tet, hex, wedge, pyramid, voxel
  for (int c = 0; c < nc; ++c)
  {
    const int shape = in.ConsumeIntegralInRange<int>(0, 5);
    u.shapes.push_back(static_cast<slv::CellShape>(shape));
    const int m = in.ConsumeIntegralInRange<int>(0, 15) == 0 ? in.ConsumeIntegralInRange<int>(0, 9)
                                                             : sizes[shape];
    for (int k = 0; k < m; ++k)
      u.connectivity.push_back(in.ConsumeIntegralInRange<std::int64_t>(-1, np));
    u.offsets.push_back(static_cast<std::int64_t>(u.connectivity.size()));
  }
  const int ns = u.cellScalars ? nc : np;
  for (int k = 0; k < ns; ++k)
    u.scalars.push_back(anyScalar(in));
  if (in.ConsumeBool())
    for (int k = 0; k < nc; ++k)
      u.cellVisible.push_back(in.ConsumeBool());
  u.quadSplit = in.ConsumeBool() ? 4 : 2;
  slv::BuildReport report;
  slv::Grid nanGrid = slv::buildNanCells(u, report);
  if (nanGrid.nanCells)
    nan.push_back(std::move(nanGrid));
  return slv::buildUnstructuredGrid(std::move(u), report);
}

// The new choices below are all read after the older ones, and each one's
// "no input left" value (0, false) turns its feature off, so that an input
// written for the older harness (Core/fuzz/regressions) renders as before.

static double anyCoefficient(FuzzedDataProvider& in)
{
  // A Phong term or opacity: mostly in [0, 1] as VTK's properties keep them,
  // sometimes anything (negative, huge, NaN) that a caller could pass.
  return in.ConsumeIntegralInRange<int>(0, 3) == 0 ? anyDouble(in)
                                                   : in.ConsumeFloatingPointInRange<double>(0, 1);
}

static double anyPower(FuzzedDataProvider& in)
{
  // VTK's specular power is in [0, 128]; 0 and huge powers stress pow().
  return in.ConsumeIntegralInRange<int>(0, 3) == 0 ? anyDouble(in) * 100
                                                   : in.ConsumeFloatingPointInRange<double>(0, 128);
}

slv::Vec3 anyColour(FuzzedDataProvider& in)
{
  if (in.ConsumeIntegralInRange<int>(0, 3) == 0)
    return anyPoint(in); // out of [0, 1], NaN included: the renderer clamps
  return { in.ConsumeFloatingPointInRange<double>(0, 1),
    in.ConsumeFloatingPointInRange<double>(0, 1), in.ConsumeFloatingPointInRange<double>(0, 1) };
}

static slv::Rgba anyRgba(FuzzedDataProvider& in)
{
  const slv::Vec3 c = anyColour(in);
  return { c.x, c.y, c.z, anyCoefficient(in) };
}

slv::Vec3 anyDirection(FuzzedDataProvider& in)
{
  // Mostly a unit vector, as the mapper's lights are; sometimes zero or any
  // point (not unit, NaN, Inf), which must not break the image either.
  switch (in.ConsumeIntegralInRange<int>(0, 7))
  {
    case 0:
      return anyPoint(in);
    case 1:
      return { 0, 0, 0 };
    default:
    {
      const slv::Vec3 d{ in.ConsumeFloatingPointInRange<double>(-1, 1),
        in.ConsumeFloatingPointInRange<double>(-1, 1),
        in.ConsumeFloatingPointInRange<double>(-1, 1) };
      const double len = std::sqrt(slv::dot(d, d));
      return len > 0 ? (1.0 / len) * d : slv::Vec3{ 0, 0, 1 };
    }
  }
}

slv::Shading anyShading(FuzzedDataProvider& in)
{
  slv::Shading sh;
  sh.enabled = in.ConsumeBool();
  if (!sh.enabled)
    return sh;
  sh.ambient = anyCoefficient(in);
  sh.diffuse = anyCoefficient(in);
  sh.specular = anyCoefficient(in);
  sh.specularPower = anyPower(in);
  return sh;
}

slv::GradientOpacity anyGradientOpacity(FuzzedDataProvider& in)
{
  slv::GradientOpacity go;
  const int n = in.ConsumeIntegralInRange<int>(0, 6); // 0: off, 1: one constant factor
  if (n == 0)
    return go;
  // Any range, empty and reversed ones (lo >= hi) and NaN included.
  go.lo = in.ConsumeBool() ? 0.0 : anyDouble(in);
  go.hi = in.ConsumeBool() ? go.lo + in.ConsumeFloatingPointInRange<double>(0, 4) : anyDouble(in);
  // Factors mostly in [0, 1], sometimes negative, huge, Inf or NaN.
  for (int k = 0; k < n; ++k)
    go.factors.push_back(in.ConsumeBool() ? in.ConsumeFloatingPointInRange<float>(0, 1)
                                          : anyScalar(in) * (in.ConsumeBool() ? 1.0f : 1e30f));
  return go;
}

static int optionalCount(FuzzedDataProvider& in, int np)
{
  // An optional per-point array: none, one per point, or (rarely) any other
  // count, which the builder must refuse with an error.
  const int c = in.ConsumeIntegralInRange<int>(0, 15);
  if (c < 6)
    return 0;
  return c == 6 ? in.ConsumeIntegralInRange<int>(0, np + 2) : np;
}

slv::Grid surface(FuzzedDataProvider& in, const Limits& limits)
{
  slv::SurfaceInput s;
  const int np = in.ConsumeIntegralInRange<int>(0, limits.surfacePoints);
  for (int k = 0; k < np; ++k)
    s.points.push_back(anyPoint(in));
  for (int t = in.ConsumeIntegralInRange<int>(0, limits.surfaceTriangles); t > 0; --t)
  {
    std::array<std::int64_t, 3> tri{ 0, 0, 0 };
    for (std::int64_t& v : tri)
      v = np > 0 ? in.ConsumeIntegralInRange<std::int64_t>(0, np - 1) : 0;
    s.triangles.push_back(tri);
  }
  // Rarely one index out of range (just, or any 64-bit value): the builder
  // must refuse the surface. Once per surface, not per index, or hardly any
  // surface would get through.
  if (!s.triangles.empty() && in.ConsumeIntegralInRange<int>(0, 7) == 0)
  {
    std::int64_t& v = s.triangles[in.ConsumeIntegralInRange<std::size_t>(0, s.triangles.size() - 1)]
                                 [in.ConsumeIntegralInRange<int>(0, 2)];
    v = in.ConsumeBool() ? (in.ConsumeBool() ? -1 : np) : in.ConsumeIntegral<std::int64_t>();
  }
  for (int k = optionalCount(in, np); k > 0; --k)
    s.colours.push_back(anyRgba(in));
  for (int k = optionalCount(in, np); k > 0; --k)
    s.normals.push_back(
      in.ConsumeIntegralInRange<int>(0, 7) == 0 ? slv::Vec3{ 0, 0, 0 } : anyPoint(in));
  // SurfaceBuilder.h: such an input is an error, and the grid is empty.
  bool bad = (!s.colours.empty() && s.colours.size() != s.points.size()) ||
             (!s.normals.empty() && s.normals.size() != s.points.size());
  for (const auto& t : s.triangles)
    for (std::int64_t v : t)
      bad = bad || v < 0 || v >= np;
  slv::BuildReport report;
  slv::Grid g = slv::buildSurface(std::move(s), report);
  // A refused surface comes back empty, with no Surface: it is still
  // rendered, and the renderer must take it like any other empty grid.
  if (bad != !report.error.empty() || (bad && (g.surface || !g.points.empty())))
  {
    std::fprintf(stderr, "buildSurface: error \"%s\" for %s input, %zu points, surface %d\n",
      report.error.c_str(), bad ? "an inconsistent" : "a consistent", g.points.size(),
      g.surface ? 1 : 0);
    std::abort();
  }
  if (g.surface)
  {
    // The material is set per frame by the caller, unchecked: any values.
    slv::SurfaceMaterial& m = g.surface->material;
    m.colour = anyRgba(in);
    m.pointColours = !in.ConsumeBool();
    m.opacity = anyCoefficient(in);
    m.ambient = anyCoefficient(in);
    m.diffuse = anyCoefficient(in);
    m.specular = anyCoefficient(in);
    m.specularPower = anyPower(in);
    m.specularColour = anyColour(in);
  }
  return g;
}
/// Every pixel there and in [0, 1], or abort.
void checkImage(const slv::Image& img, const slv::ScreenTransform& xf, const char* what)
{
  if (img.width != xf.width() || img.height != xf.height() ||
      img.rgba.size() != 4 * static_cast<std::size_t>(img.width) * img.height)
  {
    std::fprintf(stderr, "%s: image %d x %d with %zu values for a %d x %d view\n", what, img.width,
      img.height, img.rgba.size(), xf.width(), xf.height());
    std::abort();
  }
  for (float v : img.rgba)
    if (!(v >= 0 && v <= 1))
    {
      std::fprintf(stderr, "%s: pixel value %g outside [0, 1]\n", what, double(v));
      std::abort();
    }
}

/// Where the build has threads (the ctest replay; libFuzzer's build has
/// none): 2 and 3 threads share the scan-lines and must give 1's bits.
void checkThreads(const std::vector<const slv::Grid*>& ptrs, const slv::ScreenTransform& xf,
  const slv::TransferTable& tf, const slv::RenderSettings& rs, const std::vector<double>& depth,
  const slv::Image& img)
{
#ifdef _OPENMP
  for (int threads : { 2, 3 })
  {
    slv::RenderSettings more = rs;
    more.threads = threads;
    slv::Image again;
    slv::RenderStats st;
    slv::Renderer().render(ptrs, xf, tf, more, depth.empty() ? nullptr : depth.data(), again, st);
    if (!std::equal(again.rgba.begin(), again.rgba.end(), img.rgba.begin(), img.rgba.end(),
          [](float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); }))
    {
      std::fprintf(stderr, "%d threads give another image than 1\n", threads);
      std::abort();
    }
  }
#else
  (void)ptrs, (void)xf, (void)tf, (void)rs, (void)depth, (void)img;
#endif
}
void checkEmptySpace(const std::vector<const slv::Grid*>& grids, const slv::ScreenTransform& xf,
  const slv::TransferTable& tf, const slv::RenderSettings& rs, const std::vector<double>& depth)
{
  // The fuzzed table's opacities are almost never exactly zero: the check
  // takes a feature table made from it, zero wherever its extinction is
  // below its largest (or NaN), so that most of the range is empty space.
  slv::TransferTable feature = tf;
  float top = 0;
  for (const slv::TransferTable::Entry& e : tf.entries)
    top = std::max(top, e.sigma);
  for (slv::TransferTable::Entry& e : feature.entries)
    if (!(e.sigma >= top))
      e.sigma = 0;
  slv::EmptySpace es;
  es.update(grids, 1, feature, 1);
  const double* limit = depth.empty() ? nullptr : depth.data();
  slv::Image plain, skipped;
  slv::RenderStats ps, ss;
  slv::Renderer().render(grids, xf, feature, rs, limit, plain, ps);
  slv::RenderSettings with = rs;
  with.emptySpace = &es;
  slv::Renderer().render(grids, xf, feature, with, limit, skipped, ss);
  checkImage(skipped, xf, "the frame with empty-space skipping");
  if (ps.stateErrors != 0 || ss.stateErrors != 0 || ps.outOfMemory || ss.outOfMemory)
    return;
  if (!std::equal(skipped.rgba.begin(), skipped.rgba.end(), plain.rgba.begin(), plain.rgba.end(),
        [](float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); }))
  {
    std::fprintf(stderr, "empty-space skipping changed the image (%llu triangles left out)\n",
      static_cast<unsigned long long>(ss.emptySpaceTriangles));
    std::abort();
  }
}

} // namespace slvfuzz
