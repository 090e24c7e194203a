// libFuzzer target for the VTK-free core (case 9 of Testing/Stability.md):
// arbitrary structured and unstructured grids (any vertex coordinates and
// scalars, NaN and Inf included; any cell shapes and point IDs, valid or
// not), embedded surfaces (any coordinates, indices, colours and normals),
// grid lines collapsed, folded or seamed as real CFD grids keep them,
// cameras, transfer tables and settings (volume shading, lights and gradient
// opacity included) go through the builders and one render. The run must not
// crash, hang, or trip ASan/UBSan, and every pixel it writes must be finite
// and in [0, 1]; anything else aborts, which libFuzzer reports with the input
// that caused it (Testing/Stability.md says how such an input becomes a
// regression test). The same frame is then rendered sort-first over simulated
// processes (slv/SortFirst.h), which must give the same bits, and a packet
// with bytes changed is fed back in.
#include "slv/Gradients.h"
#include "slv/NanCells.h"
#include "slv/PreIntegration.h"
#include "slv/Renderer.h"
#include "slv/SortFirst.h"
#include "slv/StructuredGridBuilder.h"
#include "slv/SurfaceBuilder.h"
#include "slv/UnstructuredGridBuilder.h"

#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace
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

/// The grid, and its NaN cells (slv::buildNanCells) into `nan` when it has
/// any: from the same input, so they read no bytes of their own.
slv::Grid structured(
  FuzzedDataProvider& in, std::vector<slv::Grid>& nan, slv::StructuredInput* keep = nullptr)
{
  slv::StructuredInput s;
  for (int& d : s.dims)
    d = in.ConsumeIntegralInRange<int>(0, 5);
  const int n = s.dims[0] * s.dims[1] * s.dims[2];
  s.cellScalars = in.ConsumeBool();
  const int cells =
    std::max(0, s.dims[0] - 1) * std::max(0, s.dims[1] - 1) * std::max(0, s.dims[2] - 1);
  // Sometimes a wrong number of points or scalars: the builder must refuse.
  const int np =
    in.ConsumeIntegralInRange<int>(0, 15) == 0 ? in.ConsumeIntegralInRange<int>(0, 130) : n;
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

slv::Grid unstructured(FuzzedDataProvider& in, std::vector<slv::Grid>& nan)
{
  slv::UnstructuredInput u;
  const int np = in.ConsumeIntegralInRange<int>(0, 40);
  for (int k = 0; k < np; ++k)
    u.points.push_back(anyPoint(in));
  const int nc = in.ConsumeIntegralInRange<int>(0, 24);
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

double anyCoefficient(FuzzedDataProvider& in)
{
  // A Phong term or opacity: mostly in [0, 1] as VTK's properties keep them,
  // sometimes anything (negative, huge, NaN) that a caller could pass.
  return in.ConsumeIntegralInRange<int>(0, 3) == 0 ? anyDouble(in)
                                                   : in.ConsumeFloatingPointInRange<double>(0, 1);
}

double anyPower(FuzzedDataProvider& in)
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

slv::Rgba anyRgba(FuzzedDataProvider& in)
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

int optionalCount(FuzzedDataProvider& in, int np)
{
  // An optional per-point array: none, one per point, or (rarely) any other
  // count, which the builder must refuse with an error.
  const int c = in.ConsumeIntegralInRange<int>(0, 15);
  if (c < 6)
    return 0;
  return c == 6 ? in.ConsumeIntegralInRange<int>(0, np + 2) : np;
}

slv::Grid surface(FuzzedDataProvider& in)
{
  slv::SurfaceInput s;
  const int np = in.ConsumeIntegralInRange<int>(0, 24);
  for (int k = 0; k < np; ++k)
    s.points.push_back(anyPoint(in));
  for (int t = in.ConsumeIntegralInRange<int>(0, 16); t > 0; --t)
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
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  std::vector<slv::Grid> grids, nanCells;
  const int ng = in.ConsumeIntegralInRange<int>(1, 3);
  std::vector<std::pair<std::size_t, slv::StructuredInput>> lattices; // to collapse at the end
  for (int g = 0; g < ng; ++g)
    if (in.ConsumeBool())
    {
      lattices.emplace_back(grids.size(), slv::StructuredInput{});
      grids.push_back(structured(in, nanCells, &lattices.back().second));
    }
    else
      grids.push_back(unstructured(in, nanCells));

  slv::Camera cam;
  cam.position = anyPoint(in);
  cam.focalPoint = in.ConsumeBool() ? slv::Vec3{ 0, 0, 0 } : anyPoint(in);
  cam.viewUp = in.ConsumeBool() ? slv::Vec3{ 0, 1, 0 } : anyPoint(in);
  cam.parallel = in.ConsumeBool();
  cam.viewAngle = in.ConsumeBool() ? 30.0 : anyDouble(in) * 90;
  cam.parallelScale = in.ConsumeBool() ? 1.0 : anyDouble(in);
  cam.nearClip = in.ConsumeBool() ? 0.0 : anyDouble(in); // may cut the grids (NearClip)
  const int w = in.ConsumeIntegralInRange<int>(1, 24), h = in.ConsumeIntegralInRange<int>(1, 24);
  const int iw = in.ConsumeIntegralInRange<int>(1, w), ih = in.ConsumeIntegralInRange<int>(1, h);
  const slv::ScreenTransform xf(cam, w, h, iw, ih, in.ConsumeBool() ? slv::Vec3{} : anyPoint(in));
  if (!xf.valid())
    return 0; // the mapper refuses such a camera with an error

  const int samples = in.ConsumeIntegralInRange<int>(2, 8);
  std::vector<float> rgb(3 * samples), alpha(samples);
  for (float& v : rgb)
    v = in.ConsumeFloatingPointInRange<float>(0, 1);
  for (float& v : alpha)
    v = in.ConsumeBool() ? in.ConsumeFloatingPointInRange<float>(0, 1) : anyScalar(in);
  const double unit = in.ConsumeBool() ? 1.0 : std::abs(anyDouble(in));
  const double lo = in.ConsumeFloatingPointInRange<double>(-1, 1);
  const double hi = lo + (in.ConsumeBool() ? 1.0 : std::abs(anyDouble(in)));
  slv::TransferTable tf = slv::TransferTable::fromSamples(
    lo, hi, rgb.data(), alpha.data(), samples, std::isfinite(unit) && unit > 0 ? unit : 1.0);

  slv::RenderSettings rs;
  rs.threads = 1;
  rs.overlap = static_cast<slv::OverlapPolicy>(in.ConsumeIntegralInRange<int>(0, 2));
  rs.priorityRule = static_cast<slv::PriorityRule>(in.ConsumeIntegralInRange<int>(0, 1));
  rs.earlyTerminationOpacity = in.ConsumeFloatingPointInRange<double>(0, 1);
  const int method = in.ConsumeIntegralInRange<int>(0, 2);
  rs.integration = static_cast<slv::IntegrationMethod>(method);
  rs.subdivisions = in.ConsumeIntegralInRange<int>(1, 16);
  std::unique_ptr<slv::PreIntegrationTable> pre;
  if (method == 1)
  {
    pre = std::make_unique<slv::PreIntegrationTable>(tf, 16);
    rs.preIntegration = pre.get();
  }
  if (in.ConsumeBool())
  {
    rs.crop = true;
    const slv::Vec3 a = anyPoint(in), b = anyPoint(in);
    const double lo3[3] = { a.x, a.y, a.z }, hi3[3] = { b.x, b.y, b.z };
    for (int k = 0; k < 3; ++k)
    {
      rs.cropBox.lo[k] = std::fmin(lo3[k], hi3[k]);
      rs.cropBox.hi[k] = std::fmax(lo3[k], hi3[k]);
    }
  }
  rs.blend = static_cast<slv::BlendMode>(in.ConsumeIntegralInRange<int>(0, 4));
  rs.averageRange[0] = in.ConsumeBool() ? -1e300 : anyDouble(in);
  rs.averageRange[1] = in.ConsumeBool() ? 1e300 : anyDouble(in);
  for (int k = in.ConsumeIntegralInRange<int>(0, 2); k > 0; --k)
    rs.clipPlanes.push_back({ anyPoint(in), anyPoint(in) });
  rs.genericKernel = in.ConsumeBool();
  std::vector<double> depth;
  if (in.ConsumeBool())
    for (int k = 0; k < iw * ih; ++k)
      depth.push_back(anyDouble(in));

  // Shading, lights, gradient opacity and embedded surfaces, read after all
  // of the above: the bytes read so far keep their meaning, and an input
  // used up by now renders without them.
  rs.shading = anyShading(in);
  for (int k = in.ConsumeIntegralInRange<int>(0, 3); k > 0; --k)
    rs.lights.push_back({ anyDirection(in), anyColour(in) });
  rs.gradientOpacity = anyGradientOpacity(in);
  // Gradients make shading and gradient opacity apply (for some grids
  // only, so that grids with and without them meet in one frame).
  for (slv::Grid& g : grids)
    if (in.ConsumeBool())
      g.gradients = slv::pointGradients(g);
  std::vector<slv::Grid> surfaces;
  for (int k = in.ConsumeIntegralInRange<int>(0, 2); k > 0; --k)
    surfaces.push_back(surface(in));
  // The NaN cells' colour and opacity (none: transparent, left out).
  if (in.ConsumeBool())
  {
    const slv::Vec3 c = anyColour(in);
    tf.setNan(c.x, c.y, c.z,
      in.ConsumeBool() ? in.ConsumeFloatingPointInRange<double>(0, 1) : anyDouble(in));
  }

  // Volume grids first, in order, then NaN cells (as the VTK layer orders
  // them); each surface goes in at any position (the renderer must not
  // care where among the grids it is).
  std::vector<const slv::Grid*> ptrs;
  for (const slv::Grid& g : grids)
    ptrs.push_back(&g);
  for (const slv::Grid& g : nanCells)
    ptrs.push_back(&g);
  for (const slv::Grid& g : surfaces)
    ptrs.insert(ptrs.begin() + in.ConsumeIntegralInRange<std::size_t>(0, ptrs.size()), &g);

  slv::Image img;
  slv::RenderStats stats;
  slv::Renderer().render(ptrs, xf, tf, rs, depth.empty() ? nullptr : depth.data(), img, stats);
  // Every pixel must be there to be checked.
  checkImage(img, xf, "the frame");
  checkThreads(ptrs, xf, tf, rs, depth, img);

  // The same frame sort-first over 1 to 4 simulated processes, each grid on
  // one of them, must give the same bits (without a depth buffer, which
  // sort-first does not take); and a packet with bytes changed must be
  // refused or render without harm.
  const int processes = in.ConsumeIntegralInRange<int>(1, 4);
  const std::vector<slv::GridSummary> summaries = slv::summarize(ptrs);
  std::vector<std::unique_ptr<slv::Grid>> placeholders;
  for (const slv::GridSummary& s : summaries)
    placeholders.push_back(slv::placeholderGrid(s));
  std::vector<int> holder(ptrs.size());
  for (int& h : holder)
    h = in.ConsumeIntegralInRange<int>(0, processes - 1);
  const slv::BandPartition bands = slv::BandPartition::even(xf.height(), processes);
  std::vector<std::vector<slv::TrianglePacket>> sent(processes);
  for (int p = 0; p < processes; ++p)
  {
    std::vector<const slv::Grid*> mine;
    for (std::size_t g = 0; g < ptrs.size(); ++g)
      mine.push_back(holder[g] == p ? ptrs[g] : placeholders[g].get());
    slv::RenderStats st;
    slv::SortFirst::distribute(mine, summaries, xf, tf, rs, bands, sent[p], st);
  }
  const bool compare = depth.empty() && !stats.tooManyTriangles;
  for (int d = 0; d < processes; ++d)
  {
    std::vector<slv::TrianglePacket> got(processes);
    std::vector<const slv::TrianglePacket*> ptrsIn;
    for (int p = 0; p < processes; ++p)
    {
      std::vector<unsigned char> bytes;
      sent[p][d].serialize(bytes);
      std::string error;
      if (!got[p].deserialize(bytes.data(), bytes.size(), summaries.size(), error))
      {
        std::fprintf(stderr, "a packet of %d to %d does not read back: %s\n", p, d, error.c_str());
        std::abort();
      }
      ptrsIn.push_back(&got[p]);
    }
    slv::Image rows;
    slv::RenderStats st;
    slv::SortFirst::renderRows(
      summaries, ptrsIn, xf, tf, rs, bands.first[d], bands.first[d + 1], rows, st);
    const std::size_t row = 4 * static_cast<std::size_t>(xf.width());
    for (std::size_t k = row * bands.first[d]; compare && k < row * bands.first[d + 1]; ++k)
      if (!(rows.rgba[k] == img.rgba[k]) && !(std::isnan(rows.rgba[k]) && std::isnan(img.rgba[k])))
      {
        std::fprintf(stderr, "sort-first over %d processes: value %zu is %.9g, one process %.9g\n",
          processes, k, double(rows.rgba[k]), double(img.rgba[k]));
        std::abort();
      }
  }
  if (processes > 1 && !sent[0][processes - 1].empty())
  {
    std::vector<unsigned char> bytes;
    sent[0][processes - 1].serialize(bytes);
    for (int k = in.ConsumeIntegralInRange<int>(1, 8); k > 0; --k)
      bytes[in.ConsumeIntegralInRange<std::size_t>(0, bytes.size() - 1)] =
        in.ConsumeIntegral<unsigned char>();
    bytes.resize(in.ConsumeIntegralInRange<std::size_t>(0, bytes.size()));
    slv::TrianglePacket bad;
    std::string error;
    if (bad.deserialize(bytes.data(), bytes.size(), summaries.size(), error))
    {
      slv::Image rows;
      slv::RenderStats st;
      slv::SortFirst::renderRows(summaries, { &bad }, xf, tf, rs, 0, xf.height(), rows, st);
      for (float v : rows.rgba)
        if (!(v >= 0 && v <= 1))
        {
          std::fprintf(stderr, "a changed packet rendered %g, outside [0, 1]\n", double(v));
          std::abort();
        }
    }
  }

  // Grid lines collapsed, folded or seamed as real CFD grids keep them
  // (collapseLines), read last so that every input before keeps its
  // meaning: the lattices are built again and the frame is rendered again
  // under the same checks.
  bool collapsed = false;
  for (auto& entry : lattices)
  {
    slv::StructuredInput& lattice = entry.second;
    const std::size_t n = static_cast<std::size_t>(lattice.dims[0]) * lattice.dims[1] *
                          static_cast<std::size_t>(lattice.dims[2]);
    if (n == 0 || lattice.points.size() != n)
      continue;
    const int times = in.ConsumeIntegralInRange<int>(0, 3);
    for (int c = 0; c < times; ++c)
      collapseLines(in, lattice);
    if (times == 0)
      continue;
    slv::BuildReport report;
    grids[entry.first] = slv::buildStructuredGrid(lattice, report);
    collapsed = true;
  }
  if (collapsed)
  {
    slv::Image again;
    slv::RenderStats st;
    slv::Renderer().render(ptrs, xf, tf, rs, depth.empty() ? nullptr : depth.data(), again, st);
    checkImage(again, xf, "the frame with collapsed grid lines");
    checkThreads(ptrs, xf, tf, rs, depth, again);
  }
  return 0;
}
